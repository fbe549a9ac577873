#include "experiment/traffic_mix.hpp"

#include "core/error.hpp"
#include "core/seed_mix.hpp"

#include <cstdlib>
#include <sstream>

namespace shm::experiment {
namespace {

int count(const std::string& digits, const std::string& item) {
  char* end = nullptr;
  const long n = digits.empty() ? -1 : std::strtol(digits.c_str(), &end, 10);
  if (n < 0 || *end != '\0' || n > 10000)
    throw core::Error("--mix", "'" + item + "': '" + digits + "' must be a whole number in [0, 10000]");
  return int(n);
}

}  // namespace

std::vector<TrafficVariant> parseTrafficMix(const std::string& list) {
  std::vector<TrafficVariant> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    TrafficVariant v;
    std::string head = item;
    if (const size_t plus = item.find("+i"); plus != std::string::npos) {
      head = item.substr(0, plus);
      v.incidents = count(item.substr(plus + 2), item);
    }
    bool known = false;
    const std::vector<std::string>& densities = config::densityNames();
    for (size_t d = 0; d < densities.size(); ++d)
      if (head == densities[d]) v.density = config::Density(d), known = true;
    if (!known && head.size() > 1 && head[0] == 'c') v.fixed_count = count(head.substr(1), item), known = true;
    if (!known) {
      std::string names;
      for (const std::string& d : densities) names += (names.empty() ? "" : ", ") + d;
      throw core::Error("--mix", "'" + item + "' must be a density (" + names + ") or cN (N vehicles), "
                                             "optionally with +iN (N incidents), e.g. high+i4");
    }
    if (v.fixed_count >= 0 && v.incidents > 0)
      throw core::Error("--mix", "'" + item + "': incidents need density flows, not a fixed count");
    out.push_back(v);
  }
  if (out.empty()) throw core::Error("--mix", "'" + list + "' names no traffic setting");
  return out;
}

config::TrafficConfig applyVariant(const config::TrafficConfig& base, const TrafficVariant& v, double record_s) {
  config::TrafficConfig t = base;
  t.density = v.density;
  t.fixed_count = v.fixed_count;
  t.incidents = v.incidents;
  if (v.incidents > 0) t.incident_window_s = record_s;
  return t;
}

env::TrafficFactory mixedFactory(std::vector<std::shared_ptr<const traffic::TrafficRecording>> recordings) {
  return [recs = std::move(recordings)](std::uint64_t seed) -> std::unique_ptr<traffic::TrafficSource> {
    const std::uint64_t pick = core::mixSeed(seed, 0x313C, 0) % recs.size();
    const auto& rec = recs[size_t(pick)];
    return std::make_unique<traffic::RecordedTraffic>(rec, std::size_t(seed % std::uint64_t(rec->frames())));
  };
}

}  // namespace shm::experiment
