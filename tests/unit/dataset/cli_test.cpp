// `dataset pack | inspect | merge` as a user runs them, and the packed file read
// back from Python's h5py (scripts/check_h5py.py; skipped without python3-h5py).
#include <gtest/gtest.h>

#include "dataset_fixtures.hpp"
#include "lagat/dataset/store.hpp"

namespace lagat {
namespace {

std::string bin() { return test::bin_dir() + "/dataset"; }
std::string check_script() {
  return (std::filesystem::path(__FILE__).parent_path() / "../../../scripts/check_h5py.py")
      .lexically_normal()
      .string();
}

// A python3 that has h5py and numpy, or "".
std::string python_with_h5py() {
  for (const char* py : {"/usr/bin/python3", "python3"})
    if (test::run_command(std::string(py) + " -c 'import h5py, numpy'") == 0) return py;
  return "";
}

class DatasetCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(bin())) GTEST_SKIP() << "dataset binary not built";
    const test::HandMade a = test::episode_a(), b = test::episode_b();
    test::write_instance(dir, "i-a", a);
    test::write_instance(dir, "i-b", b);
    test::write_instance(dir, "i-bad", a);
    dir.file(
        "index.csv",
        "id,map,scen,agents,seed,kind\ni-a,maps/a.map,scens/i-a.scen,2,1,random\n"
        "i-b,maps/b.map,scens/i-b.scen,3,2,maze\ni-bad,maps/a.map,scens/i-bad.scen,2,3,random\n");
    SolveStats stats;
    write_result(dir.path() + "/out/solutions/i-a.txt", make_result(a.ins, a.sol, stats));
    write_result(dir.path() + "/out/solutions/i-b.txt", make_result(b.ins, b.sol, stats));
    ResultFile bad = make_result(a.ins, a.sol, stats);
    bad.solution[2][0] = bad.solution[0][0];  // agent 0 ends away from its goal
    write_result(dir.path() + "/out/solutions/i-bad.txt", bad);
  }
  std::string pack_cmd(const std::string& out, const std::string& extra = "") const {
    return bin() + " pack --index " + dir.path() + "/index.csv --solutions " + dir.path() +
           "/out --out " + out + " --no-progress " + extra;
  }
  test::ScratchDir dir;
};

TEST_F(DatasetCli, PackInspectMergeRoundTrip) {
  const std::string h5 = dir.path() + "/data.h5";
  std::string out;
  ASSERT_EQ(test::run_command(pack_cmd(h5), &out), 0) << out;
  EXPECT_NE(out.find("2 packed, 1 rejected"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(h5 + ".rejected.csv"));
  EXPECT_NE(read_file(h5 + ".rejected.csv").find("i-bad,"), std::string::npos);
  // re-run: complete output is skipped
  ASSERT_EQ(test::run_command(pack_cmd(h5), &out), 0) << out;
  EXPECT_NE(out.find("nothing to do"), std::string::npos) << out;
  ASSERT_EQ(test::run_command(bin() + " inspect " + h5, &out), 0) << out;
  EXPECT_NE(out.find("episodes        2 (2 expert, 0 DAgger)"), std::string::npos) << out;
  EXPECT_NE(out.find("agent-steps     13"), std::string::npos) << out;  // 2*2 + 3*3
  EXPECT_NE(out.find("a.map 5x4"), std::string::npos) << out;
  EXPECT_NE(out.find("maze"), std::string::npos) << out;
  // append in place, then merge with itself
  ASSERT_EQ(test::run_command(pack_cmd(h5, "--append"), &out), 0) << out;
  EXPECT_EQ(read_store(h5).episodes.size(), 4u);
  const std::string merged = dir.path() + "/merged.h5";
  ASSERT_EQ(test::run_command(bin() + " merge " + h5 + " " + h5 + " --out " + merged, &out), 0)
      << out;
  const TrajectoryData m = read_store(merged);
  EXPECT_EQ(m.episodes.size(), 8u);
  EXPECT_EQ(m.maps.size(), 2u);
}

TEST_F(DatasetCli, BadInputFailsWithAMessage) {
  std::string out;
  EXPECT_NE(test::run_command(bin() + " pack --index " + dir.path() + "/nope.csv --solutions " +
                                  dir.path() + " --out " + dir.path() + "/x.h5",
                              &out),
            0);
  EXPECT_NE(out.find("nope.csv"), std::string::npos) << out;
  const std::string junk = dir.file("junk.h5", "no");
  EXPECT_NE(test::run_command(bin() + " inspect " + junk, &out), 0);
  EXPECT_NE(out.find("junk.h5"), std::string::npos) << out;
  dir.file("bad.csv", "id,map,scen,agents\ni-a,maps/a.map,scens/i-a.scen,-2\n");
  EXPECT_NE(test::run_command(bin() + " pack --index " + dir.path() + "/bad.csv --solutions " +
                                  dir.path() + "/out --out " + dir.path() + "/y.h5",
                              &out),
            0);
  EXPECT_NE(out.find("bad.csv:2"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/y.h5"));
  EXPECT_EQ(test::run_command(bin() + " --help", &out), 0);
}

TEST_F(DatasetCli, ReadableFromH5py) {
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py and numpy not available";
  const std::string h5 = dir.path() + "/data.h5";
  std::string out;
  ASSERT_EQ(test::run_command(pack_cmd(h5), &out), 0) << out;
  ASSERT_EQ(test::run_command(py + " " + check_script() + " " + h5 + " --expect-episodes 2", &out),
            0)
      << out;
  EXPECT_NE(out.find("ok: 2 maps, 2 episodes, 13 agent-steps"), std::string::npos) << out;
}

TEST_F(DatasetCli, RealFixturesReadableFromH5py) {
  LAGAT_REQUIRE_SHARED();
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py and numpy not available";
  const std::string shared = test::shared_dir();
  const std::string map = shared + "/maps/movingai/random-32-32-10.map";
  const std::string scen = shared + "/maps/movingai/random-32-32-10-random-1.scen";
  dir.file("real/index.csv", "id,map,scen,agents,seed,kind\nn100," + map + "," + scen +
                                 ",100,0,eval\nn400," + map + "," + scen + ",400,0,eval\n");
  dir.file("real/out/solutions/n100.txt",
           read_file(shared + "/fixtures/lacam3_random-32-32-10_random-1_N100_t1.txt"));
  dir.file("real/out/solutions/n400.txt",
           read_file(shared + "/fixtures/lacam3_random-32-32-10_random-1_N400_t10.txt"));
  const std::string h5 = dir.path() + "/real.h5";
  std::string out;
  ASSERT_EQ(
      test::run_command(bin() + " pack --index " + dir.path() + "/real/index.csv --solutions " +
                            dir.path() + "/real/out --out " + h5 + " --no-progress",
                        &out),
      0)
      << out;
  ASSERT_EQ(test::run_command(py + " " + check_script() + " " + h5 + " --expect-episodes 2", &out),
            0)
      << out;
  EXPECT_NE(out.find("ok: 1 maps, 2 episodes"), std::string::npos) << out;
}

}  // namespace
}  // namespace lagat
