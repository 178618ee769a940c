#include "lagat/search/search_flags.hpp"

#include <charconv>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <vector>

#include "lagat/util/enum_names.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

// SearchConfig's numeric fields that have a command-line option.
// clang-format off
#define LAGAT_SEARCH_OPTION_FIELDS(X) \
  X(threads)                          \
  X(anytime)                          \
  X(pibt_num)                         \
  X(crowded_density)                  \
  X(narrow_share)                     \
  X(scatter_margin)                   \
  X(refiner_num)                      \
  X(refiner_group_size)               \
  X(refiner_min_group_size)           \
  X(refiner_sipp_max_nodes)           \
  X(refiner_neighborhood)             \
  X(refiner_size_rule)                \
  X(refiner_seed_rule)                \
  X(refiner_seed_top_k)               \
  X(refiner_walk)                     \
  X(refiner_order)                    \
  X(refiner_temperature)              \
  X(refiner_orders)                   \
  X(refiner_perturb)                  \
  X(refiner_perturb_after)            \
  X(refiner_stall_group_size)         \
  X(refiner_stall_steps)              \
  X(refiner_restart_ms)               \
  X(refiner_restart_budget_ms)        \
  X(refiner_adopt_after_ms)           \
  X(refiner_race_starts)              \
  X(refiner_race_share)               \
  X(refiner_fresh_plans_at_once)      \
  X(recursive_rate)                   \
  X(recursive_time_limit_ms)          \
  X(recursive_time_share)             \
  X(recursive_pibt_num)               \
  X(recursive_rate_max)               \
  X(graph_memory_mb)                  \
  X(random_insert_prob1)              \
  X(random_insert_prob2)              \
  X(objective)                        \
  X(soc_polish_share)                 \
  X(shortcut_window)                  \
  X(checkpoints_duration_ms)
// clang-format on

// Copies field `name` from `from` to `to`; false when it is not a numeric option.
bool copy_field(const std::string& name, const SearchConfig& from, SearchConfig* to) {
#define LAGAT_COPY(f) \
  if (name == #f) {   \
    to->f = from.f;   \
    return true;      \
  }
  LAGAT_SEARCH_OPTION_FIELDS(LAGAT_COPY)
#undef LAGAT_COPY
  return false;
}

}  // namespace

namespace {
constexpr EnumName<AnytimeMode> kAnytimeModeNames[] = {{AnytimeMode::kAuto, "auto"},
                                                       {AnytimeMode::kRefine, "refine"},
                                                       {AnytimeMode::kSearch, "search"}};
}  // namespace

const char* to_string(AnytimeMode m) { return enum_name(m, kAnytimeModeNames); }

AnytimeMode parse_anytime_mode(const std::string& name) {
  return parse_enum_name(name, kAnytimeModeNames, "anytime mode");
}

const std::set<std::string>& search_option_fields() {
#define LAGAT_NAME(f) #f,
  static const std::set<std::string> names = {LAGAT_SEARCH_OPTION_FIELDS(LAGAT_NAME)};
#undef LAGAT_NAME
  return names;
}

SearchConfig to_search_config(const SearchFlags& f) {
  SearchConfig c = f.values;
  if (f.no_all) {
    c = SearchConfig::vanilla();
    for (const std::string& name : f.given)
      if (!copy_field(name, f.values, &c))
        throw Error("to_search_config: '" + name + "' is not a search option");
  }
  if (f.no_star) c.star = false;
  if (f.no_swap) c.swap = false;
  if (f.no_multi_thread) c.multi_thread = false;
  if (f.no_scatter) c.scatter = false;
  if (f.no_refiner) c.refiner = false;
  if (f.no_recursive_adaptive) c.recursive_adaptive = false;
  if (f.refiner_share) c.refiner_share = true;
  if (f.refiner_independent) c.refiner_independent = true;
  if (f.random_insert_init_node) c.random_insert_init_node = true;
  return c;
}

namespace {

// Every field of `c` with its value as text, in describe()'s order (doubles exact: the
// shortest text that reads back as the same double).
std::vector<SearchChange> fields_of(const SearchConfig& c) {
  std::vector<SearchChange> out;
  auto put = [&out](const char* name, const auto& v, bool option) {
    using T = std::decay_t<decltype(v)>;
    std::ostringstream o;
    if constexpr (std::is_enum_v<T>) {
      o << to_string(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      o << std::string_view(buf, static_cast<size_t>(r.ptr - buf));
    } else {
      o << v;
    }
    out.push_back({name, o.str(), option});
  };
  put("star", c.star, false);
  put("swap", c.swap, false);
  put("multi_thread", c.multi_thread, false);
  put("scatter", c.scatter, false);
  put("refiner", c.refiner, false);
  put("refiner_share", c.refiner_share, false);
  put("refiner_independent", c.refiner_independent, false);
  put("recursive_adaptive", c.recursive_adaptive, false);
  put("random_insert_init_node", c.random_insert_init_node, false);
  put("shortcut", c.shortcut, false);
  put("depth", c.depth, false);
  put("unguided_rival", c.unguided_rival, false);
#define LAGAT_PUT(f) put(#f, c.f, true);
  LAGAT_SEARCH_OPTION_FIELDS(LAGAT_PUT)
#undef LAGAT_PUT
  return out;
}

}  // namespace

std::string describe(const std::vector<SearchChange>& fields) {
  std::string out;
  for (const SearchChange& f : fields) out += (out.empty() ? "" : " ") + f.field + "=" + f.value;
  return out;
}

std::string describe(const SearchConfig& c) { return describe(fields_of(c)); }

std::vector<SearchChange> search_changes(const SearchConfig& c, const SearchConfig& base) {
  std::vector<SearchChange> out;
  const auto a = fields_of(c), b = fields_of(base);
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].value != b[k].value) out.push_back(a[k]);
  return out;
}

std::string describe_changes(const SearchConfig& c, const SearchConfig& base) {
  return describe(search_changes(c, base));
}

bool operator==(const SearchConfig& a, const SearchConfig& b) { return describe(a) == describe(b); }

}  // namespace lagat
