#pragma once
// The learner's random streams. It draws each update's, each episode's and each evaluation's random
// numbers from a fresh core::Rng seeded by core::mixSeed (core/seed_mix.hpp), so its whole random
// state is a handful of counters: a checkpoint stores those and a resumed run draws exactly what the
// uninterrupted run would have drawn.
//
// The evaluation discipline's three master-seed ranges (docs/evaluation.md) live here and nowhere
// else: training (shm_train --seed), validation (every choice: checkpoints, hyper-parameters, reward
// terms, thresholds) and test (reported figures only). A master seed fixes every episode seed derived
// from it (shm_cosim's episode i: experiment::episodeSeed; training's: deriveSeed), so disjoint
// master ranges give episodes that no other range meets.

#include "core/seed_mix.hpp"

#include <array>
#include <cstdint>
#include <string_view>

namespace shm::rl {

/// Named random streams, so two uses of the same index never share numbers.
enum class Stream : std::uint64_t { Init = 1, Episode = 2, Rollout = 3, Minibatch = 4, Eval = 5, Rank = 6,
                                  Teacher = 7 };

/// The seed of item `index` of `stream` under run seed `base`.
inline std::uint64_t deriveSeed(std::uint64_t base, Stream stream, std::uint64_t index) {
  return core::mixSeed(base, std::uint64_t(stream), index);
}

/// The run seed of rank `rank` of a data-parallel run: rank 0 keeps `base`, so one rank trains exactly
/// as the plain single-process run does; the others get their own environments and action draws.
inline std::uint64_t rankSeed(std::uint64_t base, int rank) {
  return rank == 0 ? base : deriveSeed(base, Stream::Rank, std::uint64_t(rank));
}

/// A named range of master seeds, both ends included.
struct SeedRange {
  std::string_view name;  ///< "training", "validation" or "test"
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  bool contains(std::uint64_t seed) const { return seed >= first && seed <= last; }
};

/// The three ranges, disjoint and in this order. The shipped PPO policy was trained with seed 1 and
/// its changes judged on 1001 and 2002 (validation); no choice has been made on a test seed.
inline constexpr std::array<SeedRange, 3> kSeedRanges = {{
    {"training", 0, 999},
    {"validation", 1000, 9999},
    {"test", 10000, 19999},
}};

/// The range named `name`, or nullptr.
inline const SeedRange* seedRange(std::string_view name) {
  for (const SeedRange& r : kSeedRanges)
    if (r.name == name) return &r;
  return nullptr;
}

/// The range `seed` lies in, or nullptr (above every range: a seed no discipline covers).
inline const SeedRange* rangeOf(std::uint64_t seed) {
  for (const SeedRange& r : kSeedRanges)
    if (r.contains(seed)) return &r;
  return nullptr;
}

}  // namespace shm::rl
