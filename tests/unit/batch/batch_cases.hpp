#pragma once
// Shared fixtures of the batch tests: an index of plain rows and a plan whose
// tasks are (row, variant x|y) and whose table is id,variant,value.
#include <string>

#include "lagat/batch/batch_runner.hpp"
#include "test_util.hpp"

namespace lagat::test {

// dir/<prefix>index.csv with rows i0..i<rows-1> (maps/m.map, scens/i<k>.scen, 4 agents, seed k).
inline std::string write_index_of(const ScratchDir& dir, int rows, const std::string& prefix = "") {
  std::string s = "id,map,scen,agents,seed,kind\n";
  for (int k = 0; k < rows; ++k)
    s += "i" + std::to_string(k) + ",maps/m.map,scens/i" + std::to_string(k) + ".scen,4," +
         std::to_string(k) + ",t\n";
  return dir.file(prefix + "index.csv", s);
}

inline BatchPlan plan_for(const std::string& index, const std::string& out) {
  BatchPlan p;
  p.stage = "test";
  p.index_path = index;
  p.out_dir = out;
  p.table_stem = "table";
  p.header = {"id", "variant", "value"};
  p.variants = {"x", "y"};
  p.variant_column = 1;
  p.progress = false;
  return p;
}

}  // namespace lagat::test
