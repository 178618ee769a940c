// Merging a job array's shard tables: the unsharded run's table when complete,
// a clear refusal for every broken set (missing, duplicated or foreign shards,
// mixed settings, unfinished shards).
#include "lagat/batch/shard_merge.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "lagat/batch/batch_runner.hpp"
#include "lagat/batch/batch_settings.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"
#include "unit/batch/batch_cases.hpp"

namespace lagat {
namespace {

namespace fs = std::filesystem;

// An index of 5 rows and an output folder under dir/<name>.
struct ArrayFixture {
  const test::ScratchDir& dir;
  std::string name, index, out;
  explicit ArrayFixture(const test::ScratchDir& d, const std::string& n = "a")
      : dir(d),
        name(n),
        index(test::write_index_of(d, 5, n + "/")),
        out(d.path() + "/" + n + "/out") {}
  BatchPlan plan(Shard shard, const std::string& limit = "1") const {
    BatchPlan p = test::plan_for(index, out);
    p.shard = shard;
    p.settings = {{"limit", limit}};
    return p;
  }
  // Runs one shard (or the whole index with 0/1); a row's value is "<id><variant>".
  void run(Shard shard, const std::string& limit = "1", const std::string& skip = "") const {
    BatchRunner runner(plan(shard, limit));
    runner.run([&runner, skip] {
      return [&runner, skip](const BatchTask& t) {
        const std::string v = runner.plan().variants[t.variant];
        if (t.row->id + v == skip) return TaskOutcome::kUnsolved;  // killed before its row
        runner.record(t, {t.row->id, v, t.row->id + v});
        return TaskOutcome::kSolved;
      };
    });
  }
  std::string shard_table(int i, int n) const {
    return out + "/table.shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv";
  }
};

std::string merge_error(const ArrayFixture& f) {
  try {
    merge_shard_tables(f.plan(Shard{}));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ShardMerge, ACompleteArrayMergesIntoTheUnshardedRunsTable) {
  test::ScratchDir dir;
  ArrayFixture f(dir);
  for (int i = 0; i < 3; ++i) f.run(Shard{i, 3});
  const ShardMergeResult r = merge_shard_tables(f.plan(Shard{}));
  EXPECT_EQ(r.shards, 3);
  EXPECT_EQ(r.rows, 10u);
  const std::string merged = read_file(r.table_path);
  const BatchSettings merged_settings = read_settings(settings_path(r.table_path));
  ArrayFixture whole(dir, "whole");
  whole.run(Shard{});
  EXPECT_EQ(merged, read_file(whole.out + "/table.csv"));
  EXPECT_EQ(first_difference(merged_settings, read_settings(whole.out + "/table.settings"), {}),
            "");
  EXPECT_EQ(read_csv(r.table_path).rows[1], (std::vector<std::string>{"i0", "y", "i0y"}));
  // merging again gives the same file
  merge_shard_tables(f.plan(Shard{}));
  EXPECT_EQ(read_file(r.table_path), merged);
}

TEST(ShardMerge, AMissingShardOrSeveralShardCountsAreRefused) {
  test::ScratchDir dir;
  ArrayFixture f(dir);
  f.run(Shard{0, 3});
  f.run(Shard{2, 3});
  EXPECT_NE(merge_error(f).find("shards 1 of 3 have no table file"), std::string::npos)
      << merge_error(f);
  f.run(Shard{1, 3});
  f.run(Shard{0, 2});
  EXPECT_NE(merge_error(f).find("several shard counts N (2, 3)"), std::string::npos)
      << merge_error(f);
  fs::remove(f.shard_table(0, 2));
  EXPECT_EQ(merge_error(f), "");
  ArrayFixture none(dir, "none");
  EXPECT_NE(merge_error(none).find("cannot list the folder"), std::string::npos)
      << merge_error(none);
  fs::create_directories(none.out);
  EXPECT_NE(merge_error(none).find("no table.shard-<i>-of-<N>.csv files"), std::string::npos)
      << merge_error(none);
}

TEST(ShardMerge, AnUnfinishedShardIsRefusedNamingItAndTheRerunResumes) {
  test::ScratchDir dir;
  ArrayFixture f(dir);
  f.run(Shard{0, 2});
  f.run(Shard{1, 2}, "1", "i3y");
  const std::string e = merge_error(f);
  EXPECT_NE(e.find("shard 1: 1 (first: i3 y)"), std::string::npos) << e;
  f.run(Shard{1, 2});
  EXPECT_EQ(merge_error(f), "");
}

TEST(ShardMerge, ShardsOfOtherSettingsOrAnotherIndexAreRefused) {
  test::ScratchDir dir;
  ArrayFixture f(dir);
  f.run(Shard{0, 2});
  f.run(Shard{1, 2}, "5");
  std::string e = merge_error(f);
  EXPECT_NE(e.find("table.shard-1-of-2.csv and "), std::string::npos) << e;
  EXPECT_NE(e.find("different settings: limit = '5' vs '1'"), std::string::npos) << e;
  f.run(Shard{1, 2});
  ASSERT_EQ(merge_error(f), "");
  fs::remove(settings_path(f.shard_table(1, 2)));
  EXPECT_NE(merge_error(f).find("no settings file table.shard-1-of-2.settings"), std::string::npos)
      << merge_error(f);
  f.run(Shard{1, 2});
  // the shards ran over another index (one row more)
  test::write_index_of(dir, 6, "a/");
  EXPECT_NE(merge_error(f).find("written for another index than"), std::string::npos)
      << merge_error(f);
}

TEST(ShardMerge, ForeignDuplicatedOrUnknownRowsAreRefusedWithTheirLine) {
  test::ScratchDir dir;
  ArrayFixture f(dir);
  f.run(Shard{0, 2});
  f.run(Shard{1, 2});
  const std::string t1 = f.shard_table(1, 2);
  const std::string good = read_file(t1);
  write_file_atomically(t1, good + "i0,x,i0x\n");  // shard 0's row
  EXPECT_NE(merge_error(f).find("table.shard-1-of-2.csv:6: id 'i0' belongs to shard 0, not 1"),
            std::string::npos)
      << merge_error(f);
  write_file_atomically(t1, good + "i1,x,again\n");
  EXPECT_NE(merge_error(f).find(":6: a second row for 'i1' (first at "), std::string::npos)
      << merge_error(f);
  write_file_atomically(t1, good + "i9,x,i9x\n");
  EXPECT_NE(merge_error(f).find(":6: id 'i9' is not in "), std::string::npos) << merge_error(f);
  write_file_atomically(t1, good + "i1,z,i1z\n");
  EXPECT_NE(merge_error(f).find("'z' is not one of the run's variants (x,y)"), std::string::npos)
      << merge_error(f);
  write_file_atomically(t1, "id,value\ni1,1\n");
  EXPECT_NE(merge_error(f).find("table.shard-1-of-2.csv:1: columns are not test's"),
            std::string::npos)
      << merge_error(f);
}

TEST(BatchSettings, ReadsWhatItWritesAndNamesBadLines) {
  test::ScratchDir dir;
  const std::string p = dir.path() + "/t.settings";
  write_settings(p, {{"a", "1"}, {"b", "x=y z"}});
  const BatchSettings s = read_settings(p);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(*find_setting(s, "b"), "x=y z");
  EXPECT_EQ(first_difference(s, {{"a", "1"}}, {}), "b");
  EXPECT_EQ(first_difference(s, {{"a", "1"}}, {"b"}), "");
  EXPECT_EQ(settings_path("d/expert.shard-1-of-2.csv"), "d/expert.shard-1-of-2.settings");
  dir.file("bad.settings", "# c\na=1\nnonsense\n");
  EXPECT_THROW(
      {
        try {
          read_settings(dir.path() + "/bad.settings");
        } catch (const ParseError& e) {
          EXPECT_EQ(e.line(), 3);
          throw;
        }
      },
      ParseError);
  EXPECT_THROW(write_settings(p, {{"a", "two\nlines"}}), Error);
}

}  // namespace
}  // namespace lagat
