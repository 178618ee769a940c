#pragma once
// What every fuzz target checks: a reader given any bytes either returns a value
// or throws lagat::Error (the one clear line a stage prints). Another exception,
// a crash, a sanitizer report, a hang or a round trip that changes the value is
// a finding: libFuzzer stops and writes the input as crash-<sha1>.
//
// Each target is a function check_<target>(input) (declared in checks.hpp). The
// same functions run every committed seed and regression input as GoogleTest
// cases (unit_fuzz_inputs, label unit) in the ordinary builds.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "lagat/util/error.hpp"

namespace lagat::fuzz {

// An invariant broke. Not a lagat::Error, so nothing below catches it: the
// fuzzer aborts on it, the regression test fails on it.
class Finding : public std::logic_error {
 public:
  explicit Finding(const std::string& what) : std::logic_error("fuzz invariant broken: " + what) {}
};

[[noreturn]] inline void fail(const std::string& what) { throw Finding(what); }

// Runs `read`; lagat::Error is the documented outcome for bad input.
template <typename F>
void value_or_error(F&& read) {
  try {
    read();
  } catch (const lagat::Error&) {
  }
}

}  // namespace lagat::fuzz

#ifdef LAGAT_FUZZ_NO_ENTRY
#define LAGAT_FUZZ_ENTRY(check)
#else
#define LAGAT_FUZZ_ENTRY(check)                                             \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
    check(std::string(reinterpret_cast<const char*>(data), size));          \
    return 0;                                                               \
  }
#endif
