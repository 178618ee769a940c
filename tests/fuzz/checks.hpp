#pragma once
// The fuzz targets' checks (tests/fuzz/<target>_fuzz.cpp), one per reader of
// outside files. Each returns normally when the reader returned a value or threw
// lagat::Error, and throws lagat::fuzz::Finding when an invariant broke.
#include <string>

namespace lagat::fuzz {

void check_movingai_map(const std::string& input);
void check_pogema_map(const std::string& input);
void check_scen(const std::string& input);
void check_result(const std::string& input);
void check_tables(const std::string& input);
void check_model_json(const std::string& input);
void check_store(const std::string& input);
void check_seed_prior(const std::string& input);

}  // namespace lagat::fuzz
