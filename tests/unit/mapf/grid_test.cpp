#include "lagat/mapf/grid.hpp"

#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

const char* kMap =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".G@.\n"
    "S.T.\n"
    "O.W.\n";

TEST(Grid, ParsesMovingAiWithAllObstacleLetters) {
  const Grid g = parse_movingai_map(kMap, "m.map");
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.num_vertices(), 8);
  EXPECT_TRUE(g.is_free(0, 0));
  EXPECT_TRUE(g.is_free(1, 0));   // G
  EXPECT_FALSE(g.is_free(2, 0));  // @
  EXPECT_TRUE(g.is_free(0, 1));   // S
  EXPECT_FALSE(g.is_free(2, 1));  // T
  EXPECT_FALSE(g.is_free(0, 2));  // O
  EXPECT_FALSE(g.is_free(2, 2));  // W
  EXPECT_FALSE(g.is_free(-1, 0));
  EXPECT_FALSE(g.is_free(4, 0));
  EXPECT_EQ(g.vertex(0, 0), 0);  // row-major ids
  EXPECT_EQ(g.vertex(1, 0), 1);
  EXPECT_EQ(g.vertex(3, 0), 2);
  EXPECT_EQ(g.cell(g.vertex(3, 2)), (Cell{3, 2}));
  EXPECT_EQ(g.name(), "m.map");
}

TEST(Grid, NeighboursAreFourConnectedInFixedOrder) {
  const Grid g = parse_movingai_map(kMap, "m.map");
  // (1,1): up (1,0), down (1,2), left (0,1); right (2,1) is T
  const auto& nb = g.neighbors(g.vertex(1, 1));
  ASSERT_EQ(nb.size(), 3u);
  EXPECT_EQ(nb[0], g.vertex(1, 0));
  EXPECT_EQ(nb[1], g.vertex(1, 2));
  EXPECT_EQ(nb[2], g.vertex(0, 1));
  EXPECT_TRUE(g.adjacent(g.vertex(1, 1), g.vertex(1, 0)));
  EXPECT_FALSE(g.adjacent(g.vertex(1, 1), g.vertex(0, 0)));
}

TEST(Grid, ComponentsSeparateIslands) {
  const Grid g = parse_movingai_map(kMap, "m.map");
  // column 3 is cut off from the left part
  EXPECT_EQ(g.num_components(), 2);
  EXPECT_NE(g.components()[g.vertex(0, 0)], g.components()[g.vertex(3, 0)]);
  EXPECT_EQ(g.components()[g.vertex(3, 0)], g.components()[g.vertex(3, 2)]);
}

TEST(Grid, CorridorShareCountsCellsWithAtMostTwoFreeNeighbours) {
  // A 3x3 room (corners: 2 free neighbours; edge middles: 3; the centre and the
  // corridor's mouth (2,1): 4) and a corridor of 3 cells off its right side.
  const Grid g = parse_pogema_map("...###\n......\n...###\n", "c.txt");
  ASSERT_EQ(g.num_vertices(), 12);
  EXPECT_NEAR(g.corridor_share(), 7.0 / 12.0, 1e-12);
  EXPECT_EQ(parse_pogema_map("...\n...\n...\n", "r.txt").corridor_share(), 4.0 / 9.0);
  EXPECT_EQ(Grid().corridor_share(), 0.0);
}

TEST(Grid, ParsesPogemaText) {
  const Grid g = parse_pogema_map("..#\n#..\n", "p.txt");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.num_vertices(), 4);
  EXPECT_FALSE(g.is_free(2, 0));
  EXPECT_NEAR(g.obstacle_ratio(), 2.0 / 6.0, 1e-12);
}

TEST(Grid, MovingAiRoundTrip) {
  const Grid g = parse_movingai_map(kMap, "m.map");
  const Grid h = parse_movingai_map(to_movingai_map(g), "n.map");
  EXPECT_EQ(g.rows(), h.rows());
}

TEST(Grid, AcceptsCrlfAndWidthBeforeHeight) {
  const Grid g = parse_movingai_map("type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n.@\r\n", "c.map");
  EXPECT_EQ(g.width(), 2);
  EXPECT_EQ(g.num_vertices(), 1);
}

// Each malformed file names the file and the line.
void expect_parse_error(const std::string& text, const std::string& where,
                        const std::string& what) {
  try {
    parse_movingai_map(text, "bad.map");
    FAIL() << "no error for: " << text;
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Grid, MalformedMovingAiFilesGiveFileAndLine) {
  expect_parse_error("", "bad.map", "empty");
  expect_parse_error("type foo\nheight 1\nwidth 1\nmap\n.\n", "bad.map:1", "type octile");
  expect_parse_error("type octile\nheight x\nwidth 1\nmap\n.\n", "bad.map:2", "positive integer");
  expect_parse_error("type octile\nheight 1\ndepth 1\nmap\n.\n", "bad.map:3", "width");
  expect_parse_error("type octile\nheight 1\nwidth 1\nmop\n.\n", "bad.map:4", "'map'");
  expect_parse_error("type octile\nheight 2\nwidth 2\nmap\n..\n.\n", "bad.map:6", "width 2");
  expect_parse_error("type octile\nheight 3\nwidth 2\nmap\n..\n..\n", "bad.map", "height 3");
  expect_parse_error("type octile\nheight 1\nwidth 2\nmap\n.x\n", "bad.map:5", "'x'");
  expect_parse_error("type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "bad.map:6", "extra row");
}

TEST(Grid, MalformedPogemaFilesGiveFileAndLine) {
  EXPECT_THROW(parse_pogema_map("", "p.txt"), ParseError);
  try {
    parse_pogema_map("...\n..\n", "p.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("p.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_pogema_map("..*\n", "p.txt"), ParseError);
}

TEST(Grid, LoadGridTellsFormatsApartAndReportsMissingFile) {
  test::ScratchDir dir;
  EXPECT_EQ(load_grid(dir.file("a.map", kMap)).num_vertices(), 8);
  EXPECT_EQ(load_grid(dir.file("b.txt", "..#\n")).num_vertices(), 2);
  try {
    load_grid(dir.path() + "/missing.map");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.map"), std::string::npos);
  }
}

TEST(Grid, LoadsEverySharedMap) {
  LAGAT_REQUIRE_SHARED();
  for (const char* dir : {"/maps/movingai", "/maps/lagat"})
    for (const auto& e : std::filesystem::directory_iterator(test::shared_dir() + dir))
      if (e.path().extension() == ".map") {
        const Grid g = load_grid(e.path().string());
        EXPECT_GT(g.num_vertices(), 0) << e.path();
      }
}

}  // namespace
}  // namespace lagat

namespace lagat {
namespace {

TEST(MapFingerprint, DependsOnTheCellsOnly) {
  const std::string text = "type octile\nheight 2\nwidth 3\nmap\n..@\n...\n";
  const Grid a = parse_movingai_map(text, "a.map");
  const Grid b = parse_movingai_map(text, "other-name.map");
  EXPECT_EQ(map_fingerprint(a), map_fingerprint(b));
  EXPECT_EQ(map_fingerprint(a).rfind("3x2-", 0), 0u) << map_fingerprint(a);
  EXPECT_EQ(map_fingerprint(a).size(), 4u + 16u);
  const Grid c = parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n...\n...\n", "a.map");
  EXPECT_NE(map_fingerprint(a), map_fingerprint(c));
  // Same cells row-major, other shape: the size is part of it.
  const Grid d = parse_movingai_map("type octile\nheight 3\nwidth 2\nmap\n..\n@.\n..\n", "a.map");
  EXPECT_NE(map_fingerprint(a).substr(4), "");
  EXPECT_NE(map_fingerprint(a), map_fingerprint(d));
}

}  // namespace
}  // namespace lagat
