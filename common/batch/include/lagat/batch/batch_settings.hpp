#pragma once
// The settings a batch table was written with, in a file beside it:
// <table stem>.settings (expert.shard-2-of-8.settings next to
// expert.shard-2-of-8.csv), one "key=value" per line after a comment line. The
// runner writes stage, index (its fingerprint), index_rows, shard and variants;
// each stage adds what decides its results (expert: timeouts, search; solve: time
// limit, model). Merges refuse shard tables whose settings differ in anything but
// the shard.
#include <string>
#include <utility>
#include <vector>

namespace lagat {

using BatchSettings = std::vector<std::pair<std::string, std::string>>;

// "DIR/expert.shard-2-of-8.csv" -> "DIR/expert.shard-2-of-8.settings".
std::string settings_path(const std::string& table_path);
// Atomic; a value must be one line.
void write_settings(const std::string& path, const BatchSettings& settings);
// Throws lagat::ParseError (file, line) on a line without '=' or a duplicate key.
BatchSettings read_settings(const std::string& path);
// The value of `key`, or nullptr.
const std::string* find_setting(const BatchSettings& s, const std::string& key);
// The first key (other than those in `ignore`) whose value differs or that only
// one side has; empty when none.
std::string first_difference(const BatchSettings& a, const BatchSettings& b,
                             const std::vector<std::string>& ignore);

}  // namespace lagat
