#pragma once
// Crash-safe output: write everything to "<path>.tmp.<host>-<pid>", then rename
// over <path>. A killed job leaves either the old file or the complete new one,
// and a temporary that every stage removes when it runs again on that folder.
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace lagat {

// Calls `write(out)`; on success renames the temporary onto `path`, creating
// parent directories. On any exception the temporary is removed and the
// exception propagates; `path` is untouched.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);
void write_file_atomically(const std::string& path, const std::string& contents);
// The same for writers that open the file themselves (HDF5): `write(tmp)` writes the
// whole file at the temporary path `tmp`, which is then renamed onto `path`.
void write_through_temporary(const std::string& path,
                             const std::function<void(const std::string& tmp)>& write);

// "<path>.tmp.<host>-<pid>": this process's temporary for `path`.
std::string temporary_path(const std::string& path);

// Removes the temporaries ("*.tmp.<host>-<pid>") that processes of this host left
// in `dir` (and below, when `recursive`) when they were killed: those whose pid is
// no longer running. Temporaries of other hosts (a shared file system) and of
// running processes are kept. Logs (info) and returns how many were removed;
// never throws.
int remove_stale_temporaries(const std::string& dir, bool recursive = false);

// Creates `dir` and its parents; throws lagat::Error on failure.
void ensure_directory(const std::string& dir);

// Whole file into a string; throws lagat::Error naming the file when unreadable.
std::string read_file(const std::string& path);

// DIR/<sub>/<name> for each sub-folder of `dir` that holds `name`, in the sub-folders'
// order (e.g. the shipped models' model.json or selector.json); empty when `dir` is not
// a folder.
std::vector<std::string> files_in_subfolders(const std::string& dir, const std::string& name);

}  // namespace lagat
