#include "detect/sim_frames.hpp"

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/seed_mix.hpp"
#include "deck/camera.hpp"
#include "deck/deck_model.hpp"
#include "deck/surface.hpp"
#include "detect/dataset.hpp"
#include "detect/detector.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace shm::detect {

namespace {

constexpr double kSide = 100.0;  // m: the deck is one camera footprint

constexpr double kLane = 3.5;  // m, lane width

// A carriageway of `lanes` lanes whose lowest lane's centre lies at y0. Opposing: the upper half
// runs the other way on its own edge (SUMO's "-edge"), so the middle gets both edges' edge lines
// side by side, the solid double line of a two-way road; otherwise one edge with dashed lines.
void addCarriageway(core::BridgeGeometry& g, const std::string& edge, double y0, int lanes, bool opposing) {
  const int forward = opposing ? lanes / 2 : lanes;
  for (int i = 0; i < lanes; ++i) {
    const double y = y0 + kLane * i;
    if (i < forward)  // lane 0 is the rightmost in the direction of travel (+x): the lowest
      g.lanes.push_back({edge + "_" + std::to_string(i), edge, {core::Vec2(0, y), core::Vec2(kSide, y)}, kLane});
    else  // travelling -x, lane 0 is the highest
      g.lanes.push_back({"-" + edge + "_" + std::to_string(lanes - 1 - i), "-" + edge,
                         {core::Vec2(kSide, y), core::Vec2(0, y)}, kLane});
  }
}

}  // namespace

core::BridgeGeometry simDeckLayout(core::Rng& rng) {
  core::BridgeGeometry g;
  g.length = kSide;
  g.breadth = kSide;
  if (rng.bernoulli(0.5)) {
    g.area = {{core::Vec2(0, 0), core::Vec2(kSide, 0), core::Vec2(kSide, kSide), core::Vec2(0, kSide)}};
    addCarriageway(g, "bridge", 0.5 * kSide - 1.5 * kLane, 4, rng.bernoulli(0.5));
    return g;
  }
  const int ways = 1 + int(rng.index(2));
  double y = rng.uniform(5.0, 0.5 * kSide - (4 * kLane + 2.0));
  for (int w = 0; w < ways; ++w) {
    const int lanes = rng.bernoulli(0.5) ? 2 : 4;
    const double width = lanes * kLane + 2.0;  // the lanes and their shoulders
    g.area.push_back({core::Vec2(0, y), core::Vec2(kSide, y), core::Vec2(kSide, y + width), core::Vec2(0, y + width)});
    addCarriageway(g, "way" + std::to_string(w), y + 1.0 + 0.5 * kLane, lanes, rng.bernoulli(0.5));
    y += width + rng.uniform(2.0, 0.5 * kSide - width - 5.0);
  }
  return g;
}

SimFrame renderSimFrame(std::uint64_t seed, int cracks, int falses, int vehicles) {
  SimFrame s;
  const config::CameraConfig camCfg;
  const deck::Camera cam = deck::makeCamera(config::UavConfig{}, camCfg);
  core::Rng rng(core::splitmix64(seed));
  const core::BridgeGeometry layout = simDeckLayout(rng);
  const deck::DeckModel model = deck::buildDeckModel(layout, config::DeckConfig{}, cam.footprint_m);
  config::CrackConfig cc;
  cc.count = cracks;
  cc.false_count = falses;
  s.truth = deck::placeFeatures(model, cc, rng);
  for (int v = 0; v < vehicles; ++v) {
    const core::LaneShape& lane = layout.lanes[rng.index(layout.lanes.size())];
    const deck::VehicleKind kind = rng.bernoulli(0.7) ? deck::VehicleKind::Car : deck::VehicleKind(1 + rng.index(3));
    const double len = kind == deck::VehicleKind::Car ? 4.6 : kind == deck::VehicleKind::Van ? 5.5 : 12.0;
    const double wid = kind == deck::VehicleKind::Car ? 1.9 : 2.5;
    const core::Vec2 along = lane.shape[1] - lane.shape[0];
    const double heading = std::atan2(along.y(), along.x());
    s.vehicles.push_back({core::OrientedBox{core::Vec2(rng.uniform(5.0, 95.0), lane.shape[0].y()), len, wid, heading}, kind,
                          deck::bodyGreyFor(std::to_string(rng.next() % 1000))});
  }
  const deck::DeckTexture tex = deck::renderDeckTexture(model, s.truth, cam.gsd_m, rng.next());
  const deck::FrameRenderer renderer(tex, cam, camCfg);
  renderer.render(core::Vec2(0.5 * kSide, 0.5 * kSide), s.vehicles, core::Vec2::Zero(), rng, s.frame);
  s.labels = deck::groundTruthMask(s.truth, s.frame.image.width, s.frame.image.height, s.frame.gsd_m);
  return s;
}

std::pair<int, int> writeTileDataset(const std::string& dir, int frames, std::uint64_t seed, int tile_px, int min_crack_px,
                                     bool quiet) {
  namespace fs = std::filesystem;
  if (frames < 1) throw core::Error("dataset", "--frames must be at least 1, got " + std::to_string(frames));
  createClassFolders(dir);
  int pos = 0, neg = 0;
  core::Progress progress("tiles", frames, quiet);
  for (int f = 0; f < frames; ++f) {
    core::Rng rng(core::splitmix64(seed ^ core::splitmix64(std::uint64_t(f))));
    const SimFrame s = renderSimFrame(rng.next(), 1 + int(rng.index(4)), int(rng.index(6)), int(rng.index(5)));
    const deck::Image& img = s.frame.image;
    std::vector<deck::Image> positives, busy, plain;  // busy: false crack, vehicle or paint in view
    for (int r0 = 0; r0 + tile_px <= img.height; r0 += tile_px / 2)
      for (int c0 = 0; c0 + tile_px <= img.width; c0 += tile_px / 2) {
        int crack = 0, falsePx = 0, hidden = 0, bright = 0;
        for (int r = r0; r < r0 + tile_px; ++r)
          for (int c = c0; c < c0 + tile_px; ++c) {
            crack += s.labels.at(r, c) == deck::kMaskCrack;
            falsePx += s.labels.at(r, c) == deck::kMaskFalse;
            hidden += s.frame.occlusion.at(r, c) != 0;
            bright += img.at(r, c) > 205;
          }
        if (hidden > tile_px * tile_px / 2) continue;
        const deck::Image tile = cropImage(img, r0, c0, r0 + tile_px, c0 + tile_px);
        if (crack >= min_crack_px) positives.push_back(tile);
        else if (crack == 0) (falsePx > 0 || hidden > 0 || bright > 20 ? busy : plain).push_back(tile);
      }
    // Balance the classes per frame, hard negatives first.
    std::vector<deck::Image> negatives = busy;
    for (size_t i = 0; negatives.size() < positives.size() && i < plain.size(); ++i) negatives.push_back(plain[rng.index(plain.size())]);
    if (negatives.size() > positives.size() + 2) negatives.resize(positives.size() + 2);
    for (const auto& [list, cls, count] : {std::tuple{&positives, "Positive", &pos}, std::tuple{&negatives, "Negative", &neg}})
      for (const deck::Image& t : *list) {
        char name[32];
        std::snprintf(name, sizeof name, "%06d.png", ++*count);
        deck::writePng((fs::path(dir) / cls / name).string(), t);
      }
    progress.update(f + 1);
  }
  progress.finish();
  return {pos, neg};
}

}  // namespace shm::detect
