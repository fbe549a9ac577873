#pragma once
// shm_bench's registry. Each bench_*.cpp registers named benchmarks; a benchmark prints its
// figures through Report, one JSON object per line with name, value and unit.

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <string>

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

/// The yardstick the nn and rl figures are compared with: a 512^3 float Eigen product on one
/// thread, GFLOP/s, measured afresh in the same run.
double gemmGflops();

struct Register {
  Register(const std::string& name, BenchFn fn) { registry()[name] = std::move(fn); }
};

}  // namespace shm::bench
