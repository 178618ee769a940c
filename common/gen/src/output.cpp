#include "lagat/gen/output.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <filesystem>

#include "lagat/gen/index.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/progress.hpp"
#include "lagat/util/strings.hpp"

namespace fs = std::filesystem;

namespace lagat::gen {

namespace {

std::string first_difference(const std::string& a, const std::string& b) {
  const auto la = split(a, '\n'), lb = split(b, '\n');
  for (size_t i = 0; i < la.size() || i < lb.size(); ++i) {
    const std::string x = i < la.size() ? la[i] : "", y = i < lb.size() ? lb[i] : "";
    if (x != y) return "'" + x + "' there, '" + y + "' now";
  }
  return "";
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// Generates one instance and writes its files unless they are complete already.
bool write_one(const std::string& out_dir, const InstanceSpec& s, const MakeInstance& make,
               bool per_instance_map) {
  const std::string map_path = out_dir + "/" + s.map, scen_path = out_dir + "/" + s.scen;
  if (exists(scen_path) && (!per_instance_map || exists(map_path))) return false;
  const Instance ins = make(s);
  check_instance(ins, s.id);
  if (ins.num_agents() != s.agents)
    throw Error(s.id + ": generated " + std::to_string(ins.num_agents()) + " agents, expected " +
                std::to_string(s.agents));
  if (per_instance_map) write_file_atomically(map_path, to_movingai_map(*ins.grid));
  write_file_atomically(scen_path, to_movingai_scen(ins, basename(s.map)));
  return true;
}

}  // namespace

void check_run_params(const std::string& out_dir, const std::string& params_text) {
  const std::string path = out_dir + "/gen_params.txt";
  if (exists(path)) {
    const std::string old = read_file(path);
    if (old == params_text) return;
    throw Error(path + ": this directory holds a run with other parameters (" +
                first_difference(old, params_text) + "); use a new --out or remove the directory");
  }
  write_file_atomically(path, params_text);
}

void write_shared_map(const std::string& out_dir, const std::string& rel, const Grid& grid) {
  const std::string path = out_dir + "/" + rel;
  const std::string text = to_movingai_map(grid);
  if (exists(path)) {
    if (read_file(path) == text) return;
    throw Error(path + ": a different map with this name is already there; use a new --out");
  }
  write_file_atomically(path, text);
}

RunSummary write_instances(const std::string& out_dir, const std::vector<InstanceSpec>& plan,
                           const Shard& shard, int jobs, const MakeInstance& make,
                           bool per_instance_maps, bool progress) {
  ensure_directory(out_dir + "/scens");
  if (per_instance_maps) ensure_directory(out_dir + "/maps");
  remove_stale_temporaries(out_dir, /*recursive=*/true);
  std::vector<const InstanceSpec*> owned;
  for (const auto& s : plan)
    if (shard.owns(s.k)) owned.push_back(&s);
  std::atomic<long long> generated{0};
  ProgressBar bar("instances", static_cast<long long>(owned.size()), progress);
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, owned.size(), [&](size_t i) {
      if (write_one(out_dir, *owned[i], make, per_instance_maps)) ++generated;
      bar.tick();
    });
  });
  bar.finish();
  std::vector<IndexRow> rows;
  rows.reserve(owned.size());
  for (const auto* s : owned) rows.push_back({s->id, s->map, s->scen, s->agents, s->seed, s->kind});
  RunSummary sum;
  sum.owned = static_cast<long long>(owned.size());
  sum.generated = generated.load();
  sum.skipped = sum.owned - sum.generated;
  sum.index_path = out_dir + "/" + shard_file_name("index", shard);
  write_index(sum.index_path, std::move(rows));
  return sum;
}

}  // namespace lagat::gen
