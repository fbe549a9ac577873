#pragma once
// shm_bench's registry. Each bench_*.cpp registers named benchmarks; a benchmark prints its
// figures through Report, one JSON object per line with name, value and unit.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace shm::bench {

class Report {
public:
  /// Prints {"name":..., "value":..., "unit":..., <extra fields>} on one line of stdout.
  /// `extra` is a JSON object's inner text, e.g. "\"ratio_to\":\"sumo_step\"" (may be empty).
  void figure(const std::string& name, double value, const std::string& unit, const std::string& extra = "");
};

using BenchFn = std::function<void(Report&)>;

/// Name -> benchmark; `shm_bench --only NAME` runs the benchmarks whose name starts with NAME.
std::map<std::string, BenchFn>& registry();

/// Best wall time in seconds of `fn` over `reps` runs after one warm-up run.
template <class F>
double bestOf(int reps, F fn) {
  fn();
  double best = 1e30;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

/// Median of `v` (not empty): ratios on a shared machine are the median of interleaved repeats.
double median(std::vector<double> v);

/// Wall and CPU time of a run, s.
struct Timing {
  double wall = 0.0;  ///< s
  double cpu = 0.0;   ///< s
};

/// A stand-alone `sumo` run of `net` and `routes` from 0 to `end_s` simulated seconds, as the
/// co-simulation runs them (step, seed); start-up and warm-up cancel in the difference of two runs.
Timing sumoRun(const std::string& net, const std::string& routes, double step_s, std::uint64_t seed, double end_s);

/// The yardstick the nn and rl figures are compared with: a 512^3 float Eigen product on one
/// thread, GFLOP/s, measured afresh in the same run.
double gemmGflops();

struct Register {
  Register(const std::string& name, BenchFn fn) { registry()[name] = std::move(fn); }
};

}  // namespace shm::bench
