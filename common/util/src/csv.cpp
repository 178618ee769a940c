#include "lagat/util/csv.hpp"

#include <sstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

int CsvTable::column(const std::string& name) const {
  for (size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  throw Error(path + ": no column '" + name + "' in the header");
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

const std::string& CsvTable::at(size_t row, const std::string& name) const {
  return rows.at(row)[column(name)];
}

long long CsvTable::int_at(size_t row, const std::string& name) const {
  const auto v = parse_int(at(row, name));
  if (!v)
    throw ParseError(path, row_lines.at(row),
                     "column '" + name + "': '" + at(row, name) + "' is not an integer");
  return *v;
}

double CsvTable::double_at(size_t row, const std::string& name) const {
  const auto v = parse_double(at(row, name));
  if (!v)
    throw ParseError(path, row_lines.at(row),
                     "column '" + name + "': '" + at(row, name) + "' is not a number");
  return *v;
}

CsvTable read_csv(const std::string& path) { return parse_csv(read_file(path), path); }

CsvTable parse_csv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  CsvTable t;
  t.path = origin;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty()) continue;
    auto fields = split(s, ',');
    for (auto& f : fields) f = trim(f);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw ParseError(origin, lineno,
                       "expected " + std::to_string(t.header.size()) + " fields, found " +
                           std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
    t.row_lines.push_back(lineno);
  }
  if (t.header.empty()) throw ParseError(origin, 0, "empty file (no header row)");
  return t;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += fields[i];
  }
  return out;
}

}  // namespace lagat
