// shm_bench: runs the registered benchmarks and prints one JSON object per figure and line.

#include "bench/bench.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace shm::bench {

std::map<std::string, BenchFn>& registry() {
  static std::map<std::string, BenchFn> r;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double gemmGflops() {
  Eigen::setNbThreads(1);
  const int n = 512;
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n);
  Eigen::MatrixXf c(n, n);
  const double t = bestOf(20, [&] { c.noalias() = a * b; });
  return 2.0 * n * n * n / t / 1e9;
}

void Report::figure(const std::string& name, double value, const std::string& unit, const std::string& extra) {
  nlohmann::json j = {{"name", name}, {"value", value}, {"unit", unit}};
  if (!extra.empty()) j.update(nlohmann::json::parse("{" + extra + "}"));
  std::cout << j.dump() << std::endl;
}

}  // namespace shm::bench

int main(int argc, char** argv) {
  CLI::App app{"shm_bench: performance figures of SHM-Traffic, one JSON object per line"};
  std::string only;
  bool list = false;
  app.add_option("--only", only, "run only the benchmarks whose name starts with NAME");
  app.add_flag("--list", list, "list benchmark names and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "shm_bench: %s\n", e.what());
    return 2;
  }
  const auto& reg = shm::bench::registry();
  int ran = 0;
  shm::bench::Report report;
  for (const auto& [name, fn] : reg) {
    if (name.rfind(only, 0) != 0) continue;
    if (list) {
      std::cout << name << "\n";
      continue;
    }
    try {
      fn(report);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shm_bench: %s: %s\n", name.c_str(), e.what());
      return 1;
    }
    ++ran;
  }
  if (!list && ran == 0) {
    std::fprintf(stderr, "shm_bench: --only: no benchmark named '%s*'\n", only.c_str());
    return 2;
  }
  return 0;
}
