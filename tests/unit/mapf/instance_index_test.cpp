// index.csv: one reader, one set of rules, for every stage.
#include "lagat/mapf/instance_index.hpp"

#include <gtest/gtest.h>

#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

const char* kHeader = "id,map,scen,agents,seed,kind\n";

TEST(InstanceIndex, ReadsRowsInFileOrderAndResolvesPaths) {
  test::ScratchDir dir;
  const std::string path =
      dir.file("sub/index.csv", std::string(kHeader) + "b,maps/m.map,scens/b.scen,8,3,eval\n" +
                                    "a,/abs/m.map,scens/a.scen,16,0,target\n");
  const InstanceIndex index = read_index(path);
  ASSERT_EQ(index.rows.size(), 2u);
  EXPECT_EQ(index.rows[0].id, "b");
  EXPECT_EQ(index.rows[0].agents, 8);
  EXPECT_EQ(index.rows[0].seed, 3u);
  EXPECT_EQ(index.rows[0].kind, "eval");
  EXPECT_EQ(index.rows[0].line, 2);
  EXPECT_EQ(index.map_path(index.rows[0]), dir.path() + "/sub/maps/m.map");
  EXPECT_EQ(index.map_path(index.rows[1]), "/abs/m.map");
  EXPECT_EQ(index.scen_path(index.rows[1]), dir.path() + "/sub/scens/a.scen");
}

TEST(InstanceIndex, SeedAndKindAreOptional) {
  test::ScratchDir dir;
  const InstanceIndex index =
      read_index(dir.file("index.csv", "id,map,scen,agents\nx,m.map,x.scen,4\n"));
  ASSERT_EQ(index.rows.size(), 1u);
  EXPECT_EQ(index.rows[0].seed, 0u);
  EXPECT_EQ(index.rows[0].kind, "");
  EXPECT_EQ(index.dir, dir.path());
}

// Each broken rule: the file, the line and the problem.
TEST(InstanceIndex, EveryRuleIsAClearErrorWithTheLine) {
  test::ScratchDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a,m.map,a.scen,4,1,k\n,m.map,b.scen,4,1,k\n", "empty instance id"},
      {"a,m.map,a.scen,4,1,k\nx/y,m.map,b.scen,4,1,k\n", "path separator"},
      {"a,m.map,a.scen,4,1,k\na,m.map,b.scen,4,1,k\n", "duplicate instance id 'a'"},
      {"a,m.map,a.scen,4,1,k\nb,m.map,b.scen,0,1,k\n", "agents must be a positive number"},
      {"a,m.map,a.scen,4,1,k\nb,m.map,b.scen,-3,1,k\n", "agents must be a positive number"},
      {"a,m.map,a.scen,4,1,k\nb,m.map,b.scen,four,1,k\n", "agents"},
      {"a,m.map,a.scen,4,1,k\nb,m.map,b.scen,4,-1,k\n", "negative seed"},
      {"a,m.map,a.scen,4,1,k\nb,,b.scen,4,1,k\n", "empty map or scen"},
  };
  for (const auto& [rows, problem] : cases) {
    const std::string path = dir.file("index.csv", kHeader + rows);
    try {
      read_index(path);
      ADD_FAILURE() << "accepted: " << rows;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(InstanceIndex, AMissingColumnIsNamed) {
  test::ScratchDir dir;
  const std::string path = dir.file("index.csv", "id,map,agents\na,m.map,3\n");
  try {
    read_index(path);
    FAIL() << "accepted an index without scen";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scen"), std::string::npos) << e.what();
  }
}

TEST(InstanceIndex, WriteSortsByIdAndReadsBack) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/index.csv";
  write_index(path,
              {{"b", "m.map", "b.scen", 2, 7, "k", 0}, {"a", "m.map", "a.scen", 3, 1, "k", 0}});
  const InstanceIndex index = read_index(path);
  ASSERT_EQ(index.rows.size(), 2u);
  EXPECT_EQ(index.rows[0].id, "a");
  EXPECT_EQ(index.rows[1].seed, 7u);
  EXPECT_THROW(write_index(path, {{"a", "m", "s", 1, 0, "", 0}, {"a", "m", "s", 1, 0, "", 0}}),
               Error);
}

TEST(ShardFileName, NamesAndParsesTheTablesOfAShardedStage) {
  EXPECT_EQ(shard_file_name("expert", Shard{0, 1}), "expert.csv");
  EXPECT_EQ(shard_file_name("results", Shard{2, 5}), "results.shard-2-of-5.csv");
  Shard s;
  ASSERT_TRUE(parse_shard_file_name("index.shard-3-of-8.csv", "index", &s));
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_FALSE(parse_shard_file_name("index.shard-8-of-8.csv", "index", &s));
  EXPECT_FALSE(parse_shard_file_name("expert.shard-1-of-2.csv", "index", &s));
  EXPECT_FALSE(parse_shard_file_name("index.shard-1-2.csv", "index", &s));
  EXPECT_FALSE(parse_shard_file_name("index.csv", "index", &s));
}

}  // namespace
}  // namespace lagat
