#pragma once
// Seeds derived from (base seed, stream, index) by SplitMix64 mixing (Steele, Lea and Flood 2014):
// well-spread, independent-looking seeds for the fresh core::Rng of each update, episode, image or
// rank, so a run's whole random state is a handful of counters and any item can be drawn again
// without replaying the ones before it.

#include <cstdint>

namespace shm::core {

/// SplitMix64 finaliser: a bijective, well-mixing map of 64-bit words.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The seed of item `index` of `stream` under `base`: distinct streams never share a seed sequence.
inline std::uint64_t mixSeed(std::uint64_t base, std::uint64_t stream, std::uint64_t index) {
  return splitmix64(splitmix64(splitmix64(base) ^ stream) ^ index);
}

}  // namespace shm::core
