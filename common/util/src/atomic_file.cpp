#include "lagat/util/atomic_file.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "lagat/util/error.hpp"

namespace fs = std::filesystem;

namespace lagat {

void ensure_directory(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create directory: " + ec.message());
}

namespace {

const std::string& host_name() {
  static const std::string name = [] {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return std::string("host");
    std::string h(buf);
    for (char& c : h)
      if (c == '/' || c == '-') c = '_';  // '-' separates the pid
    return h;
  }();
  return name;
}

// The pid of a temporary of this host ("<name>.tmp.<host>-<pid>"), or -1.
long temporary_pid(const std::string& name) {
  const std::string mark = ".tmp." + host_name() + "-";
  const size_t at = name.rfind(mark);
  if (at == std::string::npos) return -1;
  const std::string digits = name.substr(at + mark.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

}  // namespace

std::string temporary_path(const std::string& path) {
  return path + ".tmp." + host_name() + "-" + std::to_string(::getpid());
}

int remove_stale_temporaries(const std::string& dir, bool recursive) {
  int removed = 0;
  std::error_code ec;
  auto visit = [&](const fs::directory_entry& e) {
    const long pid = temporary_pid(e.path().filename().string());
    if (pid <= 0 || pid == ::getpid()) return;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) return;  // still running
    std::error_code rm;
    if (fs::remove_all(e.path(), rm) > 0) ++removed;
  };
  if (!fs::is_directory(dir, ec)) return 0;
  if (recursive) {
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      visit(*it);
  } else {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) visit(*it);
  }
  if (removed > 0)
    spdlog::info("removed {} temporary files left in {} by a killed run", removed, dir);
  return removed;
}

void write_through_temporary(const std::string& path,
                             const std::function<void(const std::string& tmp)>& write) {
  const fs::path target(path);
  if (target.has_parent_path()) ensure_directory(target.parent_path().string());
  const std::string tmp = temporary_path(path);
  try {
    write(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw RunError(path + ": cannot rename temporary file into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  write_through_temporary(path, [&](const std::string& tmp) {
    errno = 0;
    std::ofstream out(tmp, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out)
      throw Error(path + ": cannot write (temporary " + tmp + ": " + std::strerror(errno) + ")");
    write(out);
    out.flush();
    if (!out)
      throw RunError(path + ": write failed (" + (errno ? std::strerror(errno) : "disk full?") +
                     "); the previous file, if any, is untouched");
  });
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  write_file_atomically(path, [&](std::ostream& out) { out << contents; });
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> files_in_subfolders(const std::string& dir, const std::string& name) {
  std::error_code ec;
  std::vector<fs::path> dirs;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory() && fs::exists(e.path() / name)) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  std::vector<std::string> files;
  for (const fs::path& d : dirs) files.push_back((d / name).string());
  return files;
}

}  // namespace lagat
