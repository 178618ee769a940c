#include "lagat/batch/batch_settings.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

std::string settings_path(const std::string& table_path) {
  const std::string ext = ".csv";
  const bool csv = table_path.size() >= ext.size() &&
                   table_path.compare(table_path.size() - ext.size(), ext.size(), ext) == 0;
  return (csv ? table_path.substr(0, table_path.size() - ext.size()) : table_path) + ".settings";
}

void write_settings(const std::string& path, const BatchSettings& settings) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# lagat batch settings: the table beside this file was written with these\n";
    for (const auto& [key, value] : settings) {
      if (key.empty() || key.find_first_of("=\n") != std::string::npos ||
          value.find('\n') != std::string::npos)
        throw Error(path + ": setting '" + key + "' cannot be written on one line");
      out << key << "=" << value << "\n";
    }
  });
}

BatchSettings read_settings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open the settings file");
  BatchSettings out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0) throw ParseError(path, n, "expected key=value");
    std::string key = line.substr(0, eq);
    if (find_setting(out, key)) throw ParseError(path, n, "duplicate setting '" + key + "'");
    out.emplace_back(std::move(key), line.substr(eq + 1));
  }
  return out;
}

const std::string* find_setting(const BatchSettings& s, const std::string& key) {
  for (const auto& [k, v] : s)
    if (k == key) return &v;
  return nullptr;
}

std::string first_difference(const BatchSettings& a, const BatchSettings& b,
                             const std::vector<std::string>& ignore) {
  auto ignored = [&](const std::string& k) {
    return std::find(ignore.begin(), ignore.end(), k) != ignore.end();
  };
  for (const auto* side : {&a, &b}) {
    const BatchSettings& other = side == &a ? b : a;
    for (const auto& [k, v] : *side) {
      if (ignored(k)) continue;
      const std::string* w = find_setting(other, k);
      if (!w || *w != v) return k;
    }
  }
  return "";
}

}  // namespace lagat
