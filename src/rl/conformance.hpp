#pragma once
// The conformance check every rl::Env implementation's test calls: it runs the environment under a
// seeded uniformly random policy over valid actions and lists every broken promise of the interface,
// so a failing test says what is wrong rather than only that something is.

#include "rl/env.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::rl {

struct ConformanceOptions {
  int episodes = 3;            ///< episodes to run (each is also replayed to check determinism)
  int max_steps = 10000;       ///< an episode must end (terminated or truncated) within this many steps
  std::uint64_t seed = 12345;  ///< base of the episode seeds and of the random policy
};

struct ConformanceResult {
  std::vector<std::string> failures;  ///< one line per violation, empty when the env conforms
  int episodes = 0;                   ///< episodes run (replays not counted)
  long steps = 0;                     ///< steps taken (replays not counted)
  /// True when no violation was found.
  bool ok() const { return failures.empty(); }
  /// All failures, one per line (for a test's failure message).
  std::string report() const;
};

/// Runs `env` for opts.episodes seeded random episodes and checks: observationSize() > 0 and
/// numActions() > 0; every observation has observationSize() finite values; every reward is finite;
/// every mask has numActions() flags with at least one true; each episode ends within opts.max_steps;
/// replaying an episode's seed and actions gives the same observations, rewards, masks and end flags
/// bit for bit; different seeds are accepted. Exceptions from the env are reported as failures.
ConformanceResult checkConformance(Env& env, const ConformanceOptions& opts = {});

}  // namespace shm::rl
