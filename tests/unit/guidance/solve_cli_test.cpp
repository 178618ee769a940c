// The solve stage as a user runs it: one instance, batch with results.csv and
// resume, bad input. Model modes are exercised when models/magat-quick exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "guidance_cases.hpp"
#include "lagat/guidance/solve_mode.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/model_spec/model_catalog.hpp"
#include "lagat/model_spec/model_metadata.hpp"
#include "lagat/search/search_flags.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/strings.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

std::string solve_bin() { return test::bin_dir() + "/solve"; }

const char* kMap =
    "type octile\nheight 8\nwidth 8\nmap\n"
    "........\n"
    "..@@....\n"
    "........\n"
    "....@...\n"
    "........\n"
    ".@......\n"
    "........\n"
    "......@.\n";

std::string scen_text(const std::vector<std::array<int, 4>>& rows) {
  std::ostringstream s;
  s << "version 1\n";
  for (const auto& r : rows)
    s << "0\tm.map\t8\t8\t" << r[0] << "\t" << r[1] << "\t" << r[2] << "\t" << r[3] << "\t0\n";
  return s.str();
}

class SolveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(solve_bin())) GTEST_SKIP() << "solve binary not built";
  }
  test::ScratchDir dir;
  std::string map = dir.file("m.map", kMap);
  std::string scen_a =
      dir.file("a.scen", scen_text({{0, 0, 7, 6}, {7, 0, 0, 7}, {3, 4, 5, 0}, {0, 7, 7, 0}}));
  std::string scen_b = dir.file("b.scen", scen_text({{1, 0, 6, 6}, {6, 0, 1, 6}, {0, 3, 7, 3}}));
  // One 8-agent instance on the built-in dense-warehouse (dir/e, gen_instances eval);
  // its .scen path, or "" after a failure.
  // One 8-agent instance on a built-in layout (dir/<layout>, gen_instances eval); its .scen
  // path, or "" after a failure.
  std::string eval_scen(const std::string& layout = "dense-warehouse") {
    std::string out;
    const int rc =
        test::run_command(test::bin_dir() + "/gen_instances eval --map " + layout +
                              " -N 8 --per 1 --no-progress --out " + dir.path() + "/" + layout,
                          &out);
    EXPECT_EQ(rc, 0) << out;
    return rc == 0 ? dir.path() + "/" + layout + "/scens/eval-" + layout + "-008-000.scen" : "";
  }
  std::string run(const std::string& args, int* rc) {
    std::string out;
    *rc = test::run_command(solve_bin() + " " + args, &out);
    return out;
  }
};

TEST_F(SolveCli, OneInstanceEachSearchMode) {
  for (const char* mode : {"lacam", "lacam-star"}) {
    const std::string result = dir.path() + "/" + mode + ".txt";
    int rc = 0;
    std::string out =
        run("-m " + map + " -i " + scen_a + " -N 4 -t 0.5 -o " + result + " --mode " + mode, &rc);
    ASSERT_EQ(rc, 0) << out;
    out = run("check -m " + map + " -i " + scen_a + " -N 4 " + result, &rc);
    EXPECT_EQ(rc, 0) << out;
    std::ifstream f(result);
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(std::string("solver=") + mode), std::string::npos);
    EXPECT_NE(text.find("comp_time_initial_solution="), std::string::npos);
    EXPECT_NE(text.find("cost_initial_solution="), std::string::npos);
  }
}

// The plan after "solution=" in a result file.
std::string solution_of(const std::string& path) {
  std::ifstream f(path);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\nsolution=");  // the plan's line, not *_initial_solution=
  return at == std::string::npos ? "" : text.substr(at);
}

// One mapping from lacam3's flags to the search: expert --no-all, solve --mode lacam and
// SearchConfig::vanilla() are the same vanilla LaCAM (same plan for the same seed).
TEST_F(SolveCli, ExpertNoAllIsSolveModeLacam) {
  EXPECT_TRUE(search_config_for(SolveOptions{}) != SearchConfig::vanilla());
  SolveOptions lacam;
  lacam.kind = SolverKind::kLacam;
  EXPECT_TRUE(search_config_for(lacam) == SearchConfig::vanilla());
  const std::string expert_bin = test::bin_dir() + "/expert";
  if (!std::filesystem::exists(expert_bin)) GTEST_SKIP() << "expert binary not built";
  const std::string a = dir.path() + "/expert.txt", b = dir.path() + "/lacam.txt";
  std::string out;
  ASSERT_EQ(
      test::run_command(
          expert_bin + " --no-all -m " + map + " -i " + scen_a + " -N 4 -t 2 -s 3 -o " + a, &out),
      0)
      << out;
  int rc = 0;
  out = run("-m " + map + " -i " + scen_a + " -N 4 -t 2 -s 3 --mode lacam -o " + b, &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_FALSE(solution_of(a).empty());
  EXPECT_EQ(solution_of(a), solution_of(b));
}

// solve --mode lacam-star takes the expert's search options: the same search as expert
// with them (same first solution for the same seed), named after what differs.
TEST_F(SolveCli, LacamStarTakesTheExpertsSearchOptions) {
  const std::string expert_bin = test::bin_dir() + "/expert";
  if (!std::filesystem::exists(expert_bin)) GTEST_SKIP() << "expert binary not built";
  const std::string flags = " --no-star --pibt-num 10 --no-swap -N 4 -t 2 -s 3";
  const std::string a = dir.path() + "/expert.txt", b = dir.path() + "/star.txt";
  std::string out;
  ASSERT_EQ(
      test::run_command(expert_bin + " -m " + map + " -i " + scen_a + flags + " -o " + a, &out), 0)
      << out;
  int rc = 0;
  out = run("-m " + map + " -i " + scen_a + flags + " --mode lacam-star -o " + b, &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_FALSE(solution_of(a).empty());
  EXPECT_EQ(solution_of(a), solution_of(b));
  std::ifstream f(b);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("solver=lacam-star-no-star-no-swap-pibt-num10\n"), std::string::npos) << text;
  // Not for the modes without that search (lacam is vanilla, cspibt has none).
  out = run("-m " + map + " -i " + scen_a + " -N 4 --mode lacam --pibt-num 10", &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("solve: error: --pibt-num is a search option: it applies to --mode lagat and "
                     "lacam-star"),
            std::string::npos)
      << out;
}

// Built-in map names work wherever a map is expected: expert -m and solve check -m.
TEST_F(SolveCli, BuiltInMapNamesWorkInExpertAndCheck) {
  const std::string bin = test::bin_dir();
  if (!std::filesystem::exists(bin + "/expert") || !std::filesystem::exists(bin + "/gen_instances"))
    GTEST_SKIP() << "expert or gen_instances not built";
  std::string out;
  const std::string scen = eval_scen();
  ASSERT_FALSE(scen.empty());
  const std::string result = dir.path() + "/dw.txt";
  ASSERT_EQ(test::run_command(
                bin + "/expert -m dense-warehouse -i " + scen + " -N 8 -t 0.5 -o " + result, &out),
            0)
      << out;
  int rc = 0;
  out = run("check -m dense-warehouse -i " + scen + " -N 8 " + result, &rc);
  EXPECT_EQ(rc, 0) << out;
  out = run("check -m no-such-layout -i " + scen + " -N 8 " + result, &rc);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("no-such-layout"), std::string::npos) << out;
}

// Two batch runs with different modes into one folder: the second is not taken for
// done by the first's failed row, and results.csv keeps both solvers' rows.
TEST_F(SolveCli, BatchRunsOfOtherModesIntoOneFolderStayApart) {
  dir.file("b/line.map", "type octile\nheight 1\nwidth 5\nmap\n.....\n");
  dir.file("b/swap.scen",  // two agents swapping in a corridor: no solution
           "version 1\n0\tline.map\t5\t1\t0\t0\t4\t0\t4\n0\tline.map\t5\t1\t4\t0\t0\t0\t4\n");
  const std::string index =
      dir.file("b/index.csv", "id,map,scen,agents,seed,kind\nswap,line.map,swap.scen,2,0,t\n");
  const std::string out = dir.path() + "/b/out";
  int rc = 0;
  for (const char* mode : {"lacam", "lacam-star"}) {
    const std::string log =
        run("--index " + index + " --out " + out + " --mode " + mode + " -t 1 --no-progress", &rc);
    ASSERT_EQ(rc, 0) << log;
  }
  const CsvTable t = read_csv(out + "/results.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  std::set<std::string> solvers;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    solvers.insert(t.at(r, "solver"));
    EXPECT_EQ(t.at(r, "solved"), "0");
  }
  EXPECT_EQ(solvers, (std::set<std::string>{"lacam", "lacam-star"}));
}

TEST_F(SolveCli, MergeJoinsTheShardTablesInTheUnshardedOrder) {
  const std::string index = dir.file("index.csv",
                                     "id,map,scen,agents,seed,kind\n"
                                     "i0,m.map,a.scen,4,1,eval\n"
                                     "i1,m.map,b.scen,3,2,eval\n"
                                     "i2,m.map,a.scen,3,3,eval\n");
  const std::string out_dir = dir.path() + "/out";
  int rc = 0;
  for (const char* shard : {"0/2", "1/2"}) {
    const std::string log =
        run("--index " + index + " --out " + out_dir +
                " --mode lacam,lacam-star -t 0.2 --no-progress --shard " + shard,
            &rc);
    ASSERT_EQ(rc, 0) << log;
  }
  std::string log = run("merge --index " + index + " --out " + out_dir, &rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("6 rows from 2 shards"), std::string::npos) << log;
  const CsvTable t = read_csv(out_dir + "/results.csv");
  ASSERT_EQ(t.rows.size(), 6u);
  const std::vector<std::string> order = {"i0 lacam",      "i0 lacam-star", "i1 lacam",
                                          "i1 lacam-star", "i2 lacam",      "i2 lacam-star"};
  for (size_t r = 0; r < 6; ++r) EXPECT_EQ(t.at(r, "id") + " " + t.at(r, "solver"), order[r]);
  // shard 1 rerun with another time limit no longer merges with shard 0
  log = run("--index " + index + " --out " + out_dir +
                " --mode lacam,lacam-star -t 0.3 --no-progress --shard 1/2",
            &rc);
  ASSERT_EQ(rc, 0) << log;
  log = run("merge --index " + index + " --out " + out_dir, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(log.find("different settings: time_limit_s = '0.3' vs '0.2'"), std::string::npos)
      << log;
}

TEST_F(SolveCli, RenderWritesTheSolutionsPositionsAsAnAnimatedSvg) {
  const std::string result = dir.path() + "/r.txt", svg = dir.path() + "/r.svg";
  int rc = 0;
  std::string log = run("-m " + map + " -i " + scen_a + " -N 4 --mode lacam -o " + result, &rc);
  ASSERT_EQ(rc, 0) << log;
  log = run("render -m " + map + " -i " + scen_a + " " + result + " -o " + svg, &rc);
  ASSERT_EQ(rc, 0) << log;
  const ResultFile r = read_result(result);
  const std::string text = read_file(svg);
  // agent i's key frames are its cells at t = 0..makespan, cell centres
  size_t at = 0;
  for (int i = 0; i < 4; ++i) {
    at = text.find("<animateTransform", at);
    ASSERT_NE(at, std::string::npos) << "agent " << i;
    const size_t v = text.find("values=\"", at) + 8;
    const std::vector<std::string> frames = split(text.substr(v, text.find('"', v) - v), ';');
    ASSERT_EQ(frames.size(), r.solution.size());
    for (size_t t = 0; t < frames.size(); ++t) {
      const Cell c = r.solution[t][static_cast<size_t>(i)];
      std::ostringstream want;
      want << c.x + 0.5 << " " << c.y + 0.5;
      EXPECT_EQ(frames[t], want.str()) << "agent " << i << " t " << t;
    }
    ++at;
  }
  EXPECT_EQ(text.find("<animateTransform", at), std::string::npos);  // one per agent
  // not a solution of this instance: refused, nothing written
  log = run(
      "render -m " + map + " -i " + scen_b + " -N 3 " + result + " -o " + dir.path() + "/bad.svg",
      &rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("not a valid solution"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/bad.svg"));
}

// --init-plan: an earlier result warm-starts the search; the answer is never worse.
TEST_F(SolveCli, InitPlanWarmStartsTheSearch) {
  const std::string first = dir.path() + "/first.txt", warm = dir.path() + "/warm.txt";
  const std::string inst = "-m " + map + " -i " + scen_a + " -N 4 ";
  int rc = 0;
  std::string out = run(inst + "-t 2 --mode lacam -o " + first, &rc);
  ASSERT_EQ(rc, 0) << out;
  out = run(inst + "-t 0.3 --mode lacam-star --init-plan " + first + " -o " + warm, &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("warm start from"), std::string::npos) << out;
  out = run("check " + inst + warm, &rc);
  EXPECT_EQ(rc, 0) << out;
  const ResultFile a = read_result(first), b = read_result(warm);
  EXPECT_EQ(b.get_int("initial_plan_sum_of_loss", warm), a.get_int("sum_of_loss", first));
  EXPECT_LE(b.get_int("sum_of_loss", warm), a.get_int("sum_of_loss", first));
  EXPECT_GE(b.get_int("comp_time_initial_solution", warm), 0);

  // Another instance's plan, a file that is not a result, and a mode that does not search.
  const std::string other = dir.path() + "/other.txt";
  out = run("-m " + map + " -i " + scen_b + " -N 3 -t 1 --mode lacam -o " + other, &rc);
  ASSERT_EQ(rc, 0) << out;
  out = run(inst + "-t 0.3 --mode lacam-star --init-plan " + other, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("--init-plan " + other + ": not a solution of this instance"),
            std::string::npos)
      << out;
  out = run(inst + "-t 0.3 --mode lacam-star --init-plan " + scen_a, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find(scen_a), std::string::npos) << out;
  out = run(inst + "-t 0.3 --mode cspibt --init-plan " + first, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("--init-plan warm-starts one search"), std::string::npos) << out;
}

TEST_F(SolveCli, BadInputFailsWithAMessage) {
  int rc = 0;
  std::string out = run("-m " + map + " -i " + scen_a + " -N 4 --mode lacam4", &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("unknown mode 'lacam4'"), std::string::npos) << out;
  out = run("-m " + map + " -i " + scen_a + " -N 4 --mode lagat --model " + dir.path() + "/none.pt",
            &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("none.pt"), std::string::npos) << out;
  out = run("-m no-such-layout -i " + scen_a + " -N 4 --mode lacam", &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("no-such-layout"), std::string::npos) << out;
  out = run("-m " + map + " -i " + scen_a + " -N 9 --mode lacam", &rc);
  EXPECT_EQ(rc, 2) << out;
}

TEST_F(SolveCli, BatchWritesResultsAndResumes) {
  const std::string index = dir.file("index.csv",
                                     "id,map,scen,agents,seed,kind\n"
                                     "i0,m.map,a.scen,4,1,eval\n"
                                     "i1,m.map,b.scen,3,2,eval\n");
  const std::string out_dir = dir.path() + "/out";
  int rc = 0;
  std::string out = run(
      "--index " + index + " --out " + out_dir + " --mode lacam,lacam-star -t 0.3 --no-progress",
      &rc);
  ASSERT_EQ(rc, 0) << out;
  const CsvTable t = read_csv(out_dir + "/results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    EXPECT_EQ(t.at(r, "solved"), "1");
    EXPECT_GE(std::stoi(t.at(r, "soc")), std::stoi(t.at(r, "soc_lb")));
    EXPECT_GE(std::stod(t.at(r, "first_ms")), 0);
    const std::string file =
        out_dir + "/results/" + t.at(r, "solver") + "/" + t.at(r, "id") + ".txt";
    EXPECT_TRUE(std::filesystem::exists(file)) << file;
  }
  EXPECT_EQ(t.at(0, "solver"), "lacam");
  EXPECT_EQ(t.at(1, "solver"), "lacam-star");
  out = run(
      "--index " + index + " --out " + out_dir + " --mode lacam,lacam-star -t 0.3 --no-progress",
      &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("4 skipped"), std::string::npos) << out;
  // A corrupted result is solved again.
  std::ofstream(out_dir + "/results/lacam/i1.txt") << "garbage\n";
  out = run("--index " + index + " --out " + out_dir + " --mode lacam -t 0.3 --no-progress", &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("1 solved, 1 skipped"), std::string::npos) << out;
}

// The shipped fine-tuned model is picked by the map's cells: the built-in name and a
// .map file with the same grid both get models/dense-warehouse; another map gets the
// pre-trained default.
TEST_F(SolveCli, SolvePicksTheShippedFineTunedModels) {
  namespace fs = std::filesystem;
  const fs::path models = fs::path(__FILE__).parent_path() / "../../../models";
  int shipped = 0;
  for (const std::string layout : {"dense-warehouse", "dense-room", "dense-maze"}) {
    if (!fs::exists(models / layout / "model.h5")) continue;
    ++shipped;
    const std::string scen = eval_scen(layout);
    ASSERT_FALSE(scen.empty());
    const std::string file = dir.path() + "/" + layout + "/maps/" + layout + ".map";
    for (const std::string& m : {layout, file}) {
      const std::string result = dir.path() + "/picked.txt";
      int rc = 0;
      const std::string out = run("-m " + m + " -i " + scen + " -N 8 -t 1 --models-dir " +
                                      models.string() + " -o " + result,
                                  &rc);
      ASSERT_EQ(rc, 0) << out;
      const ResultFile r = read_result(result);
      ASSERT_NE(r.find("model_choice"), nullptr);
      EXPECT_EQ(*r.find("model_choice"), "fine-tuned") << m;
      EXPECT_NE(r.find("model")->find(layout + "/model.pt"), std::string::npos) << m;
    }
  }
  if (shipped == 0) GTEST_SKIP() << "no shipped fine-tuned model";
  int rc = 0;
  const std::string other = dir.path() + "/other.txt";
  const std::string out = run(
      "-m " + map + " -i " + scen_a + " -N 4 -t 1 --models-dir " + models.string() + " -o " + other,
      &rc);
  ASSERT_EQ(rc, 0) << out;
  const ResultFile r = read_result(other);
  EXPECT_EQ(*r.find("model_choice"), "pre-trained");
  // The default is shipped: models/<kPretrainedModel>/ with both backends' files.
  EXPECT_NE(r.find("model")->find(std::string(kPretrainedModel) + "/model.pt"), std::string::npos)
      << *r.find("model");
  EXPECT_TRUE(fs::exists(models / kPretrainedModel / "model.h5"));
  EXPECT_TRUE(fs::exists(models / kPretrainedModel / "model.json"));
}

TEST_F(SolveCli, TraceRecordsTheLagatSearchAndRenderOutlinesReleasedAgents) {
  const std::string model =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "no shipped model";
  const std::string result = dir.path() + "/r.txt", trace = dir.path() + "/trace.csv";
  int rc = 0;
  std::string log = run("-m " + map + " -i " + scen_a + " -N 4 -t 2 -o " + result +
                            " --mode lagat --no-fallback --model " + model + " --trace " + trace,
                        &rc);
  ASSERT_EQ(rc, 0) << log;
  const CsvTable t = read_csv(trace);
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(t.header.front(), "event");
  EXPECT_EQ(t.at(0, "event"), "guide");
  EXPECT_EQ(t.at(0, "agents"), "4");
  const double top = std::stod(t.at(0, "top_prob_mean"));
  EXPECT_GT(top, 0.2);  // at least a uniform policy's 1/5
  EXPECT_LE(top, 1.0);
  // a trace naming agents 1 and 3: those two are outlined
  const std::string fake = dir.file("fake.csv", "event,released\nrelease,1;3\n");
  log = run("render -m " + map + " -i " + scen_a + " " + result + " --trace " + fake + " -o " +
                dir.path() + "/r.svg",
            &rc);
  ASSERT_EQ(rc, 0) << log;
  const std::string svg = read_file(dir.path() + "/r.svg");
  size_t dashed = 0;
  for (size_t at = svg.find("stroke-dasharray"); at != std::string::npos;
       at = svg.find("stroke-dasharray", at + 1))
    ++dashed;
  EXPECT_EQ(dashed, 2u);
  EXPECT_NE(svg.find("dashed: released from guidance by deadlock detection"), std::string::npos);
  // --trace is for one lagat run
  log = run("-m " + map + " -i " + scen_a + " -N 4 --mode lacam --trace " + trace, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(log.find("--trace records one lagat run"), std::string::npos) << log;
}

TEST_F(SolveCli, ShippedModelModes) {
  const std::string model =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "no shipped model";
  for (const char* mode : {"lagat", "cspibt"}) {
    const std::string result = dir.path() + "/" + mode + ".txt";
    int rc = 0;
    // LaGAT is complete, so it must solve; the limit only has to be generous enough not to
    // make this a timing test on a loaded machine (the weak shipped model needs ~0.8 s idle).
    std::string out = run("-m " + map + " -i " + scen_a + " -N 4 -t 20 -o " + result + " --mode " +
                              mode + " --model " + model,
                          &rc);
    if (std::string(mode) == "cspibt" && rc == 3) continue;  // the policy alone may fail
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("(eigen backend)"), std::string::npos) << out;
    EXPECT_NE(read_file(result).find("model_backend=eigen"), std::string::npos);
    out = run("check -m " + map + " -i " + scen_a + " -N 4 " + result, &rc);
    EXPECT_EQ(rc, 0) << out;
  }
}

// --backend torch runs libtorch where the build has it and says so where it does not;
// the Eigen backend needs model.h5 and says how to write it.
TEST_F(SolveCli, InferenceBackends) {
  const std::string model =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "no shipped model";
  const std::string result = dir.path() + "/torch.txt";
  int rc = 0;
  std::string out = run("-m " + map + " -i " + scen_a + " -N 4 -t 2 -o " + result +
                            " --mode lagat --backend torch --model " + model,
                        &rc);
  if (out.find("has no libtorch") != std::string::npos) {
    EXPECT_EQ(rc, 2) << out;
  } else {
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(read_file(result).find("model_backend=torch-cpu"), std::string::npos);
  }
  out =
      run("-m " + map + " -i " + scen_a + " -N 4 -t 1 --mode lagat --backend onnx --model " + model,
          &rc);
  EXPECT_NE(rc, 0) << out;
  // A model directory without model.h5 (as train wrote it before model.h5 existed).
  std::filesystem::create_directories(dir.path() + "/old");
  for (const char* f : {"model.pt", "model.json"})
    std::filesystem::copy_file(std::filesystem::path(model).parent_path() / f,
                               dir.path() + "/old/" + f);
  out = run("-m " + map + " -i " + scen_a + " -N 4 -t 1 --mode lagat --model " + dir.path() +
                "/old/model.pt",
            &rc);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("model.h5: not found"), std::string::npos) << out;
  EXPECT_NE(out.find("train export-h5"), std::string::npos) << out;
}

// Without --model, solve takes the model of --models-dir fine-tuned on the input map
// (model.json's target_map.fingerprint, whatever the map file is called),
// else the pre-trained default (kPretrainedModel), and says which in its log and result.txt.
TEST_F(SolveCli, PicksTheModelFineTunedOnTheInputMap) {
  namespace fs = std::filesystem;
  const fs::path shipped = fs::path(__FILE__).parent_path() / "../../../models/magat-quick";
  if (!fs::exists(shipped / "model.h5")) GTEST_SKIP() << "no shipped model";
  const fs::path models = dir.path() + "/models";
  for (const char* name : {kPretrainedModel, "tuned-m"}) {
    fs::create_directories(models / name);
    for (const char* f : {"model.pt", "model.h5", "model.json"})
      fs::copy_file(shipped / f, models / name / f);
  }
  ModelMetadata tuned = read_model_metadata((models / "tuned-m/model.json").string());
  tuned.target_map = {{"fingerprint", map_fingerprint(load_grid(map))}, {"name", "m"}};
  write_model_metadata((models / "tuned-m/model.json").string(), tuned);
  // The same cells under another name, and a map one cell apart.
  const std::string renamed = dir.file("renamed.map", kMap);
  std::string other_text = kMap;
  other_text[other_text.find("......@.") + 5] = '@';  // (5, 7)
  const std::string other = dir.file("other.map", other_text);
  const std::pair<std::string, std::string> cases[] = {
      {map, "tuned-m"}, {renamed, "tuned-m"}, {other, kPretrainedModel}};
  for (const auto& [m, expected] : cases) {
    const std::string result = dir.path() + "/pick.txt";
    int rc = 0;
    const std::string out = run("-m " + m + " -i " + scen_a + " -N 4 -t 1 -o " + result +
                                    " --models-dir " + models.string(),
                                &rc);
    ASSERT_EQ(rc, 0) << out;
    const std::string text = read_file(result);
    EXPECT_NE(text.find("model=" + (models / expected / "model.pt").string() + "\n"),
              std::string::npos)
        << m << "\n"
        << text;
    const bool fine_tuned = expected == "tuned-m";
    EXPECT_NE(text.find(fine_tuned ? "model_choice=fine-tuned" : "model_choice=pre-trained"),
              std::string::npos)
        << text;
    EXPECT_NE(out.find(fine_tuned ? "fine-tuned on this map (m)" : "no model in"),
              std::string::npos)
        << out;
  }
  // A batch whose instances are all on m.map picks the same way; --model overrides.
  const std::string index = dir.file("index.csv",
                                     "id,map,scen,agents,seed,kind\n"
                                     "i0,m.map,a.scen,4,1,eval\n"
                                     "i1,renamed.map,b.scen,3,2,eval\n");
  int rc = 0;
  std::string out = run("--index " + index + " --out " + dir.path() +
                            "/batch -t 0.5 --models-dir " + models.string() + " --no-progress",
                        &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(read_file(dir.path() + "/batch/results/lagat/i1.txt").find("model_choice=fine-tuned"),
            std::string::npos);
  out = run("-m " + map + " -i " + scen_a + " -N 4 -t 1 -o " + dir.path() + "/given.txt --model " +
                (models / kPretrainedModel / "model.pt").string() + " --models-dir " +
                models.string(),
            &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(read_file(dir.path() + "/given.txt").find("model_choice=given"), std::string::npos);
  // A model folder with model.json and model.h5 only (as pip installs them) serves the
  // Eigen backend; the torch backend needs model.pt.
  fs::remove(models / "tuned-m" / "model.pt");
  out = run("-m " + map + " -i " + scen_a + " -N 4 -t 1 -o " + dir.path() +
                "/h5.txt --models-dir " + models.string(),
            &rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(read_file(dir.path() + "/h5.txt").find("model_choice=fine-tuned"), std::string::npos);
}

}  // namespace
}  // namespace lagat
