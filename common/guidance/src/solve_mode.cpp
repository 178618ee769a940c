#include "lagat/guidance/solve_mode.hpp"

#include "lagat/util/error.hpp"

namespace lagat {

SolverKind parse_solver_kind(const std::string& mode) {
  if (mode == "lagat") return SolverKind::kLagat;
  if (mode == "lacam") return SolverKind::kLacam;
  if (mode == "lacam-star" || mode == "lacam3") return SolverKind::kLacamStar;
  if (mode == "cspibt" || mode == "magat-cspibt") return SolverKind::kCsPibt;
  throw Error("unknown mode '" + mode + "' (valid: lagat, lacam, lacam-star, cspibt)");
}

std::string to_string(SolverKind k) {
  switch (k) {
    case SolverKind::kLagat:
      return "lagat";
    case SolverKind::kLacam:
      return "lacam";
    case SolverKind::kLacamStar:
      return "lacam-star";
    case SolverKind::kCsPibt:
      return "cspibt";
  }
  return "?";
}

std::string SolveOptions::name() const {
  if (!label.empty()) return label;
  std::string s = to_string(kind);
  const bool anytime = kind == SolverKind::kLagat || kind == SolverKind::kLacamStar;
  if (anytime && objective == Objective::kLoss) s += "-loss";
  if (kind != SolverKind::kLagat) return s;
  if (!deadlock_detection)
    s += "-no-dd";
  else if (dd_depth != 2)
    s += "-dd" + std::to_string(dd_depth);
  if (!lns) s += "-no-lns";
  if (!fallback) s += "-no-fallback";
  return s;
}

std::string describe(const SolveOptions& o) {
  return "kind=" + to_string(o.kind) +
         " deadlock_detection=" + std::to_string(o.deadlock_detection) +
         " dd_depth=" + std::to_string(o.dd_depth) + " lns=" + std::to_string(o.lns) +
         " fallback=" + std::to_string(o.fallback) + " max_steps=" + std::to_string(o.max_steps) +
         " encoder_cache=" + std::to_string(o.encoder_cache) +
         " objective=" + lagat::to_string(o.objective);
}

SearchConfig search_config_for(const SolveOptions& o) {
  switch (o.kind) {
    case SolverKind::kLacam:
      return SearchConfig::vanilla();
    case SolverKind::kLacamStar: {
      SearchConfig c;
      c.objective = o.objective;
      return c;
    }
    case SolverKind::kCsPibt:
      return SearchConfig::vanilla();  // unused
    case SolverKind::kLagat:
      break;
  }
  // LaGAT: LaCAM* whose successors come from ONE model-guided PIBT run per
  // constraint (guided candidates are deterministic, so Monte-Carlo samples
  // would repeat it), the swap operation kept, no space-utilisation hints (the
  // model replaces them), and after the first solution the expert's refiner
  // exactly as the expert runs it: LNS replans and recursive LaCAM* calls with
  // the adaptive split (docs/solve.md: LNS alone refined dense-warehouse 64
  // from 4899 to 4502, the expert's helpers to 3377 in the same 30 s). With
  // o.fallback, unguided LaCAM races it to the first solution (docs/solve.md).
  SearchConfig c;
  c.star = true;
  c.pibt_num = 1;
  c.scatter = false;
  c.refiner = o.lns;
  c.objective = o.objective;
  c.unguided_rival = o.fallback;
  return c;
}

}  // namespace lagat
