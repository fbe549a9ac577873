#pragma once
// Replays SUMO FCD output (--fcd-output) as a TrafficSource, so a run can be repeated without SUMO
// or traffic recorded elsewhere can be used. FCD in SUMO 1.15 carries no vehicle sizes (its
// --fcd-output.attributes cannot add length or width), so sizes come from vType definitions:
// the "<fcd>.vtypes.xml" sidecar the SUMO sources write next to their FCD output, or any route /
// additional files given. Vehicle positions are SUMO's (front bumper), as in the live sources.

#include "core/bridge.hpp"
#include "traffic/traffic_source.hpp"

#include <map>
#include <string>
#include <vector>

namespace shm::traffic {

/// Length and width of a vehicle type, m.
struct VehicleSize {
  double length = 5.0;
  double width = 1.8;
};

/// vType id -> size from every <vType> in the files (route, additional or sidecar files), plus
/// SUMO's DEFAULT_VEHTYPE (5 x 1.8 m). A vType without length/width gets its vClass default.
std::map<std::string, VehicleSize> readVehicleSizes(const std::vector<std::string>& files);

/// Writes `sizes` as a SUMO additional file of <vType> elements (the FCD sidecar).
void writeVehicleSizes(const std::string& path, const std::map<std::string, VehicleSize>& sizes);

/// The sidecar path for an FCD file: "<fcd>.vtypes.xml".
std::string vehicleSizesPath(const std::string& fcd);

class FcdReplay final : public TrafficSource {
public:
  /// Replays `fcd` over `deck`; time 0 is the state after `warmup_s` simulated seconds. SUMO stamps
  /// a step's output with the time the step began, so that is FCD time warmup_s - step. Sizes from
  /// `type_files`, or the sidecar when the list is empty and the sidecar exists (else SUMO's default
  /// type only). Throws core::Error("fcd", ...) for an
  /// unreadable or malformed file, a vehicle type without a size, or a recording that does not
  /// reach `warmup_s`.
  FcdReplay(const std::string& fcd, const core::BridgeGeometry& deck, double warmup_s,
            std::vector<std::string> type_files = {});

  /// Moves on by whole recorded steps; throws RecordingEnded("fcd", ...) past the recording's end.
  void advance(double seconds) override;
  double time() const override { return frames_[current_].time + step_ - warmup_; }
  const std::vector<Footprint>& footprints() const override { return frames_[current_].footprints; }
  double stepLength() const override { return step_; }

private:
  struct Frame {
    double time;  ///< FCD time, s
    std::vector<Footprint> footprints;
  };
  std::string path_;
  std::vector<Frame> frames_;
  double warmup_;
  double step_ = 1.0;
  size_t current_ = 0;
};

}  // namespace shm::traffic
