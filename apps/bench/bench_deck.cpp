// Deck benchmarks: the per-episode static texture and the per-step frame (target: a 512 x 512
// frame in at most 1 ms on one core, issue 3), on the paper's 800 x 600 m deck with four lanes.

#include "bench.hpp"

#include "deck/camera.hpp"
#include "deck/coverage.hpp"
#include "deck/ground_truth.hpp"
#include "deck/renderer.hpp"
#include "deck/surface.hpp"

#include <chrono>

namespace {

using namespace shm;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

core::BridgeGeometry paperDeck() {
  core::BridgeGeometry g;
  g.length = 800;
  g.breadth = 600;
  g.area = {{core::Vec2(0, 0), core::Vec2(800, 0), core::Vec2(800, 600), core::Vec2(0, 600)}};
  for (int i = 0; i < 4; ++i) {
    const double y = 293.0 + 3.5 * i;
    g.lanes.push_back({"bridge_" + std::to_string(i), "bridge", {core::Vec2(0, y), core::Vec2(800, y)}, 3.5});
  }
  return g;
}

struct PaperWorld {
  deck::Camera camera = deck::makeCamera(config::UavConfig{}, config::CameraConfig{});
  deck::DeckModel model = deck::buildDeckModel(paperDeck(), config::DeckConfig{}, camera.footprint_m);
  deck::GroundTruth truth;
  deck::DeckTexture texture;
  double begin_ms = 0.0;    // an episode's start: noise lattices and paint lists
  double texture_ms = 0.0;  // then every tile drawn

  PaperWorld() {
    config::CrackConfig cc;
    cc.count = 10;
    cc.false_count = 5;
    core::Rng rng(1);
    truth = deck::placeFeatures(model, cc, rng);
    texture = deck::DeckTexture(model, camera.gsd_m);
    const auto t0 = Clock::now();
    texture.begin(truth, 2);
    begin_ms = msSince(t0);
    const auto t1 = Clock::now();
    texture.grey();
    texture_ms = msSince(t1);
  }
};

std::vector<deck::VehicleView> twoCars(double t) {
  return {{core::OrientedBox{core::Vec2(std::fmod(20 + 25 * t, 800), 294.75), 4.6, 1.9, 0.0}, deck::VehicleKind::Car, 220},
          {core::OrientedBox{core::Vec2(std::fmod(780 - 22 * t + 800, 800), 305.25), 12.0, 2.5, M_PI}, deck::VehicleKind::Bus, 180}};
}

static bench::Register texture("deck_texture", [](bench::Report& rep) {
  const PaperWorld w;
  rep.figure("deck_texture_ms", w.texture_ms, "ms",
             "\"pixels\":" + std::to_string(w.texture.width() * w.texture.height()) + ",\"what\":\"every tile drawn\"");
  rep.figure("deck_texture_begin_ms", w.begin_ms, "ms", "\"what\":\"an episode's start, before any tile is drawn\"");
});

static bench::Register frame("deck_frame", [](bench::Report& rep) {
  const PaperWorld w;
  config::CameraConfig cfg;
  const deck::FrameRenderer renderer(w.texture, w.camera, cfg);
  core::Rng rng(3);
  deck::Frame f;
  const int frames = 400;
  const deck::Grid& g = w.model.grid;
  auto run = [&](const config::CameraConfig& c) {
    const deck::FrameRenderer r(w.texture, w.camera, c);
    const auto t0 = Clock::now();
    for (int i = 0; i < frames; ++i) {
      const deck::Cell cell = g.cell(i % g.count());
      r.render(g.centre(cell), twoCars(i * 0.5), core::Vec2(1, 0), rng, f);
    }
    return msSince(t0) / frames;
  };
  renderer.render(g.centre({3, 3}), twoCars(0), core::Vec2(1, 0), rng, f);  // warm-up
  rep.figure("deck_frame_ms", run(cfg), "ms", "\"frame_px\":512,\"vehicles\":2,\"target_ms\":1");
  config::CameraConfig blurred = cfg;
  blurred.motion_blur_px = 5;
  rep.figure("deck_frame_blur_ms", run(blurred), "ms", "\"motion_blur_px\":5");
});

static bench::Register coverage("deck_coverage", [](bench::Report& rep) {
  const PaperWorld w;
  deck::Coverage cov(w.model);
  const deck::Grid& g = w.model.grid;
  const int steps = 200;
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i)
    cov.observe(deck::footprintAt(w.camera, g.centre(g.cell(i % g.count()))), deck::footprints(twoCars(i * 0.5)));
  rep.figure("deck_coverage_observe_ms", msSince(t0) / steps, "ms", "\"resolution_m\":0.5");
});

}  // namespace
