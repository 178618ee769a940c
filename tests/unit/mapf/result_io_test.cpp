#include "lagat/mapf/result_io.hpp"

#include "cases.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

const char* kFixtures[] = {"lacam3_random-32-32-10_random-1_N100_t1.txt",
                           "lacam3_random-32-32-10_random-1_N400_t10.txt"};

TEST(ResultIo, Lacam3FixturesRoundTripByteForByte) {
  LAGAT_REQUIRE_SHARED();
  for (const char* name : kFixtures) {
    const std::string path = test::shared_dir() + "/fixtures/" + name;
    const std::string text = read_file(path);
    const ResultFile r = parse_result(text, path);
    EXPECT_EQ(format_result(r), text) << name;
    EXPECT_EQ(*r.find("solver"), "planner");
    EXPECT_EQ(r.solution.size(), static_cast<size_t>(r.get_int("makespan", name) + 1));
    EXPECT_EQ(r.starts.size(), static_cast<size_t>(r.get_int("agents", name)));
    // lacam3's extra statistics are kept in order after seed
    EXPECT_EQ(r.fields[12].first, "checkpoints");
  }
}

TEST(ResultIo, MakeResultWritesLacam3FieldsInOrder) {
  test::ScratchDir dir;
  const auto cases = test::ring_cases();
  const std::string map = dir.file("ring.map", test::kRingMap);
  const Instance ins = load_instance(map, dir.file("a.scen", test::scen_of(cases[0])), 0);
  SolveStats stats;
  stats.solver = "lacam";
  stats.comp_time_ms = 12.4;
  stats.seed = 7;
  stats.extra = {{"comp_time_initial_solution", "3"}};
  const ResultFile r = make_result(ins, to_solution(*ins.grid, cases[0].solution), stats);
  const std::string text = format_result(r);
  EXPECT_EQ(text,
            "agents=2\nmap_file=ring.map\nsolver=lacam\nsolved=1\nsoc=4\nsoc_lb=4\nmakespan="
            "2\nmakespan_lb=2\n"
            "sum_of_loss=4\nsum_of_loss_lb=4\ncomp_time=12\nseed=7\ncomp_time_initial_solution=3\n"
            "starts=(0,0),(2,2),\ngoals=(2,0),(0,2),\nsolution=\n0:(0,0),(2,2),\n1:(1,0),(1,2),\n2:"
            "(2,0),(0,2),\n");
  const std::string out = dir.path() + "/sub/result.txt";
  write_result(out, r);
  EXPECT_EQ(read_file(out), text);
  EXPECT_TRUE(check_result(ins, read_result(out)).valid);
}

TEST(ResultIo, UnsolvedResultHasNoSolutionLines) {
  test::ScratchDir dir;
  const auto cases = test::ring_cases();
  const Instance ins = load_instance(dir.file("ring.map", test::kRingMap),
                                     dir.file("a.scen", test::scen_of(cases[0])), 0);
  const ResultFile r = make_result(ins, Solution{}, SolveStats{});
  EXPECT_EQ(*r.find("solved"), "0");
  EXPECT_EQ(*r.find("soc_lb"), "4");
  EXPECT_TRUE(r.solution.empty());
  const auto c = check_result(ins, r);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(c.problem.find("solved=0"), std::string::npos);
}

TEST(ResultIo, CheckRejectsFalseClaims) {
  test::ScratchDir dir;
  const auto cases = test::ring_cases();
  const Instance ins = load_instance(dir.file("ring.map", test::kRingMap),
                                     dir.file("a.scen", test::scen_of(cases[0])), 0);
  ResultFile r = test::result_of(cases[0]);
  EXPECT_TRUE(check_result(ins, r).valid);
  r.set("soc", "3");
  const auto c = check_result(ins, r);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(c.problem.find("soc=3"), std::string::npos) << c.problem;
}

void expect_parse_error(const std::string& text, const std::string& where,
                        const std::string& what) {
  try {
    parse_result(text, "r.txt");
    FAIL() << text;
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ResultIo, MalformedFilesGiveFileAndLine) {
  expect_parse_error("solver=x\n", "r.txt", "agents=");
  expect_parse_error("agents=1\nno equals sign\n", "r.txt:2", "key=value");
  expect_parse_error("agents=1\nagents=2\n", "r.txt:2", "duplicate key");
  expect_parse_error("agents=1\nstarts=(0,0),(1\n", "r.txt:2", "unclosed");
  expect_parse_error("agents=1\nstarts=(a,0),\n", "r.txt:2", "not a coordinate");
  expect_parse_error("agents=1\nsolution=\n0:(0,0),\n2:(0,0),\n", "r.txt:4", "step 2 where step 1");
  expect_parse_error("agents=1\nsolution=\n(0,0),\n", "r.txt:3", "t:(x,y)");
}

}  // namespace
}  // namespace lagat
