#pragma once
// `dataset pack`: expert solutions -> episodes. Reads index.csv (id, map, scen,
// agents, kind; paths relative to the CSV) and an expert output directory
// (DIR/solutions/<id>.txt in lacam3 result.txt format, DIR/expert.csv for the
// staged timeout used; docs/formats.md). Every solution is checked against its
// instance (check_result: find_violation plus the file's metric claims); only
// valid ones become episodes, the others are counted and listed.
#include <string>
#include <vector>

#include "lagat/dataset/trajectory_data.hpp"

namespace lagat {

struct PackSource {
  std::string index_csv;      // DIR/index.csv
  std::string solutions_dir;  // expert --out DIR (holds solutions/ and expert.csv)
};

struct PackRejection {
  std::string id;
  std::string reason;
};

struct PackReport {
  long long instances = 0;              // index rows read
  long long packed = 0;                 // valid solutions stored
  long long unsolved = 0;               // expert.csv says solved=0 (and no solution file)
  long long missing = 0;                // no solution file and no expert.csv verdict
  std::vector<PackRejection> rejected;  // solution files that failed validation
};

// Episodes of every valid solution, in index order (sources in order). Files are
// parsed and validated in parallel (TBB); the result does not depend on threads.
// Throws lagat::Error for an unreadable/malformed index.csv or expert.csv.
TrajectoryData collect_episodes(const std::vector<PackSource>& sources, PackReport* report,
                                bool progress = false);

// "id,reason" rows of report.rejected, for `<out>.rejected.csv`.
std::string rejections_csv(const PackReport& report);

}  // namespace lagat
