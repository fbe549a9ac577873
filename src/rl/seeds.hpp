#pragma once
// Seeds derived from (base seed, stream, index) by SplitMix64 mixing. The learner draws each
// update's, each episode's and each evaluation's random numbers from a fresh core::Rng seeded this
// way, so its whole random state is a handful of counters: a checkpoint stores those and a resumed run
// draws exactly what the uninterrupted run would have drawn.

#include <cstdint>

namespace shm::rl {

/// Named random streams, so two uses of the same index never share numbers.
enum class Stream : std::uint64_t { Init = 1, Episode = 2, Rollout = 3, Minibatch = 4, Eval = 5, Rank = 6 };

/// SplitMix64 finaliser: a bijective, well-mixing map of 64-bit words.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The seed of item `index` of `stream` under run seed `base`.
inline std::uint64_t deriveSeed(std::uint64_t base, Stream stream, std::uint64_t index) {
  return splitmix64(splitmix64(splitmix64(base) ^ std::uint64_t(stream)) ^ index);
}

/// The run seed of rank `rank` of a data-parallel run: rank 0 keeps `base`, so one rank trains exactly
/// as the plain single-process run does; the others get their own environments and action draws.
inline std::uint64_t rankSeed(std::uint64_t base, int rank) {
  return rank == 0 ? base : deriveSeed(base, Stream::Rank, std::uint64_t(rank));
}

}  // namespace shm::rl
