// `solve check` as a user runs it: exit 0 and soc/soc_lb for valid results,
// exit 1 naming the first violation for invalid ones, exit 2 for bad input.
#include "cases.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

std::string solve_bin() { return test::bin_dir() + "/solve"; }

class SolveCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(solve_bin())) GTEST_SKIP() << "solve binary not built";
  }
  test::ScratchDir dir;
  std::string map = dir.file("ring.map", test::kRingMap);
};

TEST_F(SolveCheck, ValidAndEachViolation) {
  for (const auto& c : test::ring_cases()) {
    const std::string scen = dir.file(c.name + ".scen", test::scen_of(c));
    const std::string result = dir.file(c.name + ".txt", format_result(test::result_of(c)));
    std::string out;
    const int rc = test::run_command(solve_bin() + " check -m " + map + " -i " + scen + " -N " +
                                         std::to_string(c.starts.size()) + " " + result,
                                     &out);
    if (c.valid) {
      EXPECT_EQ(rc, 0) << c.name << ": " << out;
      EXPECT_NE(out.find("soc="), std::string::npos) << out;
      EXPECT_NE(out.find("soc_lb="), std::string::npos) << out;
    } else {
      EXPECT_EQ(rc, 1) << c.name << ": " << out;
      EXPECT_NE(out.find(to_string(c.kind)), std::string::npos) << c.name << ": " << out;
      EXPECT_NE(out.find("step " + std::to_string(c.step)), std::string::npos)
          << c.name << ": " << out;
    }
  }
}

TEST_F(SolveCheck, AcceptsBothLacam3Fixtures) {
  LAGAT_REQUIRE_SHARED();
  const std::string maps = test::shared_dir() + "/maps/movingai/";
  const std::pair<const char*, const char*> fixtures[] = {
      {"lacam3_random-32-32-10_random-1_N100_t1.txt", "soc=2384 soc_lb=2324"},
      {"lacam3_random-32-32-10_random-1_N400_t10.txt", "soc_lb="}};
  for (const auto& [name, expect] : fixtures) {
    std::string out;
    const int rc = test::run_command(solve_bin() + " check -m " + maps + "random-32-32-10.map -i " +
                                         maps + "random-32-32-10-random-1.scen " +
                                         test::shared_dir() + "/fixtures/" + name,
                                     &out);
    EXPECT_EQ(rc, 0) << name << ": " << out;
    EXPECT_NE(out.find(expect), std::string::npos) << out;
  }
}

TEST_F(SolveCheck, MalformedInputIsAClearErrorNotACrash) {
  const auto c = test::ring_cases()[0];
  const std::string scen = dir.file("a.scen", test::scen_of(c));
  const std::string good = dir.file("good.txt", format_result(test::result_of(c)));
  const std::string bad = dir.file("bad.txt", "agents=2\nsolution=\nfoo\n");
  const std::string bad_map = dir.file("bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n");
  std::string out;
  EXPECT_EQ(test::run_command(solve_bin() + " check -m " + map + " -i " + scen + " " + bad, &out),
            2);
  EXPECT_NE(out.find("bad.txt:3"), std::string::npos) << out;
  EXPECT_EQ(
      test::run_command(solve_bin() + " check -m " + bad_map + " -i " + scen + " " + good, &out),
      2);
  EXPECT_NE(out.find("bad.map"), std::string::npos) << out;
  EXPECT_EQ(
      test::run_command(solve_bin() + " check -m " + map + " -i " + scen + " -N 5 " + good, &out),
      2);
  EXPECT_NE(out.find("only 2"), std::string::npos) << out;
  EXPECT_NE(
      test::run_command(solve_bin() + " check -m " + map + " -i " + scen + " missing.txt", &out),
      0);
}

}  // namespace
}  // namespace lagat
