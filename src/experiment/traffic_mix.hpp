#pragma once
// A mix of traffic settings for training one policy for every setting (shm_train --mix): each
// variant is one SUMO run recorded once (traffic/recorded.hpp), and every episode replays one of
// them, the episode's seed choosing the variant and the offset. The mix is the env's only source
// of variety in traffic, so the policy meets free flow, fixed counts, jams and incidents alike.

#include "config/traffic.hpp"
#include "env/traffic_feed.hpp"
#include "traffic/recorded.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

/// One traffic setting of a mix.
struct TrafficVariant {
  config::Density density = config::Density::High;
  int fixed_count = -1;  ///< vehicles kept on the deck; -1: density flows
  int incidents = 0;     ///< incidents over the recorded loop
};

/// Parses a comma list of variants: a density name (none, low, medium, high, jam) or "cN" (N
/// vehicles kept on the deck), each optionally followed by "+iN" (N incidents), e.g.
/// "none,low,high,jam,high+i4,c2". core::Error("--mix", ...) naming the item otherwise.
std::vector<TrafficVariant> parseTrafficMix(const std::string& list);

/// `base` with the variant applied. A recorded loop of `record_s` seconds spreads its incidents
/// over the whole loop (traffic.incident_window_s = record_s), so any offset may meet one.
config::TrafficConfig applyVariant(const config::TrafficConfig& base, const TrafficVariant& v, double record_s);

/// Episodes replay recordings[i] from frame o, i and o drawn from the episode's traffic seed.
env::TrafficFactory mixedFactory(std::vector<std::shared_ptr<const traffic::TrafficRecording>> recordings);

}  // namespace shm::experiment
