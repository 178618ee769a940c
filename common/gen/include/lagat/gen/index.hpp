#pragma once
// Merging the index.csv files of a sharded gen_instances run. Reading and writing
// an index (and its rules) is lagat/mapf/instance_index.hpp, shared by every stage.
#include <string>
#include <vector>

#include "lagat/mapf/instance_index.hpp"

namespace lagat::gen {

// Concatenates the rows of `inputs` into `out_path` (sorted by id; map/scen paths
// rewritten relative to out_path's directory). Throws on duplicate ids. Returns the
// number of rows.
size_t merge_index(const std::vector<std::string>& inputs, const std::string& out_path);

}  // namespace lagat::gen
