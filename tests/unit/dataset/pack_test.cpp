#include "lagat/dataset/pack.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dataset_fixtures.hpp"
#include "lagat/dataset/store.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

// index.csv with instances "good-a", "good-b", "bad", "unsolved", "gone", "junk";
// solutions for good-a, good-b (valid), bad (vertex conflict), junk (malformed).
std::string make_expert_dir(const test::ScratchDir& dir) {
  const test::HandMade a = test::episode_a(), b = test::episode_b();
  for (const char* id : {"good-a", "bad", "unsolved", "gone", "junk"})
    test::write_instance(dir, id, a);
  test::write_instance(dir, "good-b", b);
  std::string index = "id,map,scen,agents,seed,kind\n";
  for (const char* id : {"good-a", "good-b", "bad", "unsolved", "gone", "junk"}) {
    const std::string map = std::string(id) == "good-b" ? "b.map" : "a.map";
    index += std::string(id) + ",maps/" + map + ",scens/" + id + ".scen," +
             (std::string(id) == "good-b" ? "3" : "2") + ",7," +
             (std::string(id) == "good-b" ? "maze" : "random") + "\n";
  }
  dir.file("index.csv", index);
  SolveStats stats;
  stats.solver = "test";
  write_result(dir.path() + "/out/solutions/good-a.txt", make_result(a.ins, a.sol, stats));
  write_result(dir.path() + "/out/solutions/good-b.txt", make_result(b.ins, b.sol, stats));
  ResultFile bad = make_result(a.ins, a.sol, stats);
  bad.solution[1][1] = bad.solution[1][0];
  write_result(dir.path() + "/out/solutions/bad.txt", bad);
  dir.file("out/solutions/junk.txt",
           "agents=2\nsolved=1\nstarts=(0,0),(4,3),\nsolution=\n0:(0,0)(4,3)\n");
  dir.file("out/expert.csv",
           "id,solved,timeout_s,soc,soc_lb,makespan,sum_of_loss,time_ms\n"
           "good-a,1,5,4,4,2,4,3\ngood-b,1,1,6,6,3,5,2\nbad,1,1,4,4,2,4,1\nunsolved,0,60,0,4,0,0,"
           "60000\n");
  return dir.path() + "/out";
}

TEST(Pack, ValidatesAndCounts) {
  test::ScratchDir dir;
  const std::string out = make_expert_dir(dir);
  PackReport report;
  const TrajectoryData d = collect_episodes({{dir.path() + "/index.csv", out}}, &report);
  EXPECT_EQ(report.instances, 6);
  EXPECT_EQ(report.packed, 2);
  EXPECT_EQ(report.unsolved, 1);
  EXPECT_EQ(report.missing, 1);
  ASSERT_EQ(report.rejected.size(), 2u);
  EXPECT_EQ(report.rejected[0].id, "bad");
  EXPECT_NE(report.rejected[0].reason.find("at step 1, agent 1"), std::string::npos)
      << report.rejected[0].reason;
  EXPECT_EQ(report.rejected[1].id, "junk");
  ASSERT_EQ(d.episodes.size(), 2u);
  ASSERT_EQ(d.maps.size(), 2u);
  const Episode& a = d.episodes[0];
  EXPECT_EQ(a.instance_id, "good-a");
  EXPECT_EQ(a.kind, "random");
  EXPECT_EQ(a.timeout_s, 5);
  EXPECT_EQ(a.soc, 4);
  EXPECT_EQ(a.soc_lb, 4);
  EXPECT_EQ(a.makespan(), 2);
  EXPECT_EQ(d.maps[a.map_id].name, "a.map");
  const Episode& b = d.episodes[1];
  EXPECT_EQ(b.instance_id, "good-b");
  EXPECT_EQ(b.soc, 3 + 2 + 0);  // agent 0 arrives at 3, agent 1 at 2, agent 2 is there
  EXPECT_EQ(b.num_agents(), 3);
  const test::HandMade hb = test::episode_b();
  EXPECT_EQ(b.config(2), hb.sol[2]);
  EXPECT_NE(rejections_csv(report).find("bad,"), std::string::npos);
}

TEST(Pack, BadIndexIsAClearError) {
  test::ScratchDir dir;
  const std::string out = make_expert_dir(dir);
  dir.file("bad_index.csv", "id,map,scen,agents\nx,maps/a.map,scens/good-a.scen,two\n");
  try {
    PackReport report;
    collect_episodes({{dir.path() + "/bad_index.csv", out}}, &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_index.csv:2"), std::string::npos) << e.what();
  }
  dir.file("no_col.csv", "id,map,agents\nx,maps/a.map,2\n");
  PackReport report;
  EXPECT_THROW(collect_episodes({{dir.path() + "/no_col.csv", out}}, &report), Error);
}

TEST(Pack, RealLacam3Fixtures) {
  LAGAT_REQUIRE_SHARED();
  test::ScratchDir dir;
  const std::string shared = test::shared_dir();
  const std::string map = shared + "/maps/movingai/random-32-32-10.map";
  const std::string scen = shared + "/maps/movingai/random-32-32-10-random-1.scen";
  dir.file("index.csv", "id,map,scen,agents,seed,kind\nn100," + map + "," + scen +
                            ",100,0,eval\nn400," + map + "," + scen + ",400,0,eval\n");
  for (const auto& [id, file] :
       {std::pair<std::string, std::string>{"n100", "lacam3_random-32-32-10_random-1_N100_t1.txt"},
        {"n400", "lacam3_random-32-32-10_random-1_N400_t10.txt"}})
    dir.file("out/solutions/" + id + ".txt", read_file(shared + "/fixtures/" + file));
  PackReport report;
  const TrajectoryData d =
      collect_episodes({{dir.path() + "/index.csv", dir.path() + "/out"}}, &report);
  for (const auto& r : report.rejected) ADD_FAILURE() << r.id << ": " << r.reason;
  ASSERT_EQ(d.episodes.size(), 2u);
  EXPECT_EQ(d.maps.size(), 1u);
  EXPECT_EQ(d.episodes[0].num_agents(), 100);
  EXPECT_EQ(d.episodes[0].soc, 2384);
  EXPECT_EQ(d.episodes[0].soc_lb, 2324);
  EXPECT_EQ(d.episodes[0].makespan(), 53);
  EXPECT_EQ(d.episodes[1].num_agents(), 400);
  EXPECT_TRUE(std::isnan(d.episodes[0].timeout_s));  // no expert.csv
  write_store(dir.path() + "/real.h5", d);
  const TrajectoryData r = read_store(dir.path() + "/real.h5");
  ASSERT_EQ(r.episodes.size(), 2u);
  EXPECT_EQ(r.episodes[1].positions, d.episodes[1].positions);
}

}  // namespace
}  // namespace lagat
