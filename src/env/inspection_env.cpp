#include "env/inspection_env.hpp"

#include "core/error.hpp"
#include "deck/ground_truth.hpp"
#include "deck/surface.hpp"
#include "env/greedy.hpp"
#include "env/vehicles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

namespace shm::env {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The env's sections, and the two keys it takes from the traffic and detect sections, checked
// by those sections' own rules.
const EnvSpec& validated(const EnvSpec& s) {
  config::validate(s.uav);
  config::validate(s.camera);
  config::validate(s.deck);
  config::validate(s.cracks);
  config::validate(s.env);
  config::validate(s.closeup);
  config::validate(s.limits);
  config::TrafficConfig traffic;
  traffic.occupancy_resolution_m = s.occupancy_resolution_m;
  config::validate(traffic);
  config::DetectConfig detect;
  detect.match_tolerance_m = s.match_tolerance_m;
  config::validate(detect);
  return s;
}

// What an episode seed fixes, drawn in one order: the features, the texture, the traffic, the
// sensor noise. reset() and forecastTraffic() take the traffic seed from here alike.
struct EpisodeDraws {
  core::Rng features{0};
  std::uint64_t texture = 0;
  std::uint64_t traffic = 0;
  core::Rng noise{0};
};

EpisodeDraws episodeDraws(std::uint64_t seed) {
  core::Rng rng(seed);
  EpisodeDraws d;
  d.features = rng.split();
  d.texture = rng.next();
  d.traffic = rng.next();
  d.noise = rng.split();
  return d;
}

}  // namespace

std::vector<char> flyableCells(const deck::DeckModel& model) {
  const deck::Grid& g = model.grid;
  std::vector<char> seen(size_t(g.count()), 0);
  std::deque<deck::Cell> open{model.base};
  seen[size_t(g.index(model.base))] = 1;
  int reached = 1;
  while (!open.empty()) {
    const deck::Cell c = open.front();
    open.pop_front();
    for (Action a : kMoves) {
      const deck::Cell n = target(c, a);
      if (!g.inside(n) || seen[size_t(g.index(n))] || !model.surveyable[size_t(g.index(n))]) continue;
      seen[size_t(g.index(n))] = 1;
      ++reached;
      open.push_back(n);
    }
  }
  if (reached == model.surveyableCount()) return seen;
  return std::vector<char>(size_t(g.count()), 1);
}

EnvSpec EnvSpec::of(const config::Settings& s) {
  return {s.uav,  s.camera, s.deck, s.cracks, s.env, s.closeup, s.detect.match_tolerance_m, s.traffic.occupancy_resolution_m,
          s.limits};
}

InspectionEnv::InspectionEnv(const config::Settings& settings, const core::BridgeGeometry& geometry,
                             TrafficFactory traffic, std::shared_ptr<const detect::Detector> detector)
    : InspectionEnv(EnvSpec::of(settings), geometry, std::move(traffic), std::move(detector)) {}

InspectionEnv::InspectionEnv(const EnvSpec& spec, const core::BridgeGeometry& geometry, TrafficFactory traffic,
                             std::shared_ptr<const detect::Detector> detector)
    : spec_(validated(spec)),
      camera_(deck::makeCamera(spec.uav, spec.camera)),
      deck_(deck::buildDeckModel(geometry, spec.deck, camera_.footprint_m, spec.limits)),
      flyable_(flyableCells(deck_)),
      layout_{spec.env.obs_window, spec.env.obs_coarse},
      factory_(std::move(traffic)),
      detector_(std::move(detector)),
      occupancy_(traffic::checkedOccupancy(geometry, spec.occupancy_resolution_m, spec.limits.max_raster_mb, "env")) {
  if (!factory_) throw core::Error("env", "no traffic factory given");
  if (!detector_) throw core::Error("env", "no detector given");
  model_.texture = deck::DeckTexture(deck_, deck::textureResolution(spec_.deck, camera_), spec_.limits);
  renderer_ = std::make_unique<deck::FrameRenderer>(model_.texture, camera_, spec_.camera);
}

TrafficForecast InspectionEnv::forecastTraffic(std::uint64_t seed, double horizon_s) {
  traffic_.reset();  // libsumo runs one simulation per process: end the old one first
  std::unique_ptr<traffic::TrafficSource> source = factory_(episodeDraws(seed).traffic);
  if (!source) throw core::Error("env", "the traffic factory returned no source");
  const deck::Grid& g = deck_.grid;
  TrafficForecast f;
  f.step_s = source->stepLength();
  const long steps = traffic::stepsFor(horizon_s, f.step_s);
  f.cells.reserve(size_t(steps));
  f.standing.reserve(size_t(steps));
  for (long k = 0; k < steps; ++k) {
    if (k > 0) {
      try {
        source->advance(f.step_s);
      } catch (const traffic::RecordingEnded&) {
        break;  // a replayed recording ran out: the forecast ends with it
      }
    }
    occupancy_.update(source->footprints());
    f.cells.push_back(occupancy_.cells(g.cell_m, g.cols, g.rows));
    f.standing.push_back(standingCells(source->footprints(), g, spec_.env.standing_speed_mps));
  }
  return f;
}

rl::Observation InspectionEnv::reset(std::uint64_t seed) {
  EpisodeDraws draws = episodeDraws(seed);
  model_.seed = seed;
  model_.truth = fixed_ ? fixed_->truth : deck::placeFeatures(deck_, spec_.cracks, draws.features);
  model_.texture.begin(model_.truth, fixed_ ? fixed_->surface_seed : draws.texture);
  traffic_.reset();  // libsumo runs one simulation per process: end the old one first
  traffic_ = factory_(draws.traffic);
  if (!traffic_) throw core::Error("env", "the traffic factory returned no source");

  const size_t n = size_t(deck_.grid.count());
  std::unique_ptr<deck::Coverage> coverage = std::move(state_.coverage);  // its rasters are reused
  state_ = EpisodeState{};
  state_.noise = draws.noise;
  state_.uav = deck_.base;
  state_.start_time_s = traffic_->time();
  state_.visited.assign(n, 0);
  state_.complete.assign(n, 0);
  state_.crack.assign(n, 0);
  state_.queued.assign(n, 0);
  state_.given_up.assign(n, 0);
  state_.revisited.assign(n, 0);
  state_.traffic.assign(n, 0);
  state_.standing.assign(n, 0);

  if (coverage)
    coverage->clear();
  else
    coverage = std::make_unique<deck::Coverage>(deck_);
  state_.coverage = std::move(coverage);
  state_.detections = DetectionLog(spec_.env.dedupe_radius_m);
  state_.metrics.begin(int(model_.truth.cracks.size()));
  state_.metrics.trackMisses(model_.truth.cracks, camera_.gsd_m, spec_.camera.noise_sigma, spec_.match_tolerance_m);
  for (size_t i = 0; i < n; ++i)
    state_.complete[i] = state_.coverage->cellComplete(deck_.grid.cell(int(i)), spec_.env.cell_complete_fraction,
                                                            spec_.env.max_unseen_patch_m2);
  state_.visited[size_t(deck_.grid.index(deck_.base))] = 1;
  state_.path = {deck_.base};
  last_ = StepRecord{};
  state_.pending_cracks = observe(core::Vec2::Zero());
  state_.time_s = traffic_->time() - state_.start_time_s;  // the reset frame's close-ups took time
  state_.completed = allComplete();
  return observation();
}

void InspectionEnv::trafficNow() {
  const deck::Grid& g = deck_.grid;
  const std::vector<traffic::Footprint>& fp = traffic_->footprints();
  occupancy_.update(fp);
  state_.traffic = occupancy_.cells(g.cell_m, g.cols, g.rows);
  state_.standing = standingCells(fp, g, spec_.env.standing_speed_mps);
}

int InspectionEnv::log(std::vector<detect::Detection>& found, const std::vector<core::OrientedBox>& occluders) {
  const std::vector<size_t> fresh = state_.detections.fresh(found);
  if (fresh.empty()) return 0;
  const deck::Grid& g = deck_.grid;
  std::vector<detect::Detection> chosen;
  for (size_t i : fresh) chosen.push_back(std::move(found[i]));
  const detect::MatchResult m = detect::matchDetections(chosen, model_.truth, occluders, spec_.match_tolerance_m);
  const double time = traffic_->time() - state_.start_time_s;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const deck::Cell c = g.cellOf(chosen[k].region.center);
    if (g.inside(c)) state_.crack[size_t(g.index(c))] = 1;
    const detect::Match& match = m.matches[k];
    const bool real = match.kind == detect::MatchKind::TrueCrack && match.index >= 0 &&
                      size_t(match.index) < model_.truth.cracks.size();
    state_.metrics.detection(match, chosen[k], real ? model_.truth.cracks[size_t(match.index)].width_m : 0.0);
    state_.detections.add({std::move(chosen[k]), match, state_.steps, time});
  }
  return int(fresh.size());
}

int InspectionEnv::observe(const core::Vec2& motion) {
  const auto t0 = Clock::now();
  const deck::Grid& g = deck_.grid;
  trafficNow();
  const std::vector<traffic::Footprint>& fp = traffic_->footprints();
  state_.metrics.traffic(occupancy_);
  const core::Vec2 centre = g.centre(state_.uav);
  const core::OrientedBox view = deck::footprintAt(camera_, centre);
  vehiclesInView(fp, view, views_);
  const auto t1 = Clock::now();

  renderer_->render(centre, views_, motion, state_.noise, frame_);
  const auto t2 = Clock::now();

  // Vehicles are not cracks (env.mask_vehicles): the detector is blind over each vehicle's body,
  // windows and shadow and a margin round them, and what it still reports on them is dropped.
  const bool mask = spec_.env.mask_vehicles;
  if (mask) {
    if (hidden_.width != frame_.image.width || hidden_.height != frame_.image.height)
      hidden_ = core::Mask(frame_.image.width, frame_.image.height, frame_.gsd_m);
    hidden_.resolution = frame_.gsd_m;
    std::fill(hidden_.data.begin(), hidden_.data.end(), 0);
    deck::markDrawnExtents(hidden_, views_, frame_.origin, frame_.gsd_m, spec_.env.vehicle_mask_margin_m);
  }
  const detect::FrameGeometry where = detect::FrameGeometry::of(frame_);
  const auto offVehicles = [&](std::vector<detect::Detection>& ds) {
    if (mask && !views_.empty())
      std::erase_if(ds, [&](const detect::Detection& d) { return onVehicle(d, hidden_, frame_.origin, frame_.gsd_m); });
  };
  std::vector<detect::Detection> found = detector_->detect(frame_.image, mask ? &hidden_ : nullptr, where);
  offVehicles(found);
  last_.detections = int(found.size());
  std::vector<detect::Detection> doubtful;
  if (detector_->secondLook()) {
    doubtful = detector_->doubtful(frame_.image, mask ? &hidden_ : nullptr, where);
    offVehicles(doubtful);
  }
  const auto t3 = Clock::now();

  state_.metrics.frame(frame_, mask ? hidden_ : frame_.occlusion, found, [&] {
    return detector_->candidates(frame_.image, mask ? &hidden_ : nullptr, where);
  });

  occluders_ = deck::footprints(views_);
  int fresh = log(found, occluders_);

  state_.coverage->observe(view, occluders_);
  // Only the cells under the footprint can have changed.
  const double half = 0.5 * camera_.footprint_m;
  const int c0 = std::max(0, int(std::floor((centre.x() - half) / g.cell_m)));
  const int c1 = std::min(g.cols - 1, int(std::ceil((centre.x() + half) / g.cell_m)) - 1);
  const int r0 = std::max(0, int(std::floor((centre.y() - half) / g.cell_m)));
  const int r1 = std::min(g.rows - 1, int(std::ceil((centre.y() + half) / g.cell_m)) - 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const size_t i = size_t(g.index({c, r}));
      if (state_.complete[i] || !state_.coverage->cellComplete({c, r}, spec_.env.cell_complete_fraction,
                                                                            spec_.env.max_unseen_patch_m2)) continue;
      state_.complete[i] = 1;
      if (state_.queued[i] || state_.given_up[i]) state_.revisited[i] = 1;
      state_.queued[i] = 0;
      state_.given_up[i] = 0;
      std::erase(state_.revisit_queue, int(i));
    }

  times_.occupancy += seconds(t0, t1);
  times_.render += seconds(t1, t2);
  times_.detect += seconds(t2, t3);
  times_.bookkeeping += seconds(t3, Clock::now());
  if (!doubtful.empty()) fresh += secondLook(doubtful);
  return fresh;
}

namespace {

constexpr int kMinCloseUpPx = 128;  // a close-up's least side, px: two tiles of the CNN's default 64 px

}  // namespace

int InspectionEnv::secondLook(const std::vector<detect::Detection>& doubtful) {
  const auto t0 = Clock::now();
  const config::CloseUpConfig& cfg = spec_.closeup;
  const double gsd = camera_.gsd_m / cfg.zoom;
  const core::Vec2 uav = deck_.grid.centre(state_.uav);
  const auto covered = [&](const detect::Detection& d) {
    for (const LoggedDetection& l : state_.detections.all())
      if (detectionGap(d, l.detection) <= spec_.env.dedupe_radius_m) return true;
    for (const core::OrientedBox& b : state_.looked_at)  // axis-aligned squares
      if ((d.region.center - b.center).cwiseAbs().maxCoeff() <= 0.5 * b.length) return true;
    return false;
  };
  int fresh = 0, taken = 0;
  for (const detect::Detection& d : doubtful) {
    if (taken == cfg.max_per_frame) break;
    if (covered(d)) continue;
    // The close-up shows the region's bounds and a margin, square, at most a frame's side.
    const std::array<core::Vec2, 4> corners = d.region.corners();
    const auto [lo, hi] = core::bounds({corners.begin(), corners.end()});
    const core::Vec2 centre = 0.5 * (lo + hi);
    const double side_m = std::max(hi.x() - lo.x(), hi.y() - lo.y()) + 2.0 * cfg.margin_m;
    const int side_px = std::min(camera_.frame_px, std::max(kMinCloseUpPx, int(std::ceil(side_m / gsd))));
    const double half = 0.5 * side_px * gsd;
    const CloseUpTime t = closeUpTime(cfg, camera_.altitude_m, spec_.uav.max_speed_mps, (centre - uav).norm(),
                                      traffic_->stepLength());
    if (t.in_s > 0.0) traffic_->advance(t.in_s);
    const core::OrientedBox box{centre, 2.0 * half, 2.0 * half, 0.0};
    std::vector<deck::VehicleView> views;
    vehiclesInView(traffic_->footprints(), box, views);
    renderer_->renderCloseUp(centre - core::Vec2(half, half), side_px, gsd, views, state_.noise, closeup_);
    core::Mask hidden;
    if (spec_.env.mask_vehicles) {
      hidden = core::Mask(side_px, side_px, gsd);
      deck::markDrawnExtents(hidden, views, closeup_.origin, gsd, spec_.env.vehicle_mask_margin_m);
    }
    const core::Mask* blind = spec_.env.mask_vehicles ? &hidden : nullptr;
    std::vector<detect::Detection> confirmed = detector_->confirm(closeup_.image, blind, detect::FrameGeometry::of(closeup_));
    if (blind && !views.empty())
      std::erase_if(confirmed, [&](const detect::Detection& c) { return onVehicle(c, hidden, closeup_.origin, gsd); });
    state_.metrics.closeUp(closeup_, blind ? hidden : closeup_.occlusion, t.total_s());
    state_.looked_at.push_back(box);
    fresh += log(confirmed, deck::footprints(views));
    if (t.out_s > 0.0) traffic_->advance(t.out_s);
    ++taken;
  }
  // The UAV is back over its cell: what the pause rule and the observation see is the traffic now.
  if (taken > 0) trafficNow();
  last_.closeups += taken;
  times_.closeup += seconds(t0, Clock::now());
  return fresh;
}

bool InspectionEnv::allComplete() const { return surveyDone(deck_.surveyable, state_.complete, state_.given_up); }

double InspectionEnv::surveyShare() const { return env::surveyShare(deck_.surveyable, state_.complete, state_.given_up); }

CellStatus InspectionEnv::cellStatus() const {
  const size_t i = size_t(deck_.grid.index(state_.uav));
  // A cell given up for traffic is done for the rule: flying over it later costs no pauses.
  return {state_.traffic[i] != 0, state_.complete[i] || state_.given_up[i], state_.pauses};
}

rl::ActionMask InspectionEnv::actionMask() const {
  rl::ActionMask mask(kNumActions, false);
  bool can_move = false;
  for (Action a : kMoves) {
    const deck::Cell t = target(state_.uav, a);
    mask[size_t(a)] = deck_.grid.inside(t) && flyable_[size_t(deck_.grid.index(t))];
    can_move = can_move || mask[size_t(a)];
  }
  // A one-cell deck has no move: pausing is then the only action left.
  mask[size_t(Action::Pause)] = !can_move || mustPause(cellStatus(), spec_.env.pause_limit);
  return mask;
}

rl::StepResult InspectionEnv::step(int action) {
  if (!traffic_) throw core::Error("env", "step before reset()");
  if (done()) throw core::Error("env", "step after the episode ended; call reset()");
  const Action requested = actionOf(action);
  const auto t0 = Clock::now();
  const deck::Grid& g = deck_.grid;
  const config::EnvConfig& cfg = spec_.env;
  const size_t here = size_t(g.index(state_.uav));
  const Control ctl = actionMask()[size_t(action)] ? applyPauseRule(requested, cellStatus(), cfg.pause_limit) : refuseAction();
  if (ctl.skip) {
    if (skipOutcome(state_.queued[here]) == SkipOutcome::Queued) {
      state_.queued[here] = 1;
      state_.revisit_queue.push_back(int(here));
    } else {
      state_.queued[here] = 0;
      state_.given_up[here] = 1;
      std::erase(state_.revisit_queue, int(here));
    }
  }
  const double dt = stepDuration(ctl.action, g.cell_m, spec_.uav.max_speed_mps, traffic_->stepLength());
  const auto t1 = Clock::now();
  traffic_->advance(dt);
  const auto t2 = Clock::now();

  StepEvents ev;
  ev.paused = ctl.action == Action::Pause;
  ev.refused = ctl.refused;
  bool returned = false;
  core::Vec2 motion = core::Vec2::Zero();
  if (ev.paused) {
    ++state_.pauses;
  } else {
    const deck::Cell next = target(state_.uav, ctl.action);
    const size_t i = size_t(g.index(next));
    returned = state_.visited[i] != 0;
    ev.new_location = !returned;
    ev.revisit = returned && state_.complete[i];
    state_.visited[i] = 1;
    motion = g.centre(next) - g.centre(state_.uav);
    state_.uav = next;
    state_.pauses = 0;
    state_.path.push_back(next);
  }
  ++state_.steps;
  const double before = times_.occupancy + times_.render + times_.detect + times_.bookkeeping + times_.closeup;
  const double closeup_before_s = state_.metrics.closeupTime();
  last_.closeups = 0;
  ev.new_cracks = observe(motion) + state_.pending_cracks;
  const double observed = times_.occupancy + times_.render + times_.detect + times_.bookkeeping + times_.closeup - before;
  state_.pending_cracks = 0;
  state_.time_s = traffic_->time() - state_.start_time_s;
  state_.completed = allComplete();
  ev.completed = state_.completed && !state_.end_paid;
  state_.end_paid = state_.completed;
  const double reward = stepReward(cfg.reward, ev);
  state_.truncated = !state_.completed && state_.steps >= cfg.max_steps;
  state_.metrics.step(ctl, returned, reward);

  last_.requested = requested;
  last_.control = ctl;
  last_.events = ev;
  last_.reward = reward;
  last_.duration_s = dt + state_.metrics.closeupTime() - closeup_before_s;
  rl::StepResult out = result(reward * cfg.reward.scale);

  times_.traffic += seconds(t1, t2);
  times_.bookkeeping += seconds(t0, Clock::now()) - seconds(t1, t2) - observed;
  ++times_.steps;
  return out;
}

rl::StepResult InspectionEnv::result(double reward) const {
  rl::StepResult r;
  r.observation = observation();
  r.reward = reward;
  r.terminated = state_.completed;
  r.truncated = state_.truncated;
  r.info = {{"forced_pause", last_.control.forced ? 1.0 : 0.0},
            {"skip", last_.control.skip ? 1.0 : 0.0},
            {"paused", last_.events.paused ? 1.0 : 0.0},
            {"refused", last_.control.refused ? 1.0 : 0.0},
            {"new_cracks", double(last_.events.new_cracks)},
            {"time_s", state_.time_s},
            {"coverage", state_.coverage->fraction()},
            {"queued", double(state_.revisit_queue.size())}};
  if (done()) {
    r.info["completion_time_s"] = state_.time_s;
    r.info["episode_reward"] = metrics().total_reward;  // Sec. IV-C units, whatever the scale
  }
  return r;
}

rl::Observation InspectionEnv::observation() const {
  GridState s;
  s.grid = &deck_.grid;
  s.surveyable = &deck_.surveyable;
  s.complete = &state_.complete;
  s.crack = &state_.crack;
  s.traffic = &state_.traffic;
  s.queued = &state_.queued;
  s.given_up = &state_.given_up;
  s.uav = state_.uav;
  s.pauses = state_.pauses;
  s.pause_limit = spec_.env.pause_limit;
  s.coverage = state_.coverage ? state_.coverage->fraction() : 0.0;
  const std::vector<deck::Cell> way = wayToWork(deck_.grid, flyable_, deck_.surveyable, state_);
  if (way.size() >= 2) s.way = int(moveBetween(state_.uav, way[1]));
  return encodeObservation(layout_, s);
}

EpisodeMetrics InspectionEnv::metrics() const {
  EpisodeMetrics m = state_.metrics.snapshot(state_.time_s, state_.coverage ? state_.coverage->fraction() : 0.0,
                                             state_.completed, state_.truncated);
  m.cells_given_up = int(std::count(state_.given_up.begin(), state_.given_up.end(), 1));
  m.cells_revisited = int(std::count(state_.revisited.begin(), state_.revisited.end(), 1));
  return m;
}

}  // namespace shm::env
