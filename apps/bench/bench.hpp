#pragma once
// shm_bench's registry. Each bench_*.cpp registers named benchmarks; a benchmark prints its
// figures through Report, one JSON object per line with name, value and unit.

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

struct Register {
  Register(const std::string& name, BenchFn fn) { registry()[name] = std::move(fn); }
};

}  // namespace shm::bench
