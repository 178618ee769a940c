#pragma once
// Plain comma-separated tables (index.csv, expert.csv, results.csv): a header
// row, then rows of the same width. Fields never contain commas or quotes.
#include <string>
#include <vector>

namespace lagat {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;  // 1-based source line of each row, for errors

  // Column position; throws lagat::Error naming the file when absent.
  int column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& at(size_t row, const std::string& name) const;
  // Integer field; throws ParseError (file, line) when not an integer.
  long long int_at(size_t row, const std::string& name) const;
  double double_at(size_t row, const std::string& name) const;
};

// Throws ParseError with file and line on a ragged row or unreadable file.
CsvTable read_csv(const std::string& path);
// The same rules on text already read; `origin` names it in errors.
CsvTable parse_csv(const std::string& text, const std::string& origin);
std::string csv_line(const std::vector<std::string>& fields);

}  // namespace lagat
