#pragma once
// The learner's random streams. It draws each update's, each episode's and each evaluation's random
// numbers from a fresh core::Rng seeded by core::mixSeed (core/seed_mix.hpp), so its whole random
// state is a handful of counters: a checkpoint stores those and a resumed run draws exactly what the
// uninterrupted run would have drawn.

#include "core/seed_mix.hpp"

#include <cstdint>

namespace shm::rl {

/// Named random streams, so two uses of the same index never share numbers.
enum class Stream : std::uint64_t { Init = 1, Episode = 2, Rollout = 3, Minibatch = 4, Eval = 5, Rank = 6 };

/// The seed of item `index` of `stream` under run seed `base`.
inline std::uint64_t deriveSeed(std::uint64_t base, Stream stream, std::uint64_t index) {
  return core::mixSeed(base, std::uint64_t(stream), index);
}

/// The run seed of rank `rank` of a data-parallel run: rank 0 keeps `base`, so one rank trains exactly
/// as the plain single-process run does; the others get their own environments and action draws.
inline std::uint64_t rankSeed(std::uint64_t base, int rank) {
  return rank == 0 ? base : deriveSeed(base, Stream::Rank, std::uint64_t(rank));
}

}  // namespace shm::rl
