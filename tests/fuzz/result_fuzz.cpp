// lacam3 result.txt text: parse; what parses survives format_result; and when
// its starts and goals are an instance on the fixed map (the built-in
// dense-maze), check_result judges the solution without crashing.
#include <memory>

#include "fuzz_util.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/mapf/result_io.hpp"

namespace {

bool same(const lagat::ResultFile& a, const lagat::ResultFile& b) {
  return a.fields == b.fields && a.starts == b.starts && a.goals == b.goals &&
         a.solution == b.solution;
}

// The instance the file describes on `grid`, or nothing when a cell is off it.
bool instance_on(const std::shared_ptr<const lagat::Grid>& grid, const lagat::ResultFile& r,
                 lagat::Instance* ins) {
  if (r.starts.size() != r.goals.size() || r.starts.empty()) return false;
  ins->grid = grid;
  for (size_t i = 0; i < r.starts.size(); ++i) {
    for (const lagat::Cell& c : {r.starts[i], r.goals[i]})
      if (!grid->in_bounds(c.x, c.y) || grid->vertex(c.x, c.y) == lagat::kNoVertex) return false;
    ins->starts.push_back(grid->vertex(r.starts[i].x, r.starts[i].y));
    ins->goals.push_back(grid->vertex(r.goals[i].x, r.goals[i].y));
  }
  return true;
}

}  // namespace

namespace lagat::fuzz {

void check_result(const std::string& t) {
  static const auto grid =
      std::make_shared<const lagat::Grid>(*lagat::gen::builtin_layout("dense-maze"));
  value_or_error([&] {
    const lagat::ResultFile r = lagat::parse_result(t, "fuzz/result.txt");
    const lagat::ResultFile again = lagat::parse_result(lagat::format_result(r), "again.txt");
    if (!same(r, again)) fail("format_result does not round-trip");
    lagat::Instance ins;
    if (!instance_on(grid, r, &ins)) return;
    lagat::check_instance(ins, "fuzz/result.txt");
    const lagat::ResultCheck check = lagat::check_result(ins, r);
    if (check.valid != check.problem.empty())
      fail("check_result: valid=" + std::to_string(check.valid) + " but problem '" + check.problem +
           "'");
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_result)
