#include "core/error.hpp"
#include "detect/canny.hpp"
#include "env/inspection_env.hpp"
#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"
#include "rl/conformance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace shm;
using namespace shm::env;

namespace {

// Steps `env` with a requested action that must be valid; returns the result.
rl::StepResult act(InspectionEnv& env, Action a) { return env.step(int(a)); }

// The move the way-to-work flags of `o` set (exactly one), with the default 5 x 5 window.
Action wayOf(const rl::Observation& o) {
  const Eigen::VectorXf flags = o.segment(kWindowChannels * 25 + kScalarFeatures, kWayFeatures);
  REQUIRE(flags.sum() == 1.f);
  return Action(std::max_element(flags.data(), flags.data() + kWayFeatures) - flags.data());
}

// A detector in doubt about one deck spot whenever a frame shows it, reporting nothing itself;
// its close-up detector confirms a crack there when `confirms`. It counts the close-ups it scored.
class DoubtfulSpot final : public detect::Detector {
public:
  DoubtfulSpot(const core::Vec2& spot, bool confirms) : spot_(spot), confirms_(confirms) {}
  std::vector<detect::Detection> detect(const deck::Image&, const core::Mask*, const detect::FrameGeometry&) const override {
    return {};
  }
  bool secondLook() const override { return true; }
  std::vector<detect::Detection> doubtful(const deck::Image& frame, const core::Mask*,
                                          const detect::FrameGeometry& where) const override {
    return shows(frame, where) ? std::vector<detect::Detection>{at(where, 0.55)} : std::vector<detect::Detection>{};
  }
  std::vector<detect::Detection> confirm(const deck::Image& closeup, const core::Mask*,
                                         const detect::FrameGeometry& where) const override {
    ++scored;
    closeup_gsd_m = where.m_per_px;
    return confirms_ && shows(closeup, where) ? std::vector<detect::Detection>{at(where, 0.9)} : std::vector<detect::Detection>{};
  }
  detect::Verdict classify(const deck::Image&) const override { return {}; }
  std::string name() const override { return "spot"; }

  mutable int scored = 0;
  mutable double closeup_gsd_m = 0.0;

private:
  bool shows(const deck::Image& image, const detect::FrameGeometry& where) const {
    const core::Vec2 d = (spot_ - where.origin) / where.m_per_px;
    return d.x() >= 0 && d.y() >= 0 && d.x() < image.width && d.y() < image.height;
  }
  detect::Detection at(const detect::FrameGeometry& where, double confidence) const {
    detect::Detection d;
    d.region = core::OrientedBox{spot_, 2.0, 0.5, 0.0};
    d.axis = {spot_ - core::Vec2(1, 0), spot_ + core::Vec2(1, 0)};
    d.confidence = confidence;
    d.m_per_px = where.m_per_px;
    return d;
  }
  core::Vec2 spot_;
  bool confirms_;
};

}  // namespace

TEST_CASE("a doubtful spot gets one close-up at the finer pixel, costing the computed time", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  const core::Vec2 spot(14, 7);  // in the base cell (0, 0), centred at (10, 10)
  for (config::CloseUpMethod method : {config::CloseUpMethod::Zoom, config::CloseUpMethod::Descend}) {
    s.closeup.method = method;
    const auto spotty = std::make_shared<DoubtfulSpot>(spot, false);
    InspectionEnv env(s, deck, test::noTraffic(), spotty);
    env.reset(1);
    const CloseUpTime t = closeUpTime(s.closeup, s.uav.altitude_m, s.uav.max_speed_mps, (spot - core::Vec2(10, 10)).norm(), 0.5);
    CHECK(t.total_s() == Approx(method == config::CloseUpMethod::Zoom ? 1.5 : 2 * 2.5 + 0.5));
    // The reset's frame showed the spot: one close-up, three times finer, its time the survey's.
    CHECK(spotty->scored == 1);
    CHECK(spotty->closeup_gsd_m == Approx(env.camera().gsd_m / 3));
    CHECK(env.lastCloseUp().gsd_m == Approx(env.camera().gsd_m / 3));
    CHECK(env.metrics().closeups == 1);
    CHECK(env.metrics().closeup_time_s == Approx(t.total_s()));
    CHECK(env.state().time_s == Approx(t.total_s()));
    CHECK(env.traffic().time() == Approx(t.total_s()));
    // Away from it no close-up; back over it none again: the spot was looked at.
    act(env, Action::Right);
    CHECK(env.lastStep().closeups == 0);
    CHECK(env.lastStep().duration_s == Approx(1.0));
    act(env, Action::Left);
    CHECK(spotty->scored == 1);
    CHECK(env.metrics().completion_time_s == Approx(t.total_s() + 2.0));
    CHECK(env.state().detections.size() == 0);  // not confirmed, not reported
  }
}

TEST_CASE("a close-up's confirmed crack is reported, measured at the close-up's pixel", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  const config::Settings s = test::smallSettings();
  const auto spotty = std::make_shared<DoubtfulSpot>(core::Vec2(34, 12), true);  // in cell (1, 0)
  InspectionEnv env(s, deck, test::noTraffic(), spotty);
  env.reset(1);
  CHECK(env.metrics().closeups == 0);
  const rl::StepResult r = act(env, Action::Right);
  CHECK(env.lastStep().closeups == 1);
  CHECK(env.lastStep().duration_s == Approx(1.0 + 1.5));
  CHECK(r.info.at("time_s") == Approx(2.5));
  REQUIRE(env.state().detections.size() == 1);
  CHECK(env.state().detections.all()[0].detection.m_per_px == Approx(env.camera().gsd_m / 3));
  CHECK(env.lastStep().events.new_cracks == 1);  // rewarded as any report
}

TEST_CASE("without a doubt band no close-up is taken and nothing changes", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  config::CannyConfig none;
  none.doubt_band = 0.0;
  InspectionEnv env(s, deck, test::laneTraffic(deck, 6), std::make_shared<detect::CannyDetector>(none));
  LawnmowerPolicy mower(env);
  const EpisodeResult r = runEpisode(env, mower, 3);
  CHECK(r.metrics.closeups == 0);
  CHECK(r.metrics.closeup_time_s == 0.0);
  CHECK(env.lastCloseUp().image.width == 0);
}

TEST_CASE("InspectionEnv passes the rl conformance check without traffic", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  const rl::ConformanceResult r = rl::checkConformance(env, {2, 1000, 7});
  INFO(r.report());
  CHECK(r.ok());
  CHECK(r.episodes == 2);
}

TEST_CASE("InspectionEnv passes the rl conformance check with scripted moving traffic", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 20;
  InspectionEnv env(s, deck, test::laneTraffic(deck, 12), test::canny());
  const rl::ConformanceResult r = rl::checkConformance(env, {2, 1000, 11});
  INFO(r.report());
  CHECK(r.ok());
}

TEST_CASE("grid and observation size and mask on a 5 x 3 deck", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  CHECK(env.deck().grid.cols == 5);
  CHECK(env.deck().grid.rows == 3);
  CHECK(env.observationSize() == 5 * 25 + 5 + 4 + 16);
  CHECK(env.numActions() == 5);
  const rl::Observation o = env.reset(3);
  CHECK(o.size() == env.observationSize());
  CHECK(env.state().uav == deck::Cell{0, 0});
  // At the base corner only up and right are allowed; no traffic, so no pause (Alg. 1).
  CHECK(env.actionMask() == rl::ActionMask{true, false, false, true, false});
  CHECK_THROWS_AS(env.step(kNumActions), core::Error);  // outside the action space
  // The base is inspected by the reset frame: with no traffic, complete.
  CHECK(env.state().complete[0]);
  CHECK(env.state().visited[0]);
}

TEST_CASE("an action outside the mask holds the cell one traffic step at a move's reward", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  env.reset(3);
  const config::RewardConfig& r = test::smallSettings().env.reward;
  for (Action masked : {Action::Left, Action::Pause}) {  // off the deck; a pause with no traffic (Alg. 1)
    const double before_s = env.state().time_s;
    const rl::StepResult out = act(env, masked);
    CHECK(env.state().uav == deck::Cell{0, 0});
    CHECK(out.info.at("refused") == 1.0);
    CHECK(out.info.at("time_s") - before_s == Approx(0.5));  // one traffic step
    CHECK(env.lastStep().reward == Approx(r.move));           // not the pause's r_p: no cheaper way to wait
  }
  CHECK(env.metrics().forced_pauses == 2);
  CHECK(act(env, Action::Right).info.at("refused") == 0.0);
}

TEST_CASE("the observation's way to work is wayToWork's first move", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  // From the base corner the nearest unfinished cells are (1, 0) and (0, 1); ties go by grid index.
  CHECK(wayOf(env.reset(3)) == Action::Right);
  CHECK(wayOf(act(env, Action::Up).observation) == Action::Right);  // (1, 1) beside (0, 1), index first
  for (int i = 0; i < 3; ++i) act(env, Action::Right);             // (3, 1): (4, 1) and (3, 0), (3, 2) left
  CHECK(wayOf(env.observation()) == Action::Down);                  // (3, 0) has the lowest index
}

TEST_CASE("a vehicle standing in a cell turns the way to work aside until it leaves", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  // A truck stopped in (1, 0), the cell the way would take from the base, for 3 s.
  auto parked = [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 3.0); };
  InspectionEnv env(test::smallSettings(), deck, parked, test::canny());
  const rl::Observation first = env.reset(3);
  const deck::Grid& g = env.deck().grid;
  CHECK(env.state().standing[size_t(g.index({1, 0}))]);
  CHECK(std::count(env.state().standing.begin(), env.state().standing.end(), 1) == 1);
  CHECK(wayOf(first) == Action::Up);  // (0, 1), not the stopped truck's (1, 0)
  const rl::Observation later = act(env, Action::Up).observation;
  CHECK(wayOf(later) == Action::Right);  // (1, 1) beside (0, 1): the truck stands one cell below
  act(env, Action::Right);
  act(env, Action::Down);  // in (1, 0) at 3 s: gone
  CHECK(std::count(env.state().standing.begin(), env.state().standing.end(), 1) == 0);
}

TEST_CASE("a move takes cell / speed and advances traffic by it", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  env.reset(1);
  const rl::StepResult r = act(env, Action::Right);
  CHECK(r.info.at("time_s") == Approx(1.0));  // 20 m at 20 m/s: two traffic steps of 0.5 s
  CHECK(env.traffic().time() == Approx(1.0));
  CHECK(env.lastStep().duration_s == Approx(1.0));
  CHECK(env.metrics().completion_time_s == Approx(1.0));
  CHECK(env.state().uav == deck::Cell{1, 0});
}

TEST_CASE("rewards: new location and revisit of a surveyed cell", "[env]") {
  config::Settings s = test::smallSettings();
  s.cracks.count = 0;  // no crack rewards in the way
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(s, deck, test::noTraffic(), test::canny());
  env.reset(5);
  CHECK(act(env, Action::Right).reward == Approx(-1 + 5));
  CHECK(act(env, Action::Left).reward == Approx(-1 - 1));
  const EpisodeMetrics m = env.metrics();
  CHECK(m.steps == 2);
  CHECK(m.revisits == 1);
  CHECK(m.total_reward == Approx(2.0));
}

TEST_CASE("env.reward.scale scales what the learner receives, not the metrics", "[env]") {
  config::Settings s = test::smallSettings();
  s.cracks.count = 0;
  s.env.reward.scale = 0.01;
  s.env.max_steps = 2;
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(s, deck, test::noTraffic(), test::canny());
  env.reset(5);
  CHECK(act(env, Action::Right).reward == Approx(0.01 * (-1 + 5)));
  const rl::StepResult last = act(env, Action::Left);
  CHECK(last.reward == Approx(0.01 * (-1 - 1)));
  CHECK(env.metrics().total_reward == Approx(2.0));
  CHECK(last.info.at("episode_reward") == Approx(2.0));  // the episode ended (truncated) in Sec. IV-C units
}

TEST_CASE("traffic over an unfinished cell overrides a move with a pause and says so", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 3;
  // A truck parked in the base cell for 10 s: the reset frame cannot complete the base.
  InspectionEnv env(s, deck,
                    [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(10, 10), 10.0); },
                    test::canny());
  env.reset(2);
  CHECK_FALSE(env.state().complete[0]);
  CHECK(env.state().traffic[0]);
  CHECK(env.actionMask()[size_t(Action::Pause)]);
  for (int i = 0; i < 3; ++i) {
    const rl::StepResult r = act(env, i == 0 ? Action::Pause : Action::Right);
    CHECK(r.info.at("forced_pause") == (i == 0 ? 0.0 : 1.0));  // a requested pause is not forced
    CHECK(env.state().uav == deck::Cell{0, 0});
    CHECK(r.reward == Approx(10.0 * r.info.at("new_cracks")));  // r_p = 0, plus any crack the reset frame found
    CHECK(env.traffic().time() == Approx(0.5 * (i + 1)));       // a pause waits one traffic step
  }
  CHECK(env.state().pauses == 3);
  CHECK_FALSE(env.actionMask()[size_t(Action::Pause)]);  // delta reached: Alg. 1 moves on
  // delta pauses reached: the move goes through and the base is queued.
  const rl::StepResult r = act(env, Action::Right);
  CHECK(r.info.at("skip") == 1.0);
  CHECK(r.info.at("forced_pause") == 0.0);
  CHECK(env.state().uav == deck::Cell{1, 0});
  CHECK(env.state().queued[0]);
  CHECK(env.state().revisit_queue == std::vector<int>{0});
  CHECK(env.metrics().skips == 1);
  CHECK(env.metrics().forced_pauses == 2);
}

TEST_CASE("a standing vehicle holds its cell even when it hides less than the completion share allows", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.cell_complete_fraction = 0.95;  // a 7.1 m x 2.4 m truck hides about 4 % of the base cell's 400 m^2
  auto parked = [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(10, 10), 10.0, 7.1, 2.4); };
  InspectionEnv held(s, deck, parked, test::canny());
  held.reset(2);
  CHECK(held.state().coverage->cellFraction({0, 0}) >= 0.95);
  CHECK_FALSE(held.state().complete[0]);
  CHECK(held.actionMask()[size_t(Action::Pause)]);
  s.env.max_unseen_patch_m2 = 20.0;  // larger than the truck's 17 m^2: the share alone decides
  InspectionEnv lenient(s, deck, parked, test::canny());
  lenient.reset(2);
  CHECK(lenient.state().complete[0]);
  CHECK_FALSE(lenient.actionMask()[size_t(Action::Pause)]);
}

TEST_CASE("same seed - same actions: the same trajectory; another seed: another deck", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::laneTraffic(deck, 8), test::canny());
  const std::vector<Action> plan = {Action::Right, Action::Up, Action::Right, Action::Up, Action::Right};
  auto run = [&](std::uint64_t seed) {
    std::vector<rl::Observation> obs{env.reset(seed)};
    std::vector<double> rewards;
    for (Action a : plan) {
      const rl::StepResult r = act(env, a);
      obs.push_back(r.observation);
      rewards.push_back(r.reward);
    }
    return std::pair{obs, rewards};
  };
  const auto a = run(9);
  const auto truth9 = env.episode().truth.cracks.front().spine;
  const auto b = run(9);
  CHECK(a.second == b.second);
  for (size_t i = 0; i < a.first.size(); ++i) CHECK(a.first[i] == b.first[i]);
  run(10);
  CHECK(env.episode().truth.cracks.front().spine != truth9);
}

TEST_CASE("stepping a finished episode is refused", "[env]") {
  config::Settings s = test::smallSettings();
  s.env.max_steps = 2;
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(s, deck, test::noTraffic(), test::canny());
  env.reset(1);
  CHECK_FALSE(act(env, Action::Right).truncated);
  const rl::StepResult r = act(env, Action::Left);
  CHECK(r.truncated);
  CHECK_FALSE(r.terminated);
  CHECK(env.metrics().truncated);
  CHECK_THROWS_AS(act(env, Action::Right), core::Error);
}

TEST_CASE("invalid settings are refused with the setting's name", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.obs_window = 4;
  CHECK_THROWS_WITH(InspectionEnv(s, deck, test::noTraffic(), test::canny()), Catch::Contains("env.obs_window"));
  s = test::smallSettings();
  s.env.cell_complete_fraction = 1.5;
  CHECK_THROWS_WITH(InspectionEnv(s, deck, test::noTraffic(), test::canny()), Catch::Contains("cell_complete_fraction"));
}

TEST_CASE("a grid or raster too large for the limits is one error naming the key, not a crash", "[env]") {
  const auto deck = test::rectangleDeck(800, 600);
  config::Settings s = test::smallSettings();
  s.uav.scan_range_m = 0.01;  // 80000 x 60000 cells: an int product overflowed, then the grid was indexed out of range
  s.deck.cell_size_m = 0.0;
  CHECK_THROWS_WITH(InspectionEnv(s, deck, test::noTraffic(), test::canny()),
                    Catch::Contains("uav.scan_range_m") && Catch::Contains("limits.max_grid_cells"));
  s = test::smallSettings();
  s.traffic.occupancy_resolution_m = 1e-4;  // 8e6 x 6e6 pixels, 4.8e13 bytes
  CHECK_THROWS_WITH(InspectionEnv(s, deck, test::noTraffic(), test::canny()),
                    Catch::Contains("traffic.occupancy_resolution_m") && Catch::Contains("limits.max_raster_mb"));
}

TEST_CASE("flyable cells are the surveyable ones when connected - else the whole grid", "[env]") {
  core::BridgeGeometry g = test::rectangleDeck(100, 60);
  // An L-shaped deck: bottom row and the left column.
  g.area = {{core::Vec2(0, 0), core::Vec2(100, 0), core::Vec2(100, 20), core::Vec2(20, 20), core::Vec2(20, 60),
             core::Vec2(0, 60)}};
  const deck::DeckModel l = deck::buildDeckModel(g, {}, 20.0);
  const std::vector<char> fl = flyableCells(l);
  CHECK(std::count(fl.begin(), fl.end(), 1) == 7);
  CHECK_FALSE(fl[size_t(l.grid.index({2, 1}))]);
  // Two pieces joined only at a corner: not 4-connected, so every cell is flyable.
  g.area = {{core::Vec2(0, 0), core::Vec2(20, 0), core::Vec2(20, 20), core::Vec2(0, 20)},
            {core::Vec2(20, 20), core::Vec2(40, 20), core::Vec2(40, 40), core::Vec2(20, 40)}};
  g.length = 40;
  g.breadth = 40;
  const deck::DeckModel d = deck::buildDeckModel(g, {}, 20.0);
  const std::vector<char> all = flyableCells(d);
  CHECK(std::count(all.begin(), all.end(), 1) == 4);
}

namespace {

// Logged detections of one lawnmower episode over a crack-free deck under mixed traffic, by label.
struct VehicleRun {
  int vehicle = 0, other = 0, crack_reward_steps = 0;
  double reward = 0.0;
  long steps = 0;
};

VehicleRun crackFreeUnderTraffic(bool mask, std::uint64_t seed) {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.cracks.count = 0;
  s.env.mask_vehicles = mask;
  s.env.pause_limit = 4;
  InspectionEnv env(s, deck, test::mixedTraffic(deck, 16), test::canny());
  LawnmowerPolicy mower(env);
  VehicleRun out;
  const EpisodeResult r = runEpisode(env, mower, seed, [&](const InspectionEnv& e) {
    out.crack_reward_steps += e.lastStep().events.new_cracks > 0;
  });
  for (const LoggedDetection& d : r.detections) {
    if (d.match.kind == detect::MatchKind::Vehicle) ++out.vehicle;
    if (d.match.kind == detect::MatchKind::Other) ++out.other;
  }
  out.reward = r.metrics.total_reward;
  out.steps = r.metrics.steps;
  return out;
}

}  // namespace

TEST_CASE("with mask_vehicles, vehicles (body, windows, shadow) are not reported as cracks; without, they are", "[env]") {
  int masked = 0, unmasked = 0;
  for (std::uint64_t seed : {3u, 8u}) {
    const VehicleRun on = crackFreeUnderTraffic(true, seed), off = crackFreeUnderTraffic(false, seed);
    masked += on.vehicle;
    unmasked += off.vehicle;
    CHECK(on.vehicle == 0);
    CHECK(on.vehicle + on.other <= 1);  // the rare texture edge at most
    CHECK(on.crack_reward_steps <= 1);  // so r_c is (nearly) never paid on a crack-free deck
    CHECK(off.crack_reward_steps > on.crack_reward_steps);
  }
  CHECK(masked == 0);
  CHECK(unmasked >= 5);  // the switch's point: vehicles fool an unmasked detector
}

TEST_CASE("the detector's mask covers each vehicle's body, shadow and margin in the frame", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  InspectionEnv env(s, deck, [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(10, 10), 1e9); },
                    test::canny());
  env.reset(1);
  const deck::Frame& f = env.frame();
  const core::Mask& m = env.detectorMask();
  REQUIRE(m.width == f.image.width);
  REQUIRE(env.vehiclesInFrame().size() == 1);
  const deck::VehicleView& v = env.vehiclesInFrame()[0];
  size_t body = 0, uncovered = 0, outside = 0;
  for (int r = 0; r < m.height; ++r)
    for (int c = 0; c < m.width; ++c) {
      if (f.occlusion.at(r, c)) body += 1, uncovered += m.at(r, c) == 0;
      const core::Vec2 p = f.toDeck(r, c);
      if (!core::contains(deck::drawnExtent(v, s.env.vehicle_mask_margin_m + f.gsd_m), p)) outside += m.at(r, c) != 0;
    }
  CHECK(body > 0);
  CHECK(uncovered == 0);
  CHECK(outside == 0);
  CHECK(core::countSet(m) > body);  // the shadow and the margin too
  s.env.mask_vehicles = false;
  InspectionEnv open(s, deck, [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(10, 10), 1e9); },
                     test::canny());
  open.reset(1);
  CHECK(core::countSet(open.detectorMask()) == 0);
}

TEST_CASE("every real crack not found has one miss reason, and they add up to the misses", "[env]") {
  config::Settings s = test::smallSettings();
  s.cracks.count = 6;
  s.cracks.min_width_m = 0.02;  // some far below a pixel
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(s, deck, test::laneTraffic(deck, 6), test::canny());
  LawnmowerPolicy policy(env);
  for (std::uint64_t seed : {1, 2, 3}) {
    runEpisode(env, policy, seed);
    const EpisodeMetrics m = env.metrics();
    const std::vector<deck::MissRow> misses = env.misses();
    int reasons = 0;
    for (int n : m.miss_reasons) reasons += n;
    CHECK(int(misses.size()) == m.cracks_total - m.cracks_detected);
    CHECK(reasons == m.cracks_total - m.cracks_detected);
    for (const deck::MissRow& r : misses) CHECK(r.width_px == Approx(r.width_m / env.camera().gsd_m));
  }
}

TEST_CASE("a fixed deck's features and surface are flown by every reset, traffic still from the seed", "[env]") {
  const core::BridgeGeometry deck = test::rectangleDeck(500, 300);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  env.reset(1);
  const deck::GroundTruth drawn = env.episode().truth;
  REQUIRE(!drawn.cracks.empty());
  deck::GroundTruth one;
  one.cracks = {drawn.cracks.front()};
  env.fixFeatures({one, 77});
  env.reset(2);
  REQUIRE(env.episode().truth.cracks.size() == 1);
  CHECK(env.episode().truth.cracks.front().spine == drawn.cracks.front().spine);
  const std::vector<std::uint8_t> surface = env.episode().texture.grey().data;
  env.reset(3);
  CHECK(env.episode().truth.cracks.size() == 1);
  CHECK(env.episode().texture.grey().data == surface);
  InspectionEnv drawnEnv(test::smallSettings(), deck, test::noTraffic(), test::canny());
  drawnEnv.reset(3);
  CHECK(drawnEnv.episode().texture.grey().data != surface);
}
