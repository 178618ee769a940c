#include "lagat/batch/shard_merge.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "lagat/batch/batch_settings.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

namespace {

// Every table's settings, checked against shard 0's (all but the shard must agree).
BatchSettings check_settings(const BatchPlan& p, const std::vector<std::string>& tables,
                             const InstanceIndex& index) {
  BatchSettings first;
  for (size_t i = 0; i < tables.size(); ++i) {
    const std::string path = settings_path(tables[i]);
    if (!fs::exists(path))
      throw Error(tables[i] + ": no settings file " + fs::path(path).filename().string() +
                  " beside it (written by an older lagat, or not by " + p.stage + ")");
    const BatchSettings s = read_settings(path);
    if (i == 0) {
      first = s;
      const std::string* fp = find_setting(s, "index");
      if (!fp || *fp != index_fingerprint(index))
        throw Error(tables[0] + ": written for another index than " + p.index_path +
                    " (index fingerprint " + (fp ? *fp : "missing") + ", this index's " +
                    index_fingerprint(index) + ")");
      continue;
    }
    const std::string key = first_difference(first, s, {"shard"});
    if (!key.empty()) {
      const std::string* a = find_setting(first, key);
      const std::string* b = find_setting(s, key);
      throw Error(tables[i] + " and " + tables[0] + " were written with different settings: " +
                  key + " = '" + (b ? *b : "(none)") + "' vs '" + (a ? *a : "(none)") +
                  "'; rerun the odd shard with the others' settings");
    }
  }
  return first;
}

}  // namespace

ShardMergeResult merge_shard_tables(const BatchPlan& p) {
  const InstanceIndex index = read_index(p.index_path);
  const std::vector<std::string> tables = shard_file_set(p.out_dir, p.table_stem);
  const int n = static_cast<int>(tables.size());
  BatchSettings settings = check_settings(p, tables, index);

  std::vector<std::string> variants{""};
  if (p.variant_column >= 0) {
    const std::string* v = find_setting(settings, "variants");
    if (!v || v->empty()) throw Error(settings_path(tables[0]) + ": no 'variants' setting");
    variants = split(*v, ',');
  }
  std::map<std::string, size_t> row_of;  // id -> index row
  for (size_t r = 0; r < index.rows.size(); ++r) row_of[index.rows[r].id] = r;

  // key (id [+ "\t" + variant]) -> the row and where it came from
  std::map<std::string, std::pair<std::vector<std::string>, std::string>> rows;
  for (int i = 0; i < n; ++i) {
    const CsvTable t = read_csv(tables[i]);
    if (t.header != p.header)
      throw ParseError(tables[i], 1,
                       "columns are not " + p.stage + "'s (" + csv_line(p.header) + ")");
    for (size_t k = 0; k < t.rows.size(); ++k) {
      const std::vector<std::string>& row = t.rows[k];
      const std::string where = tables[i] + ":" + std::to_string(t.row_lines[k]);
      auto it = row_of.find(row[0]);
      if (it == row_of.end())
        throw Error(where + ": id '" + row[0] + "' is not in " + p.index_path);
      if (static_cast<int>(it->second % n) != i)
        throw Error(where + ": id '" + row[0] + "' belongs to shard " +
                    std::to_string(it->second % n) + ", not " + std::to_string(i));
      std::string key = row[0];
      if (p.variant_column >= 0) {
        const std::string& v = row[static_cast<size_t>(p.variant_column)];
        if (std::find(variants.begin(), variants.end(), v) == variants.end())
          throw Error(where + ": '" + v + "' is not one of the run's " +
                      p.header[p.variant_column] + "s (" + join(variants, ",") + ")");
        key += "\t" + v;
      }
      auto [at, fresh] = rows.emplace(key, std::make_pair(row, where));
      if (!fresh)
        throw Error(where + ": a second row for '" + row[0] + "' (first at " + at->second.second +
                    ")");
    }
  }

  std::vector<const std::vector<std::string>*> ordered;
  std::map<int, std::vector<std::string>> missing;  // shard -> ids
  for (size_t r = 0; r < index.rows.size(); ++r)
    for (const std::string& v : variants) {
      const std::string key =
          p.variant_column >= 0 ? index.rows[r].id + "\t" + v : index.rows[r].id;
      auto it = rows.find(key);
      if (it == rows.end())
        missing[static_cast<int>(r % n)].push_back(index.rows[r].id + (v.empty() ? "" : " " + v));
      else
        ordered.push_back(&it->second.first);
    }
  if (!missing.empty()) {
    std::string what;
    for (const auto& [shard, ids] : missing)
      what += (what.empty() ? "" : "; ") + std::string("shard ") + std::to_string(shard) + ": " +
              std::to_string(ids.size()) + " (first: " + ids.front() + ")";
    throw Error(p.out_dir + ": tasks without a row in their shard table (that shard did not " +
                "finish; rerun it with the same settings, it resumes): " + what);
  }

  ShardMergeResult result;
  result.table_path = (fs::path(p.out_dir) / (p.table_stem + ".csv")).string();
  result.shards = n;
  result.rows = ordered.size();
  for (auto& [key, value] : settings)
    if (key == "shard") value = Shard{}.str();
  write_file_atomically(result.table_path, [&](std::ostream& out) {
    out << csv_line(p.header) << "\n";
    for (const std::vector<std::string>* row : ordered) out << csv_line(*row) << "\n";
  });
  write_settings(settings_path(result.table_path), settings);
  return result;
}

}  // namespace lagat
