#pragma once
// Video of an episode (--record FILE.mp4) and the crack map of a run. A video frame is the whole
// deck seen from above: the deck with its ground truth, the vehicles now on it, the UAV's
// footprint and path so far, its detections, and a line of text with time, coverage and reward.
// The file is written under a temporary name and renamed when the run has succeeded.

#include "env/inspection_env.hpp"
#include "env/run_episode.hpp"
#include "core/output_dir.hpp"
#include "core/remove_on_signal.hpp"

#include <memory>
#include <string>

namespace shm::experiment {

class Recorder {
public:
  /// Records into `path` (.mp4) at `fps` frames per second, `width_px` wide. Its folder must exist
  /// and be writable: core::Error("--record", ...) otherwise, before anything runs.
  explicit Recorder(std::string path, double fps = 10.0, int width_px = 960);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Adds the env's current state as one frame; the deck backdrop is redrawn when a new episode starts.
  void frame(const env::InspectionEnv& env);
  /// Finishes the video and checks that the file holds every frame: core::Error("record", ...) if not.
  void finish();
  /// Finishes the video if need be and moves it to its path; core::Error("record", ...) on failure.
  void commit();
  int frames() const { return frames_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, partial_;
  std::unique_ptr<core::RemoveOnSignal> onSignal_;  ///< the partial video goes if the run is interrupted
  int frames_ = 0;
  bool finished_ = false;  ///< finish() found the file whole
};

/// Writes the crack map of the env's last episode (`result`) into the staged folder `name` of `dir`:
/// crack_map.png, detections.csv, detections.geojson, survey.geojson and a crop per detection. The
/// GeoJSON is placed by the projection of `net` (the env's net), else by `geo`.
void writeCrackMap(core::OutputDir& dir, const std::string& name, const env::InspectionEnv& env,
                   const env::EpisodeResult& result, const std::string& net, const config::GeoConfig& geo);

}  // namespace shm::experiment
