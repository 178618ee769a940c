// The HDF5 trajectory store reader on arbitrary bytes (seeds: small valid
// stores, so the mutations are mostly damaged stores): read_store_info and
// read_store return a value or lagat::Error, and what read_store returns is
// what the loader may index without checks (every vertex id on its map).
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "fuzz_util.hpp"
#include "lagat/dataset/store.hpp"

namespace {

std::string scratch_path() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/lagat-store-fuzz-" +
         std::to_string(::getpid()) + ".h5";
}

}  // namespace

namespace lagat::fuzz {

void check_store(const std::string& t) {
  static const std::string path = scratch_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(t.data(), static_cast<std::streamsize>(t.size()));
  }
  value_or_error([&] { lagat::read_store_info(path); });
  value_or_error([&] {
    const lagat::TrajectoryData d = lagat::read_store(path);
    for (const lagat::Episode& e : d.episodes) {
      if (e.map_id < 0 || e.map_id >= static_cast<int>(d.maps.size()))
        fail("read_store returned an episode with a bad map id");
      const lagat::StoredMap& m = d.maps[static_cast<size_t>(e.map_id)];
      long long n = 0;
      for (uint8_t b : m.blocked) n += b == 0;
      for (int16_t v : e.positions)
        if (v < 0 || v >= n) fail("read_store returned a vertex id off the map");
      if (e.num_agents() == 0 || e.positions.size() % e.goals.size() != 0)
        fail("read_store returned a ragged episode");
    }
  });
  ::unlink(path.c_str());
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_store)
