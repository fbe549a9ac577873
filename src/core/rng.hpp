#pragma once
// Seeded random numbers. The draws are computed here rather than by <random>'s distributions,
// whose output differs between standard libraries, so a seed gives the same deck and the same
// trajectory on every platform.

#include <cstdint>
#include <random>

namespace shm::core {

class Rng {
public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t index(std::uint64_t n) { return std::uint64_t(uniform() * double(n)) % n; }
  /// Standard normal (Box-Muller).
  double normal();
  /// true with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// A new independent stream derived from this one, for handing to a sub-component.
  Rng split() { return Rng(engine_() ^ 0x9E3779B97F4A7C15ULL); }
  /// Raw 64-bit draw.
  std::uint64_t next() { return engine_(); }

private:
  std::mt19937_64 engine_;
};

}  // namespace shm::core
