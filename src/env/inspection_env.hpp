#pragma once
// The paper's inspection MDP (Sec. IV) over a bridge deck with live traffic, as an rl::Env. One
// step: the pause/skip rule (Alg. 1) turns the requested action into the one taken; traffic is
// advanced by the step's duration (a move: cell / speed, a pause: one traffic step); the
// footprints become occupancy (s_t) and vehicles in the frame; the camera renders the frame under
// the UAV; the detector reports cracks, deduplicated by location; a region it is in doubt about
// gets a close-up first (the second look: closeUpTime passes in traffic, the close-up is rendered
// at the finer pixel and only what the close-up detector confirms is reported); coverage grows by
// the deck pixels seen unoccluded; the reward follows Sec. IV-C. The env knows traffic only through
// TrafficSource and detectors only through detect::Detector.

#include "config/settings.hpp"
#include "core/bridge.hpp"
#include "deck/camera.hpp"
#include "deck/deck_model.hpp"
#include "deck/renderer.hpp"
#include "detect/detector.hpp"
#include "env/episode.hpp"
#include "env/observation.hpp"
#include "env/rules.hpp"
#include "env/traffic_feed.hpp"
#include "rl/env.hpp"
#include "traffic/occupancy.hpp"

#include <memory>
#include <optional>

namespace shm::env {

/// What the last step did, for policies, recorders and tests.
struct StepRecord {
  Action requested = Action::Pause;
  Control control;          ///< the action taken and whether it was forced or a skip
  StepEvents events;
  double reward = 0.0;
  double duration_s = 0.0;  ///< simulated seconds the step took, its close-ups' included
  int detections = 0;       ///< detections the frame gave before deduplication
  int closeups = 0;         ///< close-ups taken after the step's frame
};

/// Wall time spent per phase over the env's life, s (for the benchmark's split).
struct PhaseTimes {
  double traffic = 0.0;     ///< TrafficSource::advance (SUMO)
  double occupancy = 0.0;   ///< footprints into occupancy and vehicles in view
  double render = 0.0;      ///< the camera frame
  double detect = 0.0;      ///< the detector
  double closeup = 0.0;     ///< close-ups: traffic during them, rendering and scoring
  double bookkeeping = 0.0; ///< rule, coverage, dedupe, matching, reward, observation
  long steps = 0;
};

/// A deck's features and surface kept from one episode to the next (InspectionEnv::fixFeatures).
struct FixedDeck {
  deck::GroundTruth truth;          ///< real and false cracks, deck coordinates
  std::uint64_t surface_seed = 0;   ///< seed of the concrete texture they are painted into
};

/// Every cell's traffic at every traffic step of an episode, recorded ahead of it by
/// InspectionEnv::forecastTraffic (what the clairvoyant oracle knows).
struct TrafficForecast {
  double step_s = 0.0;                              ///< traffic step, s
  std::vector<std::vector<std::uint8_t>> cells;     ///< per traffic step from the survey's start: s_t per grid index
  std::vector<std::vector<std::uint8_t>> standing;  ///< per traffic step: a vehicle stands there (standingCells)

  /// s_t of grid index `cell` at traffic step `step`; false past the recording.
  bool busy(long step, int cell) const { return at(cells, step, cell); }
  /// A vehicle stands in grid index `cell` at traffic step `step`; false past the recording.
  bool stands(long step, int cell) const { return at(standing, step, cell); }

private:
  static bool at(const std::vector<std::vector<std::uint8_t>>& v, long step, int cell) {
    return step >= 0 && step < long(v.size()) && v[size_t(step)][size_t(cell)] != 0;
  }
};

/// What the env needs of a run's settings (EnvPool style: an env is made from its spec alone),
/// checked once by the constructor against the config rules (config::validate).
struct EnvSpec {
  config::UavConfig uav;
  config::CameraConfig camera;
  config::DeckConfig deck;
  config::CrackConfig cracks;
  config::EnvConfig env;
  config::CloseUpConfig closeup;  ///< how the UAV takes a close-up of a doubtful spot (with a detector's doubt band)
  double match_tolerance_m = config::DetectConfig{}.match_tolerance_m;  ///< detect.match_tolerance_m, m
  double occupancy_resolution_m = config::TrafficConfig{}.occupancy_resolution_m;  ///< traffic.occupancy_resolution_m, m
  config::LimitsConfig limits;

  /// The env's part of `settings`.
  static EnvSpec of(const config::Settings& settings);
};

class InspectionEnv final : public rl::Env {
public:
  /// The deck of `geometry` surveyed under `spec`. `traffic` gives each episode's source;
  /// `detector` is flown in every episode. Throws core::Error("config", ...) naming the key when
  /// a setting breaks its config rule, core::Error("deck"/"env", ...) when a grid or raster
  /// would exceed its limit.
  InspectionEnv(const EnvSpec& spec, const core::BridgeGeometry& geometry, TrafficFactory traffic,
                std::shared_ptr<const detect::Detector> detector);
  /// The env of the settings' EnvSpec::of.
  InspectionEnv(const config::Settings& settings, const core::BridgeGeometry& geometry, TrafficFactory traffic,
                std::shared_ptr<const detect::Detector> detector);

  // The frame renderer refers to this env's texture: the env stays where it was made.
  InspectionEnv(const InspectionEnv&) = delete;
  InspectionEnv& operator=(const InspectionEnv&) = delete;

  /// New features and texture from `seed`, a new traffic source, the UAV at the base having
  /// taken its first frame there.
  rl::Observation reset(std::uint64_t seed) override;
  /// Every later reset() flies `deck`'s features on its surface instead of drawing both from the
  /// reset's seed: one deck surveyed again and again, its cracks as they have grown
  /// (twin/growth.hpp). Traffic and sensor noise still come from the seed.
  void fixFeatures(FixedDeck deck) { fixed_ = std::move(deck); }
  /// One control step; throws core::Error("env", ...) for an invalid action or a finished episode.
  rl::StepResult step(int action) override;
  /// The traffic reset(seed) will start, run alone for `horizon_s` simulated seconds (at least one
  /// step; less when a replayed recording ends): s_t of every cell, and where a vehicle stands, at
  /// every traffic step. The
  /// traffic does not depend on the UAV, so the episode meets exactly this. Ends the current
  /// episode's traffic first (libsumo runs one simulation per process): call reset(seed) next.
  TrafficForecast forecastTraffic(std::uint64_t seed, double horizon_s);
  /// A move onto a flyable cell of the grid; a pause only when Alg. 1 calls for one (mustPause).
  rl::ActionMask actionMask() const override;
  int observationSize() const override { return layout_.size(); }
  int numActions() const override { return kNumActions; }

  /// The current observation (as reset() and step() return it).
  rl::Observation observation() const;
  /// The figures of the episode so far.
  EpisodeMetrics metrics() const;
  /// The real cracks not found so far, each with why (deck/misses.hpp).
  std::vector<deck::MissRow> misses() const { return state_.metrics.misses(); }

  const EnvSpec& spec() const { return spec_; }
  const deck::DeckModel& deck() const { return deck_; }
  const deck::Camera& camera() const { return camera_; }
  /// Per cell: the UAV may fly there (surveyable cells, or every cell when those are not connected).
  const std::vector<char>& flyable() const { return flyable_; }
  const EpisodeModel& episode() const { return model_; }
  const EpisodeState& state() const { return state_; }
  const StepRecord& lastStep() const { return last_; }
  /// The last close-up taken (0 x 0 before the first).
  const deck::Frame& lastCloseUp() const { return closeup_; }
  /// The last frame (at the UAV's cell) and the vehicles drawn into it.
  const deck::Frame& frame() const { return frame_; }
  const std::vector<deck::VehicleView>& vehiclesInFrame() const { return views_; }
  /// The mask the detector got with the last frame (env.mask_vehicles): non-zero on every
  /// vehicle's drawn extent (body, windows, shadow) grown by env.vehicle_mask_margin_m; empty
  /// (0 x 0) when vehicles are not masked.
  const core::Mask& detectorMask() const { return hidden_; }
  const traffic::TrafficSource& traffic() const { return *traffic_; }
  const detect::Detector& detector() const { return *detector_; }
  const PhaseTimes& phaseTimes() const { return times_; }
  /// True once the episode terminated or was truncated.
  bool done() const { return state_.completed || state_.truncated; }
  /// Share of the surveyable cells complete or given up so far, 0-1 (rules.hpp surveyShare).
  double surveyShare() const;

private:
  // Traffic has moved: refresh occupancy, then frame, detections and coverage at the UAV cell.
  // Returns the number of new (deduplicated) detections.
  int observe(const core::Vec2& motion);
  // The second look: a close-up of each doubtful region of the frame (best first, at most
  // closeup.max_per_frame) that no report and no earlier close-up covers; confirmed cracks are
  // logged like the frame's. Returns the number of new (deduplicated) detections.
  int secondLook(const std::vector<detect::Detection>& doubtful);
  // Logs the detections of `found` not logged yet, matched against the truth among `occluders`.
  int log(std::vector<detect::Detection>& found, const std::vector<core::OrientedBox>& occluders);
  // Refreshes occupancy, s_t and the standing cells from the traffic now.
  void trafficNow();
  bool allComplete() const;
  CellStatus cellStatus() const;  // of the UAV's cell, as the pause rule sees it
  rl::StepResult result(double reward) const;

  EnvSpec spec_;
  deck::Camera camera_;
  deck::DeckModel deck_;
  std::vector<char> flyable_;
  ObservationLayout layout_;
  TrafficFactory factory_;
  std::shared_ptr<const detect::Detector> detector_;
  traffic::Occupancy occupancy_;

  std::optional<FixedDeck> fixed_;  ///< fixFeatures: the features and surface of every reset
  EpisodeModel model_;
  std::unique_ptr<deck::FrameRenderer> renderer_;
  std::unique_ptr<traffic::TrafficSource> traffic_;
  EpisodeState state_;
  StepRecord last_;
  deck::Frame frame_;
  deck::Frame closeup_;
  std::vector<deck::VehicleView> views_;
  std::vector<core::OrientedBox> occluders_;
  core::Mask hidden_;  ///< per frame: vehicles' drawn extents, grown (env.mask_vehicles), for the detector
  PhaseTimes times_;
};

/// Cells the UAV may fly over: the surveyable ones when they are 4-connected (a move never has
/// to leave the deck), otherwise every grid cell, so that a survey can always be completed.
std::vector<char> flyableCells(const deck::DeckModel& model);

}  // namespace shm::env
