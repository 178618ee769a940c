#include "lagat/util/shard.hpp"

#include <cstdlib>

#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace {
Shard checked(long long i, long long n, const std::string& origin) {
  if (n < 1 || i < 0 || i >= n)
    throw Error(origin + ": shard " + std::to_string(i) + "/" + std::to_string(n) +
                " is invalid (need 0 <= i < N)");
  return Shard{static_cast<int>(i), static_cast<int>(n)};
}
}  // namespace

Shard parse_shard(const std::string& spec) {
  if (!spec.empty()) {
    const auto parts = split(spec, '/');
    const auto i = parts.size() == 2 ? parse_int(parts[0]) : std::nullopt;
    const auto n = parts.size() == 2 ? parse_int(parts[1]) : std::nullopt;
    if (!i || !n) throw Error("--shard: '" + spec + "' is not of the form i/N");
    return checked(*i, *n, "--shard");
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return Shard{};
  const auto i = parse_int(id), n = parse_int(count);
  if (!i || !n) throw Error("SLURM_ARRAY_TASK_ID/COUNT are not integers");
  long long min = 0;
  if (const char* m = std::getenv("SLURM_ARRAY_TASK_MIN")) min = parse_int(m).value_or(0);
  return checked(*i - min, *n, "SLURM_ARRAY_TASK_ID");
}

}  // namespace lagat
