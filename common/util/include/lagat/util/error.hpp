#pragma once
// Errors that name what went wrong and where: every parser and stage throws
// lagat::Error, and each main() turns it into one clear line and exit code.
#include <stdexcept>
#include <string>

namespace lagat {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& msg) : std::runtime_error(msg) {}
};

// "<file>:<line>: <what>" (line omitted when 0).
class ParseError : public Error {
 public:
  ParseError(const std::string& file, int line, const std::string& what)
      : Error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what),
        file_(file),
        line_(line) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace lagat
