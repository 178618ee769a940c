#include "lagat/search/search_flags.hpp"

#include "lagat/util/error.hpp"

namespace lagat {

namespace {

// SearchConfig's numeric fields that have a command-line option.
// clang-format off
#define LAGAT_SEARCH_OPTION_FIELDS(X) \
  X(pibt_num)                         \
  X(crowded_density)                  \
  X(scatter_margin)                   \
  X(refiner_num)                      \
  X(refiner_group_size)               \
  X(refiner_sipp_max_nodes)           \
  X(recursive_rate)                   \
  X(recursive_time_limit_ms)          \
  X(recursive_time_share)             \
  X(recursive_pibt_num)               \
  X(recursive_rate_max)               \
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
  if (f.random_insert_init_node) c.random_insert_init_node = true;
  return c;
}

bool operator==(const SearchConfig& a, const SearchConfig& b) {
  return a.star == b.star && a.swap == b.swap && a.multi_thread == b.multi_thread &&
         a.pibt_num == b.pibt_num && a.crowded_density == b.crowded_density &&
         a.scatter == b.scatter && a.scatter_margin == b.scatter_margin && a.refiner == b.refiner &&
         a.refiner_num == b.refiner_num && a.refiner_group_size == b.refiner_group_size &&
         a.refiner_sipp_max_nodes == b.refiner_sipp_max_nodes &&
         a.recursive_rate == b.recursive_rate &&
         a.recursive_time_limit_ms == b.recursive_time_limit_ms &&
         a.recursive_time_share == b.recursive_time_share &&
         a.recursive_pibt_num == b.recursive_pibt_num &&
         a.recursive_adaptive == b.recursive_adaptive &&
         a.recursive_rate_max == b.recursive_rate_max &&
         a.random_insert_prob1 == b.random_insert_prob1 &&
         a.random_insert_prob2 == b.random_insert_prob2 &&
         a.random_insert_init_node == b.random_insert_init_node && a.objective == b.objective &&
         a.soc_polish_share == b.soc_polish_share && a.shortcut == b.shortcut &&
         a.shortcut_window == b.shortcut_window &&
         a.checkpoints_duration_ms == b.checkpoints_duration_ms && a.depth == b.depth &&
         a.unguided_rival == b.unguided_rival;
}

}  // namespace lagat
