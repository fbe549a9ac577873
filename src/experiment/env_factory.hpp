#pragma once
// One place that turns validated settings and a net into an inspection env: the deck read from the
// net, the detector of the config and the traffic each episode gets. Three ways to feed traffic:
//
//   PerEpisode  a fresh simulation per episode, seeded by the episode (the main job's way: every
//               episode pays the warm-up, the same seed replays the same traffic);
//   Recorded    one simulation recorded once and replayed as a loop from a seeded offset
//               (traffic/recorded.hpp);
//   Continuing  one simulation shared by all episodes back to back (traffic/continuing.hpp).
//
// libsumo runs one simulation per process, so at most one env with a live SUMO source may exist.

#include "config/settings.hpp"
#include "env/inspection_env.hpp"
#include "experiment/traffic_mix.hpp"
#include "rl/env_mix.hpp"
#include "traffic/recorded.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

enum class TrafficMode { PerEpisode, Recorded, Continuing };

/// Parses "per-episode", "recorded" or "continuing"; core::Error("traffic", ...) otherwise.
TrafficMode parseTrafficMode(const std::string& name);
const char* toString(TrafficMode m);

struct EnvOptions {
  TrafficMode traffic = TrafficMode::PerEpisode;
  std::uint64_t traffic_seed = 1;  ///< SUMO seed of the single run (Recorded, Continuing)
  double record_s = 3600.0;        ///< simulated seconds recorded after warm-up (Recorded)
  std::vector<TrafficVariant> mix;  ///< Recorded only: one recording per variant, episodes pick one (traffic_mix.hpp)
};

/// The env and what keeps its traffic alive. Destroy the env first (declaration order does).
struct EnvBundle {
  std::shared_ptr<const void> traffic_owner;  ///< the shared source (Continuing) or the recording (Recorded)
  std::shared_ptr<const traffic::TrafficRecording> recording;  ///< the recording (Recorded only)
  std::unique_ptr<env::InspectionEnv> env;
};

/// The env for `settings` on `net`: deck from traffic::readDeck (PerEpisode) or from the single
/// run's geometry, detector from detect::makeDetector(settings.detect). Throws core::Error naming the
/// net, file or value at fault.
EnvBundle makeEnv(const config::Settings& settings, const std::string& net, const EnvOptions& opts = {});

/// One bridge of a training mix: its net and its settings once per detector, which differ in
/// `detect` alone (the traffic is the first one's).
struct MixBridge {
  std::string net;
  std::vector<config::Settings> by_detector;  ///< at least one
};

/// The envs of a mix, one per bridge and detector, and the rl::EnvMix that plays them (each
/// episode seed picks one, rl/env_mix.hpp). Destroy the mix first (declaration order does).
struct MixBundle {
  std::vector<EnvBundle> members;  ///< bridge-major: bridges[0]'s detectors first
  std::vector<std::size_t> first;  ///< per bridge: the index of its first member
  std::unique_ptr<rl::EnvMix> env;

  /// The env of bridge `b`'s first detector.
  const EnvBundle& bridge(std::size_t b) const { return members.at(first.at(b)); }
};

/// makeEnv for every bridge and detector, each bridge's traffic fed once (one SUMO run per bridge
/// and variant, one after the other) and shared by its detectors' envs. A member's share of the
/// episodes is inverse to its deck's surveyable cells, so bridges of equal detector lists get
/// about equal shares of the training steps (an episode's steps grow with the cells).
/// "continuing" traffic takes one bridge only: libsumo runs one simulation per process. Throws
/// core::Error as makeEnv does, and core::Error("--bridge", ...) when the members' observations differ.
MixBundle makeEnvMix(const std::vector<MixBridge>& bridges, const EnvOptions& opts);

}  // namespace shm::experiment
