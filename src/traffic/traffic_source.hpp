#pragma once
// What the co-simulation sees of traffic: a clock that advances in SUMO steps and the vehicles on
// the deck as oriented rectangles in deck coordinates. Sources: embedded libsumo and TraCI
// (sumo/sumo_source.hpp), replay of SUMO FCD output (fcd_replay.hpp), recordings (recorded.hpp),
// views of one long run (continuing.hpp) and NoTraffic (here).

#include "core/error.hpp"
#include "core/geometry.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shm::traffic {

/// One vehicle as it covers the deck.
struct Footprint {
  std::string id;         ///< SUMO vehicle id
  std::string type;       ///< SUMO vehicle type id
  core::OrientedBox box;  ///< deck coordinates, m / rad
  double speed_mps = 0.0; ///< m/s
};

class TrafficSource {
public:
  virtual ~TrafficSource() = default;

  /// Steps the simulation by round(seconds / stepLength()) steps, at least one.
  virtual void advance(double seconds) = 0;
  /// Simulated seconds since the survey started (0 right after warm-up).
  virtual double time() const = 0;
  /// The vehicles whose footprint intersects the deck at time().
  virtual const std::vector<Footprint>& footprints() const = 0;
  /// Length of one simulation step, s.
  virtual double stepLength() const = 0;
};

/// Per-run inputs of a traffic source besides the traffic config.
struct TrafficRun {
  std::string net;                       ///< SUMO .net.xml holding the bridge
  std::uint64_t seed = 0;                ///< SUMO --seed (taken modulo 2^31)
  std::vector<std::string> route_files;  ///< SUMO route files instead of generated flows (optional; not with a fixed count)
};

/// A new traffic source for an episode, at its time 0; `seed` is derived from the episode seed.
using TrafficFactory = std::function<std::unique_ptr<TrafficSource>(std::uint64_t seed)>;

/// Thrown by advance() of a source that replays a finite recording and has reached its end
/// (where "fcd"): callers that record as much as there is stop there, any other caller reports it.
class RecordingEnded : public core::Error {
public:
  using core::Error::Error;
};

/// Number of whole steps `advance(seconds)` takes: round(seconds / step), at least 1.
long stepsFor(double seconds, double step);

/// An empty road: the clock runs, nothing is ever on the deck.
class NoTraffic final : public TrafficSource {
public:
  /// `step_s` is the step length, s (> 0: traffic.step_length_s, checked at load).
  explicit NoTraffic(double step_s);

  void advance(double seconds) override;
  double time() const override { return double(steps_) * step_; }
  const std::vector<Footprint>& footprints() const override { return none_; }
  double stepLength() const override { return step_; }

private:
  double step_;
  long steps_ = 0;
  std::vector<Footprint> none_;
};

}  // namespace shm::traffic
