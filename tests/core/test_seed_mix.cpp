#include <catch2/catch.hpp>

#include "core/seed_mix.hpp"

#include <set>

using namespace shm::core;

TEST_CASE("SplitMix64 gives the reference output and mixed seeds are distinct per stream and index", "[core]") {
  CHECK(splitmix64(0) == 0xE220A8397B1DCDAFULL);  // the reference SplitMix64 output for state 0
  CHECK(mixSeed(1, 2, 3) == splitmix64(splitmix64(splitmix64(1) ^ 2) ^ 3));
  std::set<std::uint64_t> seen;
  for (std::uint64_t base = 0; base < 3; ++base)
    for (std::uint64_t stream = 1; stream <= 6; ++stream)
      for (std::uint64_t i = 0; i < 50; ++i) seen.insert(mixSeed(base, stream, i));
  CHECK(seen.size() == 3 * 6 * 50);
}
