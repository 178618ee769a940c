// MovingAI .scen text on a fixed map (the built-in dense-maze, 21x21): what
// parse_scen accepts is a valid instance, and its own .scen text reads back the same.
#include <memory>

#include "fuzz_util.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/mapf/instance.hpp"

namespace lagat::fuzz {

void check_scen(const std::string& t) {
  static const auto grid =
      std::make_shared<const lagat::Grid>(*lagat::gen::builtin_layout("dense-maze"));
  value_or_error([&] {
    const lagat::Instance ins = lagat::parse_scen(grid, t, "fuzz.scen", 0);
    try {
      lagat::check_instance(ins, "fuzz.scen");
    } catch (const lagat::Error& e) {
      fail(std::string("parse_scen accepted an invalid instance: ") + e.what());
    }
    const lagat::Instance again =
        lagat::parse_scen(grid, lagat::to_movingai_scen(ins, "dense-maze"), "again.scen", 0);
    if (again.starts != ins.starts || again.goals != ins.goals)
      fail("to_movingai_scen does not round-trip");
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_scen)
