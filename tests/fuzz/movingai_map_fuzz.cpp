// MovingAI .map text: parse, and a parsed grid survives its own writer.
#include "fuzz_util.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat::fuzz {

void check_movingai_map(const std::string& t) {
  value_or_error([&] {
    const lagat::Grid g = lagat::parse_movingai_map(t, "fuzz.map");
    const lagat::Grid again = lagat::parse_movingai_map(lagat::to_movingai_map(g), "again.map");
    if (lagat::map_fingerprint(again) != lagat::map_fingerprint(g) ||
        again.num_vertices() != g.num_vertices())
      fail("to_movingai_map does not round-trip");
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_movingai_map)
