// Every committed fuzz input (the seed corpora and the regressions: inputs that
// once broke a reader) through the fuzz targets' checks, in the ordinary builds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "checks.hpp"

namespace fs = std::filesystem;

namespace {

using Check = void (*)(const std::string&);

const std::map<std::string, Check>& checks() {
  static const std::map<std::string, Check> m = {{"movingai_map", lagat::fuzz::check_movingai_map},
                                                 {"pogema_map", lagat::fuzz::check_pogema_map},
                                                 {"scen", lagat::fuzz::check_scen},
                                                 {"result", lagat::fuzz::check_result},
                                                 {"tables", lagat::fuzz::check_tables},
                                                 {"model_json", lagat::fuzz::check_model_json},
                                                 {"store", lagat::fuzz::check_store},
                                                 {"seed_prior", lagat::fuzz::check_seed_prior}};
  return m;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run_folder(const std::string& kind) {
  int n = 0;
  for (const auto& [target, check] : checks()) {
    const fs::path dir = fs::path(LAGAT_FUZZ_DIR) / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      SCOPED_TRACE(e.path().string());
      EXPECT_NO_THROW(check(bytes(e.path())));
      ++n;
    }
  }
  return n;
}

}  // namespace

TEST(FuzzInputs, EverySeedPassesItsReadersChecks) {
  EXPECT_GE(run_folder("corpus"), 7) << "no seed corpus in " << LAGAT_FUZZ_DIR;
}

TEST(FuzzInputs, EveryPastFindingNowEndsInAValueOrACleanError) {
  EXPECT_GE(run_folder("regressions"), 1);
}
