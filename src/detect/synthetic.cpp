#include "detect/synthetic.hpp"

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/rng.hpp"
#include "core/seed_mix.hpp"
#include "deck/crack.hpp"
#include "deck/false_crack.hpp"
#include "deck/paint.hpp"
#include "detect/concrete_texture.hpp"
#include "detect/dataset.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace shm::detect {

using core::Vec2;

namespace {

constexpr double kRes = kCloseUpMetres / kCloseUpPx;  // m per pixel

// The concrete under everything, as grey levels (0-255), before tinting.
core::Raster<std::uint8_t> concrete(core::Rng& rng) {
  const int n = kCloseUpPx;
  std::vector<float> v(size_t(n) * n, float(rng.uniform(115.0, 195.0)));
  addValueNoise(v, n, rng.uniform(60.0, 160.0), rng.uniform(4.0, 16.0), rng);  // blotches
  addValueNoise(v, n, rng.uniform(12.0, 30.0), rng.uniform(2.0, 8.0), rng);    // trowel marks
  addValueNoise(v, n, rng.uniform(2.0, 4.0), rng.uniform(2.0, 6.0), rng);      // grain
  // Light falling off across the patch (a hand-held photo, a low sun).
  const Vec2 dir = core::direction(rng.uniform(0.0, 2 * M_PI));
  const double slope = rng.uniform(0.0, 0.25) / n;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) v[size_t(r) * n + c] *= float(1.0 + slope * ((c - n / 2) * dir.x() + (r - n / 2) * dir.y()));
  // Pores and aggregate: small dark holes and light or dark stones of 1-3 pixels.
  const int spots = int(rng.uniform(20.0, 160.0));
  for (int k = 0; k < spots; ++k) {
    const int r0 = int(rng.index(n)), c0 = int(rng.index(n)), rad = 1 + int(rng.index(2));
    const double d = rng.bernoulli(0.7) ? -rng.uniform(20.0, 60.0) : rng.uniform(10.0, 30.0);
    for (int r = std::max(0, r0 - rad); r <= std::min(n - 1, r0 + rad); ++r)
      for (int c = std::max(0, c0 - rad); c <= std::min(n - 1, c0 + rad); ++c)
        if ((r - r0) * (r - r0) + (c - c0) * (c - c0) <= rad * rad) v[size_t(r) * n + c] += float(d);
  }
  core::Raster<std::uint8_t> out(n, n, kRes);
  for (size_t i = 0; i < v.size(); ++i) out.data[i] = std::uint8_t(std::clamp(v[i], 0.0f, 255.0f));
  return out;
}

// A random placement through the patch: a point near the middle and any angle.
std::pair<Vec2, double> placement(core::Rng& rng, double length) {
  const double angle = rng.uniform(0.0, 2 * M_PI);
  const Vec2 mid(rng.uniform(0.3, 0.7) * kCloseUpMetres, rng.uniform(0.3, 0.7) * kCloseUpMetres);
  return {mid - core::direction(angle) * (0.5 * length), angle};
}

void drawCrack(core::Raster<std::uint8_t>& grey, core::Rng& rng) {
  config::CrackConfig cfg;
  cfg.min_length_m = 1.5, cfg.max_length_m = 7.0;  // 75-350 px: most cross the patch, as in the photos
  cfg.min_width_m = 0.03, cfg.max_width_m = 0.2;   // 1.5-10 px at the widest
  const deck::Crack local = deck::makeCrack(deck::drawCrackKind(rng), cfg, rng);
  const auto [at, angle] = placement(rng, local.length_m);
  deck::Marking m = deck::placed(local, at, angle).marking;
  // Open cracks vary in how dark their shadowed inside looks.
  const double tone = rng.uniform(10.0, 70.0), alpha = rng.uniform(0.65, 0.95);
  for (deck::Stroke& s : m.strokes) s.tone = tone, s.alpha = alpha;
  deck::paint(grey, m);
}

void drawFalseCrack(core::Raster<std::uint8_t>& grey, core::Rng& rng) {
  config::CrackConfig cfg;
  cfg.min_length_m = 1.5, cfg.max_length_m = 6.0;
  const deck::FalseCrack local = deck::makeFalseCrack(deck::drawFalseKind(rng), cfg, rng);
  double extent = 0.0;
  for (const core::Polyline& l : local.lines) extent = std::max(extent, core::length(l));
  const auto [at, angle] = placement(rng, std::min(extent, 3.0));
  deck::paint(grey, deck::placed(local, at, angle).marking);
}

// Weathered concrete tints: grey with a little warmth or coolness, per channel factors.
deck::Image tint(core::Raster<std::uint8_t>& grey, core::Rng& rng) {
  // Optics soften every painted edge a little, as a photo would.
  cv::Mat g(grey.height, grey.width, CV_8UC1, grey.data.data());
  cv::GaussianBlur(g, g, cv::Size(0, 0), rng.uniform(0.4, 1.1));
  const double warm = rng.uniform(-0.04, 0.1);
  const double f[3] = {1.0 + warm, 1.0 + 0.3 * warm, 1.0 - warm};
  const double sigma = rng.uniform(1.0, 4.0);  // sensor noise, grey levels
  deck::Image img(kCloseUpPx, kCloseUpPx, 3);
  for (int r = 0; r < kCloseUpPx; ++r)
    for (int c = 0; c < kCloseUpPx; ++c) {
      const double g = grey.at(r, c);
      const double noise = sigma * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5) * 2.0;
      for (int ch = 0; ch < 3; ++ch) img.at(r, c, ch) = std::uint8_t(std::clamp(g * f[ch] + noise, 0.0, 255.0));
    }
  return img;
}

}  // namespace

deck::Image makeCloseUp(bool crack, std::uint64_t seed, std::uint64_t index) {
  core::Rng rng(core::splitmix64(core::splitmix64(seed) ^ (index * 2 + (crack ? 1 : 0))));
  core::Raster<std::uint8_t> grey = concrete(rng);
  // Distractors either class may show, so a dark mark alone does not mean "crack".
  if (rng.bernoulli(crack ? 0.25 : 0.5)) drawFalseCrack(grey, rng);
  if (crack) {
    drawCrack(grey, rng);
    if (rng.bernoulli(0.2)) drawCrack(grey, rng);
  }
  return tint(grey, rng);
}

void writeSyntheticDataset(const std::string& dir, int images, std::uint64_t seed, bool quiet, const PatchMaker& make) {
  namespace fs = std::filesystem;
  if (images < 2) throw core::Error("dataset", "--images must be at least 2 (one per class), got " + std::to_string(images));
  createClassFolders(dir);
  const int positives = (images + 1) / 2;
  core::Progress progress("dataset", images, quiet);
  for (int i = 0; i < images; ++i) {
    const bool crack = i < positives;
    const int k = crack ? i : i - positives;
    char name[32];
    std::snprintf(name, sizeof name, "%05d.png", k + 1);
    deck::writePng((fs::path(dir) / (crack ? "Positive" : "Negative") / name).string(), make(crack, seed, std::uint64_t(k)));
    if ((i + 1) % 100 == 0 || i + 1 == images) progress.update(i + 1);
  }
  progress.finish();
}

}  // namespace shm::detect
