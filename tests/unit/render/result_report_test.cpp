// What solve check and solve render report about a result file: the instance it
// answers (agents from -N or the file), the one-line verdict, and the picture's
// title and marked agents; an invalid solution is a verdict, never a picture.
#include "lagat/render/result_report.hpp"

#include <gtest/gtest.h>

#include "lagat/util/error.hpp"
#include "test_util.hpp"
#include "unit/mapf/cases.hpp"

namespace lagat {
namespace {

struct Files {
  test::ScratchDir dir;
  std::string map = dir.file("ring.map", test::kRingMap);
  std::string scen, result;
  explicit Files(const test::Case& c, const std::string& solver = "") {
    scen = dir.file(c.name + ".scen", test::scen_of(c));
    ResultFile r = test::result_of(c);
    if (!solver.empty()) r.set("solver", solver);
    result = dir.file(c.name + ".txt", format_result(r));
  }
};

const test::Case& first_case(bool valid) {
  static const auto cases = test::ring_cases();
  for (const auto& c : cases)
    if (c.valid == valid) return c;
  throw Error("no such case");
}

TEST(ResultReport, AValidResultGetsItsMetricsLine) {
  const test::Case& c = first_case(true);
  Files f(c);
  const CheckedResult r = load_checked_result(f.map, f.scen, 0, f.result);
  ASSERT_TRUE(r.check.valid) << r.check.problem;
  EXPECT_EQ(r.instance.num_agents(), static_cast<int>(c.starts.size()));
  EXPECT_EQ(r.map_name, "ring");
  const std::string line = check_line(r);
  EXPECT_EQ(line.rfind("valid: agents=" + std::to_string(c.starts.size()) + " soc=", 0), 0u)
      << line;
  EXPECT_NE(line.find("soc_lb=" + std::to_string(r.check.metrics.soc_lb)), std::string::npos);
  EXPECT_EQ(solution_title(r.instance, r.check), std::to_string(c.starts.size()) + " agents, soc " +
                                                     std::to_string(r.check.metrics.soc) + " (lb " +
                                                     std::to_string(r.check.metrics.soc_lb) + ")");
}

TEST(ResultReport, AnInvalidResultNamesItsFileAndViolationAndHasNoPicture) {
  const test::Case& c = first_case(false);
  Files f(c);
  const CheckedResult r = load_checked_result(f.map, f.scen, 0, f.result);
  ASSERT_FALSE(r.check.valid);
  const std::string line = check_line(r);
  EXPECT_EQ(line.rfind("invalid: " + f.result + ": ", 0), 0u) << line;
  EXPECT_THROW(render_checked_result(r, SvgOptions{}), Error);
}

TEST(ResultReport, ThePictureIsTitledAndMarksTheGivenAgents) {
  const test::Case& c = first_case(true);
  Files f(c, "lacam-star");
  const CheckedResult r = load_checked_result(f.map, f.scen, 0, f.result);
  ASSERT_TRUE(r.check.valid) << r.check.problem;
  SvgOptions o;
  o.marked_label = "released";
  const std::string plain = render_checked_result(r, o);
  EXPECT_NE(plain.find("ring, " + solution_title(r.instance, r.check) + ", lacam-star"),
            std::string::npos);
  EXPECT_EQ(plain.find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(plain.find("dashed: released"), std::string::npos);
  const std::set<int> none;
  EXPECT_NE(render_checked_result(r, o, &none).find("dashed: released"), std::string::npos);
  const std::set<int> first = {0, 99};  // an id past the agents is ignored
  const std::string marked = render_checked_result(r, o, &first);
  EXPECT_NE(marked.find("stroke-dasharray"), std::string::npos);
}

TEST(ResultReport, UnreadableInputIsAnError) {
  const test::Case& c = first_case(true);
  Files f(c);
  EXPECT_THROW(load_checked_result(f.map, f.scen, 0, f.dir.path() + "/none.txt"), Error);
  EXPECT_THROW(load_checked_result(f.dir.path() + "/none.map", f.scen, 0, f.result), Error);
}

}  // namespace
}  // namespace lagat
