// POGEMA-style map text ('.'/'#' rows): parse, and the grid's MovingAI text
// reads back as the same cells.
#include "fuzz_util.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat::fuzz {

void check_pogema_map(const std::string& t) {
  value_or_error([&] {
    const lagat::Grid g = lagat::parse_pogema_map(t, "fuzz.txt");
    const lagat::Grid again = lagat::parse_movingai_map(lagat::to_movingai_map(g), "again.map");
    if (lagat::map_fingerprint(again) != lagat::map_fingerprint(g))
      fail("a POGEMA map does not survive to_movingai_map");
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_pogema_map)
