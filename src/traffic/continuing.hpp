#pragma once
// Many episodes through one long simulation: a view of a longer-lived source whose clock starts at
// 0 when the view is made (live traffic, warm-up paid once, one libsumo per process), so an
// episode's traffic depends on what ran before it.

#include "traffic/traffic_source.hpp"

namespace shm::traffic {

/// Advancing the view advances the shared source, which must outlive the view.
class ContinuingTraffic final : public TrafficSource {
public:
  explicit ContinuingTraffic(TrafficSource& shared) : shared_(shared), start_(shared.time()) {}

  void advance(double seconds) override { shared_.advance(seconds); }
  double time() const override { return shared_.time() - start_; }
  const std::vector<Footprint>& footprints() const override { return shared_.footprints(); }
  double stepLength() const override { return shared_.stepLength(); }

private:
  TrafficSource& shared_;
  double start_;
};

/// A factory handing out ContinuingTraffic views of `shared` (which must outlive the factory's
/// use): episodes follow each other in one traffic stream, so a seed no longer fixes the traffic.
TrafficFactory continuingFactory(TrafficSource& shared);

}  // namespace shm::traffic
