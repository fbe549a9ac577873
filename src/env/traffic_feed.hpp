#pragma once
// Where an episode's traffic comes from. The env asks a factory for a source on every reset, so
// the same seed replays the same traffic (NoTraffic, scripted sources, a fresh SUMO run) and the
// env never knows which backend it drives. ContinuingTraffic lets a caller instead run many
// episodes through one long simulation (one libsumo per process; warm-up paid once).

#include "traffic/traffic_source.hpp"

#include <cstdint>
#include <functional>
#include <memory>

namespace shm::env {

/// A new traffic source for an episode, at its time 0; `seed` is derived from the episode seed.
using TrafficFactory = std::function<std::unique_ptr<traffic::TrafficSource>(std::uint64_t seed)>;

/// A view of a longer-lived source whose clock starts at 0 when the view is made: advancing it
/// advances the shared source. The shared source must outlive the view.
class ContinuingTraffic final : public traffic::TrafficSource {
public:
  explicit ContinuingTraffic(traffic::TrafficSource& shared) : shared_(shared), start_(shared.time()) {}

  void advance(double seconds) override { shared_.advance(seconds); }
  double time() const override { return shared_.time() - start_; }
  const std::vector<traffic::Footprint>& footprints() const override { return shared_.footprints(); }
  double stepLength() const override { return shared_.stepLength(); }

private:
  traffic::TrafficSource& shared_;
  double start_;
};

/// A factory handing out ContinuingTraffic views of `shared` (which must outlive the factory's
/// use): episodes follow each other in one traffic stream, so a seed no longer fixes the traffic.
TrafficFactory continuingFactory(traffic::TrafficSource& shared);

}  // namespace shm::env
