#include <cstdlib>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/deadline.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/shard.hpp"
#include "lagat/util/strings.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

TEST(Strings, SplitTrimParse) {
  EXPECT_EQ(split("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(trim("  x y\r\n"), "x y");
  EXPECT_EQ(parse_int("-12"), -12);
  EXPECT_FALSE(parse_int("12x"));
  EXPECT_FALSE(parse_int(""));
  EXPECT_DOUBLE_EQ(*parse_double("1.5"), 1.5);
  EXPECT_EQ(parse_int_list("16, 24,32", "--agents"), (std::vector<int>{16, 24, 32}));
  EXPECT_THROW(parse_int_list("16,x", "--agents"), Error);
  EXPECT_EQ(basename("a/b/c.map"), "c.map");
  EXPECT_EQ(basename("c.map"), "c.map");
}

TEST(AtomicFile, WritesWholeFileOrNothing) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/deep/er/out.txt";
  write_file_atomically(path, "first\n");
  EXPECT_EQ(read_file(path), "first\n");
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "partial";
                                       throw Error("boom");
                                     }),
               Error);
  EXPECT_EQ(read_file(path), "first\n");  // old content kept
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() + "/deep/er")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);  // no temporary left behind
  EXPECT_THROW(read_file(dir.path() + "/missing"), Error);
}

TEST(Csv, ReadsHeaderAndRowsWithLineNumbers) {
  test::ScratchDir dir;
  const std::string path = dir.file("i.csv", "id,agents\na,3\n\nb,x\n");
  const CsvTable t = read_csv(path);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.at(0, "id"), "a");
  EXPECT_EQ(t.int_at(0, "agents"), 3);
  try {
    t.int_at(1, "agents");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("i.csv:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(t.column("seed"), Error);
  EXPECT_THROW(read_csv(dir.file("r.csv", "a,b\n1\n")), ParseError);
  EXPECT_THROW(read_csv(dir.file("e.csv", "")), ParseError);
  EXPECT_EQ(csv_line({"a", "b"}), "a,b");
}

TEST(Shard, ParsesFlagAndSlurmVariables) {
  const Shard s = parse_shard("1/4");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 4);
  EXPECT_TRUE(s.owns(5));
  EXPECT_FALSE(s.owns(6));
  EXPECT_THROW(parse_shard("4/4"), Error);
  EXPECT_THROW(parse_shard("a/b"), Error);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(parse_shard("").count, 1);
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "8", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);
  EXPECT_EQ(parse_shard("").index, 2);
  EXPECT_EQ(parse_shard("").count, 8);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
}

TEST(Deadline, SubDeadlineNeverOutlastsParent) {
  const Deadline d(0.0);
  EXPECT_TRUE(d.expired());
  EXPECT_TRUE(d.sub(1e9).expired());
  const Deadline forever;
  EXPECT_FALSE(forever.expired());
  EXPECT_TRUE(forever.sub(-1).expired());
}

}  // namespace
}  // namespace lagat
