#pragma once
// Inline scenes for the detect tests, rendered by the deck module as the simulator renders
// them: a 100 m x 100 m deck (one camera footprint, one 512 x 512 frame at the paper's GSD)
// with features placed at random or by hand.

#include "config/deck.hpp"
#include "core/bridge.hpp"
#include "core/rng.hpp"
#include "deck/camera.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"
#include "deck/renderer.hpp"
#include "deck/surface.hpp"

#include <cmath>

namespace shm::detect::test {

/// A side x side deck with its frame at the net origin and no lanes (so no paint lines).
inline core::BridgeGeometry squareDeck(double side = 100.0) {
  core::BridgeGeometry g;
  g.length = side;
  g.breadth = side;
  g.area = {{core::Vec2(0, 0), core::Vec2(side, 0), core::Vec2(side, side), core::Vec2(0, side)}};
  return g;
}

struct Scene {
  deck::DeckModel model;
  deck::GroundTruth truth;
  deck::Frame frame;
};

/// Renders the truth (deck coordinates on the 100 m deck) in one frame over the deck centre.
inline Scene renderScene(deck::GroundTruth truth, std::uint64_t seed, const std::vector<deck::VehicleView>& vehicles = {}) {
  Scene s;
  const config::UavConfig uav;
  const config::CameraConfig camCfg;
  const deck::Camera cam = deck::makeCamera(uav, camCfg);
  s.model = deck::buildDeckModel(squareDeck(), config::DeckConfig{}, cam.footprint_m);
  s.truth = std::move(truth);
  const deck::DeckTexture tex = deck::renderDeckTexture(s.model, s.truth, cam.gsd_m, seed);
  const deck::FrameRenderer renderer(tex, cam, camCfg);
  core::Rng rng(seed + 1);
  renderer.render(core::Vec2(50, 50), vehicles, core::Vec2::Zero(), rng, s.frame);
  return s;
}

/// Features placed at random by the deck module (`cracks` real, `falses` false cracks).
inline Scene randomScene(int cracks, int falses, std::uint64_t seed) {
  config::CrackConfig cfg;
  cfg.count = cracks;
  cfg.false_count = falses;
  const deck::DeckModel model = deck::buildDeckModel(squareDeck(), config::DeckConfig{}, 100.0);
  core::Rng rng(seed);
  return renderScene(deck::placeFeatures(model, cfg, rng), seed);
}

/// One straight crack of `length` m and `width` m through `at` at `angle` rad.
inline deck::Crack straightCrack(core::Vec2 at, double angle, double length, double width, std::uint64_t seed) {
  config::CrackConfig cfg;
  cfg.min_length_m = cfg.max_length_m = length;
  cfg.min_width_m = cfg.max_width_m = width;
  core::Rng rng(seed);
  const deck::Crack local = deck::makeCrack(deck::CrackKind::Straight, cfg, rng);
  return deck::placed(local, at - core::direction(angle) * (0.5 * length), angle);
}

}  // namespace shm::detect::test
