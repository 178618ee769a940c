#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lagat {

// Splits on every occurrence of `sep` (empty fields kept).
std::vector<std::string> split(std::string_view s, char sep);
// The inverse of split: the parts with `sep` between them.
std::string join(const std::vector<std::string>& parts, const std::string& sep);
// Strips ASCII whitespace (and a trailing '\r') from both ends.
std::string trim(std::string_view s);
bool starts_with(std::string_view s, std::string_view prefix);
// Whole-string integer / floating parses; nullopt on any junk or overflow.
std::optional<long long> parse_int(std::string_view s);
// A number as std::ostream prints it ("1", "0.5", "1e-06"): table and file fields.
std::string format_number(double v);
std::optional<double> parse_double(std::string_view s);
// Comma-separated list of integers ("16,24,32"); throws lagat::Error naming `what`.
std::vector<int> parse_int_list(std::string_view s, const std::string& what);
// The file name without its directories ("a/b/c.map" -> "c.map").
std::string basename(std::string_view path);

}  // namespace lagat
