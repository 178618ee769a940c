#include "lagat/mapf/instance.hpp"

#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

// 5x3 map; the right column (x=4) is walled off from the rest by x=3.
const char* kMap =
    "type octile\nheight 3\nwidth 5\nmap\n"
    "...@.\n"
    "...@.\n"
    "...@.\n";

std::string scen_line(int sx, int sy, int gx, int gy) {
  return "0\tm.map\t5\t3\t" + std::to_string(sx) + "\t" + std::to_string(sy) + "\t" +
         std::to_string(gx) + "\t" + std::to_string(gy) + "\t1\n";
}

struct Files {
  test::ScratchDir dir;
  std::string map = dir.file("m.map", kMap);
  std::string scen(const std::string& body) { return dir.file("s.scen", "version 1\n" + body); }
};

TEST(Instance, LoadsFirstNAgents) {
  Files f;
  const std::string scen =
      f.scen(scen_line(0, 0, 2, 2) + scen_line(1, 0, 0, 2) + scen_line(2, 0, 1, 1));
  const Instance ins = load_instance(f.map, scen, 2);
  ASSERT_EQ(ins.num_agents(), 2);
  EXPECT_EQ(ins.grid->cell(ins.starts[0]), (Cell{0, 0}));
  EXPECT_EQ(ins.grid->cell(ins.goals[1]), (Cell{0, 2}));
  EXPECT_EQ(load_instance(f.map, scen, 0).num_agents(), 3);  // 0 = all
}

TEST(Instance, GoalMayEqualAnotherAgentsStart) {
  Files f;
  EXPECT_NO_THROW(load_instance(f.map, f.scen(scen_line(0, 0, 1, 0) + scen_line(1, 0, 0, 0)), 2));
}

TEST(Instance, ReadsMovingAiScenarios) {
  LAGAT_REQUIRE_SHARED();
  const std::string d = test::shared_dir() + "/maps/movingai/";
  const Instance ins =
      load_instance(d + "random-32-32-10.map", d + "random-32-32-10-random-1.scen", 400);
  EXPECT_EQ(ins.num_agents(), 400);
  EXPECT_EQ(ins.grid->cell(ins.starts[0]), (Cell{11, 6}));
  EXPECT_EQ(ins.grid->cell(ins.goals[0]), (Cell{7, 18}));
}

void expect_error(const std::string& map, const std::string& scen, int n, const std::string& where,
                  const std::string& what) {
  try {
    load_instance(map, scen, n);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Instance, ClearErrorsForBadScenarios) {
  Files f;
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(7, 0, 1, 2)), 2, "s.scen:3",
               "off the 5x3 map");
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(3, 0, 1, 2)), 2, "s.scen:3",
               "on an obstacle");
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(0, 1, 3, 2)), 2, "s.scen:3",
               "goal (3,2) is on an obstacle");
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(0, 0, 1, 2)), 2, "s.scen:3",
               "duplicates the start on line 2");
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(0, 1, 1, 1)), 2, "s.scen:3",
               "duplicates the goal on line 2");
  expect_error(f.map, f.scen(scen_line(0, 0, 4, 1)), 1, "s.scen:2", "unreachable");
  expect_error(f.map, f.scen(scen_line(0, 0, 1, 1)), 2, "s.scen",
               "asked for 2 agents, the file has only 1");
  expect_error(f.map, f.scen("0\tm.map\t5\t3\t0\t0\n"), 1, "s.scen:2", "found 6 fields");
  expect_error(f.map, f.scen("0\tm.map\t5\t3\ta\t0\t1\t1\t1\n"), 1, "s.scen:2",
               "'a' is not an integer");
  expect_error(f.map, f.scen(""), 0, "s.scen", "no agents");
  expect_error(f.map, f.dir.path() + "/nope.scen", 1, "nope.scen", "cannot open");
}

TEST(Instance, CheckInstanceNamesTheAgents) {
  Files f;
  Instance ins = load_instance(f.map, f.scen(scen_line(0, 0, 1, 1) + scen_line(1, 0, 2, 2)), 2);
  EXPECT_NO_THROW(check_instance(ins, "x"));
  ins.goals[1] = ins.goals[0];
  EXPECT_THROW(check_instance(ins, "x"), Error);
  ins.goals[1] = ins.grid->vertex(4, 0);
  try {
    check_instance(ins, "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("agent 1"), std::string::npos) << e.what();
  }
}

TEST(Instance, ScenWriterRoundTrips) {
  Files f;
  const Instance ins =
      load_instance(f.map, f.scen(scen_line(0, 0, 2, 2) + scen_line(4, 0, 4, 2)), 2);
  const std::string text = to_movingai_scen(ins, "m.map");
  EXPECT_NE(text.find("1\tm.map\t5\t3\t0\t0\t2\t2\t4\n"), std::string::npos) << text;
  const Instance back = load_instance(f.map, f.dir.file("t.scen", text), 2);
  EXPECT_EQ(back.starts, ins.starts);
  EXPECT_EQ(back.goals, ins.goals);
}

}  // namespace
}  // namespace lagat
