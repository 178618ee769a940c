#pragma once
// Crash-safe output: write everything to "<path>.tmp.<pid>", then rename over
// <path>. A killed job leaves either the old file or the complete new one.
#include <fstream>
#include <functional>
#include <string>

namespace lagat {

// Calls `write(out)`; on success renames the temporary onto `path`, creating
// parent directories. On any exception the temporary is removed and the
// exception propagates; `path` is untouched.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);
void write_file_atomically(const std::string& path, const std::string& contents);

// Creates `dir` and its parents; throws lagat::Error on failure.
void ensure_directory(const std::string& dir);

// Whole file into a string; throws lagat::Error naming the file when unreadable.
std::string read_file(const std::string& path);

}  // namespace lagat
