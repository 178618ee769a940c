// SVG pictures: one moving element per agent with one key frame per timestep at
// the solution's cells, goals and starts where the instance has them, well-formed
// XML (checked with Python's parser when python3 is there), clear errors.
#include "lagat/render/svg.hpp"

#include <gtest/gtest.h>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

Grid corridor() {
  // 4x2: the cell (3, 0) is blocked
  return Grid(4, 2, {true, true, true, false, true, true, true, true}, "c");
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// The values="..." of every animateTransform, in document order.
std::vector<std::vector<std::string>> key_frames(const std::string& svg) {
  std::vector<std::vector<std::string>> out;
  for (size_t at = svg.find("<animateTransform"); at != std::string::npos;
       at = svg.find("<animateTransform", at + 1)) {
    const size_t v = svg.find(" values=\"", at) + 9;
    out.push_back(split(svg.substr(v, svg.find('"', v) - v), ';'));
  }
  return out;
}

bool well_formed_xml(const test::ScratchDir& dir, const std::string& svg, std::string* log) {
  const std::string path = dir.file("p.svg", svg);
  return test::run_command(
             "python3 -c \"import xml.etree.ElementTree as E; E.parse('" + path + "')\"", log) == 0;
}

TEST(Svg, ASolutionHasOneMovingAgentPerAgentWithAKeyFramePerStep) {
  const Grid g = corridor();
  const std::vector<Cell> goals = {{2, 0}, {0, 1}};
  const std::vector<std::vector<Cell>> steps = {
      {{0, 0}, {2, 1}}, {{1, 0}, {1, 1}}, {{2, 0}, {0, 1}}};
  SvgOptions o;
  o.title = "a <small> & simple one";
  const std::string svg = render_solution_svg(g, goals, steps, o);
  const auto frames = key_frames(svg);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0], (std::vector<std::string>{"0.5 0.5", "1.5 0.5", "2.5 0.5"}));
  EXPECT_EQ(frames[1], (std::vector<std::string>{"2.5 1.5", "1.5 1.5", "0.5 1.5"}));
  EXPECT_EQ(count(svg, "class=\"agent\""), 2u);
  EXPECT_EQ(count(svg, ">t = "), 3u);  // the step counter: t = 0, 1, 2
  EXPECT_NE(svg.find("t = 2 / 2"), std::string::npos);
  EXPECT_EQ(count(svg, "<rect x="), 2u);  // two goal marks
  EXPECT_NE(svg.find("<rect x=\"2.2\" y=\"0.2\""), std::string::npos);
  EXPECT_NE(svg.find("M3 0h1v1h-1z"), std::string::npos);  // the obstacle
  EXPECT_NE(svg.find("a &lt;small&gt; &amp; simple one"), std::string::npos);
  EXPECT_NE(svg.find("dur=\"0.6s\""), std::string::npos);  // 2 steps x 0.3 s
  test::ScratchDir dir;
  std::string log;
  if (test::run_command("python3 -c 1") == 0) {
    EXPECT_TRUE(well_formed_xml(dir, svg, &log)) << log;
  }
}

TEST(Svg, AnInstanceShowsStartsAndGoalsAndMarkedAgents) {
  const Grid g = corridor();
  SvgOptions o;
  o.marked = {false, true};
  const std::string svg = render_instance_svg(g, {{0, 0}, {1, 1}}, {{2, 0}, {0, 1}}, o);
  EXPECT_NE(svg.find("translate(0.5 0.5)"), std::string::npos);
  EXPECT_NE(svg.find("translate(1.5 1.5)"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 2u);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1u);
  EXPECT_EQ(svg.find("<animate"), std::string::npos);
  test::ScratchDir dir;
  std::string log;
  if (test::run_command("python3 -c 1") == 0) {
    EXPECT_TRUE(well_formed_xml(dir, svg, &log)) << log;
  }
}

TEST(Svg, ColoursDifferAndBadInputIsAnError) {
  EXPECT_NE(agent_colour(0), agent_colour(1));
  EXPECT_EQ(agent_colour(7).size(), 7u);
  EXPECT_EQ(agent_colour(7)[0], '#');
  const Grid g = corridor();
  EXPECT_THROW(render_solution_svg(g, {{0, 0}}, {}, {}), Error);
  EXPECT_THROW(render_solution_svg(g, {{0, 0}}, {{{0, 0}, {1, 0}}}, {}), Error);
  EXPECT_THROW(render_instance_svg(g, {{0, 0}}, {}, {}), Error);
}

}  // namespace
}  // namespace lagat
