#include "lagat/dataset/pack.hpp"

#include <tbb/parallel_for.h>

#include <filesystem>
#include <map>
#include <optional>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/progress.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

namespace {

struct ExpertRow {
  bool solved = false;
  double timeout_s = std::numeric_limits<double>::quiet_NaN();
};

std::map<std::string, ExpertRow> read_expert_csv(const std::string& dir) {
  std::map<std::string, ExpertRow> rows;
  const fs::path path = fs::path(dir) / "expert.csv";
  if (!fs::exists(path)) return rows;
  const CsvTable t = read_csv(path.string());
  t.column("id");
  t.column("solved");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    ExpertRow e;
    e.solved = t.int_at(r, "solved") != 0;
    if (t.has_column("timeout_s")) e.timeout_s = t.double_at(r, "timeout_s");
    rows[t.at(r, "id")] = e;
  }
  return rows;
}

fs::path solutions_folder(const std::string& dir) {
  const fs::path sub = fs::path(dir) / "solutions";
  return fs::is_directory(sub) ? sub : fs::path(dir);
}

struct Job {
  std::string id, kind, map, scen;
  int agents = 0;
  fs::path solution;
  std::optional<ExpertRow> expert;
};

enum class Outcome { kPacked, kUnsolved, kMissing, kRejected };

struct Result {
  Outcome outcome = Outcome::kMissing;
  std::string reason;
  StoredMap map;
  Episode episode;
};

Result pack_one(const Job& job) {
  Result res;
  if (!fs::exists(job.solution)) {
    res.outcome = job.expert && !job.expert->solved ? Outcome::kUnsolved : Outcome::kMissing;
    return res;
  }
  try {
    const Instance ins = load_instance(job.map, job.scen, job.agents);
    if (ins.grid->num_vertices() > kMaxStoredVertices)
      throw Error("map " + job.map + " has " + std::to_string(ins.grid->num_vertices()) +
                  " free cells; int16 positions hold at most " +
                  std::to_string(kMaxStoredVertices));
    const ResultFile r = read_result(job.solution.string());
    const ResultCheck check = check_result(ins, r);
    if (!check.valid) throw Error(check.problem);
    res.episode = Episode::from_solution(to_solution(*ins.grid, r.solution), ins.goals);
    res.episode.instance_id = job.id;
    res.episode.kind = job.kind;
    res.episode.soc = check.metrics.soc;
    res.episode.soc_lb = check.metrics.soc_lb;
    if (job.expert) res.episode.timeout_s = job.expert->timeout_s;
    res.map = StoredMap::from_grid(*ins.grid, basename(job.map));
    res.outcome = Outcome::kPacked;
  } catch (const std::exception& e) {
    res.outcome = Outcome::kRejected;
    res.reason = e.what();
  }
  return res;
}

std::vector<Job> read_jobs(const PackSource& src) {
  const InstanceIndex index = read_index(src.index_csv);
  const auto expert = read_expert_csv(src.solutions_dir);
  const fs::path folder = solutions_folder(src.solutions_dir);
  std::vector<Job> jobs;
  for (const IndexRow& row : index.rows) {
    Job j;
    j.id = row.id;
    j.kind = row.kind;
    j.map = index.map_path(row);
    j.scen = index.scen_path(row);
    j.agents = row.agents;
    j.solution = folder / (j.id + ".txt");
    if (auto it = expert.find(j.id); it != expert.end()) j.expert = it->second;
    jobs.push_back(std::move(j));
  }
  return jobs;
}

}  // namespace

TrajectoryData collect_episodes(const std::vector<PackSource>& sources, PackReport* report,
                                bool progress) {
  std::vector<Job> jobs;
  for (const PackSource& s : sources) {
    auto more = read_jobs(s);
    jobs.insert(jobs.end(), std::make_move_iterator(more.begin()),
                std::make_move_iterator(more.end()));
  }
  std::vector<Result> results(jobs.size());
  ProgressBar bar("pack", static_cast<long long>(jobs.size()), progress);
  tbb::parallel_for(size_t{0}, jobs.size(), [&](size_t k) {
    results[k] = pack_one(jobs[k]);
    bar.tick();
  });
  bar.finish();
  TrajectoryData data;
  MapIndex maps(&data.maps);
  report->instances += static_cast<long long>(jobs.size());
  for (size_t k = 0; k < jobs.size(); ++k) {
    Result& r = results[k];
    switch (r.outcome) {
      case Outcome::kPacked:
        r.episode.map_id = maps.add(std::move(r.map));
        data.episodes.push_back(std::move(r.episode));
        ++report->packed;
        break;
      case Outcome::kUnsolved:
        ++report->unsolved;
        break;
      case Outcome::kMissing:
        ++report->missing;
        break;
      case Outcome::kRejected:
        report->rejected.push_back({jobs[k].id, r.reason});
        break;
    }
  }
  return data;
}

std::string rejections_csv(const PackReport& report) {
  std::string out = "id,reason\n";
  for (const auto& r : report.rejected) {
    std::string reason = r.reason;
    for (char& c : reason)
      if (c == ',' || c == '\n' || c == '"') c = ';';
    out += csv_line({r.id, reason});
    if (out.back() != '\n') out += '\n';
  }
  return out;
}

}  // namespace lagat
