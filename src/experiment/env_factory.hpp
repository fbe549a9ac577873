#pragma once
// One place that turns validated settings and a net into an inspection env: the deck read from the
// net, the detector of the config and the traffic each episode gets. Three ways to feed traffic:
//
//   PerEpisode  a fresh simulation per episode, seeded by the episode (the main job's way: every
//               episode pays the warm-up, the same seed replays the same traffic);
//   Recorded    one simulation, warm-up paid once, recorded for a fixed stretch of simulated time and
//               replayed as a loop; an episode starts at an offset its seed fixes, so episodes see
//               different traffic and the env stays deterministic per seed (what PPO's replay-based
//               resume needs) while SUMO is no longer in the training loop;
//   Continuing  one simulation shared by all episodes back to back (env::continuingFactory): live
//               traffic, warm-up paid once, but an episode's traffic depends on what ran before it.
//
// libsumo runs one simulation per process, so at most one env with a live SUMO source may exist.

#include "config/settings.hpp"
#include "env/inspection_env.hpp"
#include "traffic/traffic_source.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

enum class TrafficMode { PerEpisode, Recorded, Continuing };

/// Parses "per-episode", "recorded" or "continuing"; core::Error("traffic", ...) otherwise.
TrafficMode parseTrafficMode(const std::string& name);
const char* toString(TrafficMode m);

/// A stretch of traffic held in memory: the footprints at every simulation step.
class TrafficRecording {
public:
  /// Records `source` from its current time for `seconds` simulated seconds (at least one step).
  /// A source that ends earlier (an FCD replay) ends the recording there.
  TrafficRecording(traffic::TrafficSource& source, double seconds);

  std::size_t frames() const { return frames_.size(); }
  double stepLength() const { return step_; }
  /// Footprints of frame `i`, taken modulo frames().
  const std::vector<traffic::Footprint>& at(std::size_t i) const { return frames_[i % frames_.size()]; }
  /// Mean vehicles on the deck over the recording.
  double meanVehicles() const;

private:
  std::vector<std::vector<traffic::Footprint>> frames_;
  double step_;
};

/// A view of a recording that starts at frame `start` and loops at its end; its clock starts at 0.
class RecordedTraffic final : public traffic::TrafficSource {
public:
  RecordedTraffic(std::shared_ptr<const TrafficRecording> rec, std::size_t start)
      : rec_(std::move(rec)), start_(start) {}

  void advance(double seconds) override { steps_ += std::size_t(traffic::stepsFor(seconds, rec_->stepLength())); }
  double time() const override { return double(steps_) * rec_->stepLength(); }
  const std::vector<traffic::Footprint>& footprints() const override { return rec_->at(start_ + steps_); }
  double stepLength() const override { return rec_->stepLength(); }

private:
  std::shared_ptr<const TrafficRecording> rec_;
  std::size_t start_;
  std::size_t steps_ = 0;
};

/// A factory of RecordedTraffic views; the episode's traffic seed picks the start frame.
env::TrafficFactory recordedFactory(std::shared_ptr<const TrafficRecording> rec);

struct EnvOptions {
  TrafficMode traffic = TrafficMode::PerEpisode;
  std::uint64_t traffic_seed = 1;  ///< SUMO seed of the single run (Recorded, Continuing)
  double record_s = 3600.0;        ///< simulated seconds recorded after warm-up (Recorded)
};

/// The env and what keeps its traffic alive. Destroy the env first (declaration order does).
struct EnvBundle {
  std::shared_ptr<const void> traffic_owner;  ///< the shared source (Continuing) or the recording (Recorded)
  std::shared_ptr<const TrafficRecording> recording;  ///< the recording (Recorded only)
  std::unique_ptr<env::InspectionEnv> env;
};

/// The env for `settings` on `net`: deck from traffic::readDeck (PerEpisode) or from the single
/// run's geometry, detector from detect::makeDetector(settings.detect). Throws core::Error naming the
/// net, file or value at fault.
EnvBundle makeEnv(const config::Settings& settings, const std::string& net, const EnvOptions& opts = {});

}  // namespace shm::experiment
