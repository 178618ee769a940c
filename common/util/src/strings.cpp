#include "lagat/util/strings.hpp"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "lagat/util/error.hpp"

namespace lagat {

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  size_t begin = 0;
  while (true) {
    const size_t end = s.find(sep, begin);
    if (end == std::string_view::npos) {
      out.emplace_back(s.substr(begin));
      return out;
    }
    out.emplace_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

std::string trim(std::string_view s) {
  auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

std::string format_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::optional<long long> parse_int(std::string_view s) {
  const std::string str(s);
  if (str.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(str.c_str(), &end, 10);
  if (errno != 0 || end != str.c_str() + str.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_double(std::string_view s) {
  const std::string str(s);
  if (str.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(str.c_str(), &end);
  if (errno != 0 || end != str.c_str() + str.size()) return std::nullopt;
  return v;
}

std::vector<int> parse_int_list(std::string_view s, const std::string& what) {
  std::vector<int> out;
  for (const auto& field : split(s, ',')) {
    const auto v = parse_int(trim(field));
    if (!v)
      throw Error(what + ": '" + std::string(s) + "' is not a comma-separated list of integers");
    out.push_back(static_cast<int>(*v));
  }
  return out;
}

std::string basename(std::string_view path) {
  const size_t slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

}  // namespace lagat
