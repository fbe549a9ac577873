#include "detect/concrete_texture.hpp"

#include "core/seed_mix.hpp"
#include "deck/crack.hpp"
#include "deck/paint.hpp"
#include "detect/synthetic.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace shm::detect {

using core::Vec2;

void addValueNoise(std::vector<float>& v, int side, double cell, double amp, core::Rng& rng) {
  const int g = int(std::ceil(side / cell)) + 2;
  std::vector<float> lat(size_t(g) * g);
  for (float& x : lat) x = float(amp * rng.uniform(-1.0, 1.0));
  const double ox = rng.uniform(0.0, 1.0), oy = rng.uniform(0.0, 1.0);  // lattice phase
  for (int r = 0; r < side; ++r) {
    const double u = r / cell + oy;
    const int iy = int(u);
    double fy = u - iy;
    fy = fy * fy * (3 - 2 * fy);
    for (int c = 0; c < side; ++c) {
      const double w = c / cell + ox;
      const int ix = int(w);
      double fx = w - ix;
      fx = fx * fx * (3 - 2 * fx);
      const float* a = &lat[size_t(iy) * g + ix];
      const float* b = a + g;
      const double top = a[0] + fx * (a[1] - a[0]), bot = b[0] + fx * (b[1] - b[0]);
      v[size_t(r) * side + c] += float(top + fy * (bot - top));
    }
  }
}

namespace {

constexpr int kN = kCloseUpPx;
constexpr double kRes = kCloseUpMetres / kCloseUpPx;  // m per pixel, as the close-ups
using Field = std::vector<float>;                    // kN x kN grey levels or weights, row-major

float& at(Field& f, int r, int c) { return f[size_t(r) * kN + c]; }

// Streaks `along` px long and `across` px wide at `angle`: value noise on a rotated, stretched
// lattice (broom finish, brush marks, the grain of a wet stain).
void addStreaks(Field& v, double along, double across, double angle, double amp, core::Rng& rng) {
  const double half = kN * 0.75;  // the rotated patch fits in [-half, half]^2
  const int gu = int(std::ceil(2 * half / along)) + 2, gw = int(std::ceil(2 * half / across)) + 2;
  std::vector<float> lat(size_t(gu) * gw);
  for (float& x : lat) x = float(amp * rng.uniform(-1.0, 1.0));
  const double cs = std::cos(angle), sn = std::sin(angle);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      const double x = c - kN / 2.0, y = r - kN / 2.0;
      const double u = (x * cs + y * sn + half) / along, w = (-x * sn + y * cs + half) / across;
      const int iu = int(u), iw = int(w);
      double fu = u - iu, fw = w - iw;
      fu = fu * fu * (3 - 2 * fu), fw = fw * fw * (3 - 2 * fw);
      const float* a = &lat[size_t(iw) * gu + iu];
      const float* b = a + gu;
      const double top = a[0] + fu * (a[1] - a[0]), bot = b[0] + fu * (b[1] - b[0]);
      at(v, r, c) += float(top + fw * (bot - top));
    }
}

// Coverage (0-1) of a straight band `width` px wide through `p` at `angle`, its edges ramped over
// `soft` px.
Field band(const Vec2& p, double angle, double width, double soft) {
  Field m(size_t(kN) * kN);
  const Vec2 normal(-std::sin(angle), std::cos(angle));
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      const double d = std::abs((Vec2(c, r) - p).dot(normal));
      at(m, r, c) = float(std::clamp((0.5 * width - d) / soft + 0.5, 0.0, 1.0));
    }
  return m;
}

// Coverage (0-1) of an irregular blob: a disc of radius 20-120 px round a point of the patch, its
// outline frayed by noise, its edge sharp or soft.
Field blob(core::Rng& rng) {
  Field f(size_t(kN) * kN, 0.0f);
  addValueNoise(f, kN, rng.uniform(12.0, 50.0), rng.uniform(0.2, 0.6), rng);
  const Vec2 c(rng.uniform(-0.1, 1.1) * kN, rng.uniform(-0.1, 1.1) * kN);
  const double radius = rng.uniform(20.0, 120.0), soft = rng.uniform(0.02, 0.4);
  for (int r = 0; r < kN; ++r)
    for (int k = 0; k < kN; ++k) {
      const double x = 1.0 - (Vec2(k, r) - c).norm() / radius + at(f, r, k);
      at(f, r, k) = float(std::clamp(x / soft, 0.0, 1.0));
    }
  return f;
}

// v pulled towards `tone` by coverage m times alpha.
void blendTo(Field& v, const Field& m, double tone, double alpha) {
  for (size_t i = 0; i < v.size(); ++i) v[i] += float(m[i] * alpha * (tone - v[i]));
}

// v scaled by 1 - m (1 - factor): a shadow or a wet patch darkens what is under it.
void darken(Field& v, const Field& m, double factor) {
  for (size_t i = 0; i < v.size(); ++i) v[i] *= float(1.0 - m[i] * (1.0 - factor));
}

Vec2 anyPoint(core::Rng& rng) { return Vec2(rng.uniform(0.1, 0.9) * kN, rng.uniform(0.1, 0.9) * kN); }

// Round spots: pores (dark, a light lip) and aggregate (light or dark stones, 2-9 px).
void spots(Field& v, int count, double rmin, double rmax, double dmin, double dmax, double darkShare, core::Rng& rng) {
  for (int k = 0; k < count; ++k) {
    const double cr = rng.uniform(0.0, kN), cc = rng.uniform(0.0, kN), rad = rng.uniform(rmin, rmax);
    const double ecc = rng.uniform(0.6, 1.0), ang = rng.uniform(0.0, M_PI);
    const double d = rng.bernoulli(darkShare) ? -rng.uniform(dmin, dmax) : rng.uniform(dmin, dmax) * 0.7;
    const int r0 = std::max(0, int(cr - rad - 1)), r1 = std::min(kN - 1, int(cr + rad + 1));
    const int c0 = std::max(0, int(cc - rad - 1)), c1 = std::min(kN - 1, int(cc + rad + 1));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const double x = c - cc, y = r - cr;
        const double u = (x * std::cos(ang) + y * std::sin(ang)) / rad, w = (-x * std::sin(ang) + y * std::cos(ang)) / (rad * ecc);
        const double q = u * u + w * w;
        if (q <= 1.0) at(v, r, c) += float(d * (1.0 - 0.5 * q));
        else if (q <= 1.6 && d < 0) at(v, r, c) += float(-0.25 * d);  // the lip round a pore
      }
  }
}

// The concrete itself: tone, blotches, grain, pores, aggregate, trowel or broom finish.
Field surface(core::Rng& rng) {
  Field v(size_t(kN) * kN, float(rng.uniform(70.0, 210.0)));
  addValueNoise(v, kN, rng.uniform(50.0, 200.0), rng.uniform(2.0, 22.0), rng);  // blotches
  addValueNoise(v, kN, rng.uniform(8.0, 30.0), rng.uniform(1.0, 10.0), rng);    // mottling
  addValueNoise(v, kN, rng.uniform(1.5, 4.0), rng.uniform(1.0, 9.0), rng);      // grain
  if (rng.bernoulli(0.35)) {  // broom finish: fine parallel streaks
    const double angle = rng.uniform(0.0, M_PI);
    addStreaks(v, rng.uniform(20.0, 120.0), rng.uniform(1.0, 3.0), angle, rng.uniform(2.0, 9.0), rng);
  }
  if (rng.bernoulli(0.35)) {  // trowel swirls: faint overlapping arcs
    const int arcs = 3 + int(rng.index(12));
    for (int k = 0; k < arcs; ++k) {
      const Vec2 c(rng.uniform(-0.5, 1.5) * kN, rng.uniform(-0.5, 1.5) * kN);
      const double rad = rng.uniform(30.0, 220.0), w = rng.uniform(2.0, 12.0), d = rng.uniform(-8.0, 8.0);
      const double a0 = rng.uniform(0.0, 2 * M_PI), span = rng.uniform(0.5, 2.5);
      for (int r = 0; r < kN; ++r)
        for (int col = 0; col < kN; ++col) {
          const Vec2 p = Vec2(col, r) - c;
          const double off = std::abs(p.norm() - rad);
          double a = std::atan2(p.y(), p.x()) - a0;
          a -= 2 * M_PI * std::floor(a / (2 * M_PI));
          if (off < w && a < span) at(v, r, col) += float(d * (1.0 - off / w));
        }
    }
  }
  if (rng.bernoulli(0.85)) spots(v, 10 + int(rng.index(300)), 0.6, 3.5, 15.0, 70.0, 0.85, rng);  // pores
  if (rng.bernoulli(0.6)) spots(v, 5 + int(rng.index(120)), 2.0, 9.0, 8.0, 40.0, 0.4, rng);     // aggregate
  return v;
}

// One crack-like thing that is not a crack.
void distractor(Field& v, core::Rng& rng) {
  double mean = 0.0;
  for (float x : v) mean += x;
  mean /= double(v.size());
  switch (rng.index(8)) {
    case 0: {  // formwork: a thin straight line, a tone step across it, sometimes a parallel one
      const double angle = rng.uniform(0.0, M_PI);
      const Vec2 p = anyPoint(rng);
      const double step = rng.uniform(-15.0, 15.0);
      const Vec2 normal(-std::sin(angle), std::cos(angle));
      for (int r = 0; r < kN; ++r)
        for (int c = 0; c < kN; ++c)
          if ((Vec2(c, r) - p).dot(normal) > 0) at(v, r, c) += float(step);
      const int lines = 1 + int(rng.index(2));
      for (int k = 0; k < lines; ++k)
        blendTo(v, band(p + normal * (k * rng.uniform(20.0, 120.0)), angle, rng.uniform(0.8, 2.5), rng.uniform(0.3, 1.0)),
                rng.bernoulli(0.7) ? mean - rng.uniform(20.0, 70.0) : mean + rng.uniform(15.0, 40.0), rng.uniform(0.4, 0.9));
      break;
    }
    case 1: {  // a sawn or formed joint: a straight dark groove, bright chamfers either side
      const double angle = rng.uniform(0.0, M_PI), w = rng.uniform(2.0, 9.0);
      const Vec2 p = anyPoint(rng);
      if (rng.bernoulli(0.5)) blendTo(v, band(p, angle, w + rng.uniform(3.0, 8.0), 1.0), mean + rng.uniform(10.0, 35.0), 0.6);
      blendTo(v, band(p, angle, w, rng.uniform(0.4, 1.5)), rng.uniform(10.0, 70.0), rng.uniform(0.6, 0.95));
      break;
    }
    case 2:  // a stain, soft or sharp-edged
      blendTo(v, blob(rng), mean - rng.uniform(15.0, 70.0), rng.uniform(0.3, 0.9));
      break;
    case 3: {  // efflorescence: white bloom, often running in streaks
      Field m = blob(rng);
      if (rng.bernoulli(0.6)) {
        Field s(size_t(kN) * kN, 0.5f);
        addStreaks(s, rng.uniform(60.0, 200.0), rng.uniform(3.0, 10.0), rng.uniform(0.0, M_PI), 0.5, rng);
        for (size_t i = 0; i < m.size(); ++i) m[i] = std::clamp(m[i] * 2.0f * s[i], 0.0f, 1.0f);
      }
      blendTo(v, m, rng.uniform(215.0, 250.0), rng.uniform(0.3, 0.8));
      break;
    }
    case 4:  // oil: a dark smooth blob
      blendTo(v, blob(rng), rng.uniform(20.0, 70.0), rng.uniform(0.4, 0.85));
      break;
    case 5: {  // tyre marks: two soft parallel bands with tread
      const double angle = rng.uniform(0.0, M_PI), w = rng.uniform(8.0, 35.0), gap = rng.uniform(25.0, 90.0);
      const Vec2 p = anyPoint(rng), normal(-std::sin(angle), std::cos(angle));
      Field tread(size_t(kN) * kN, 0.7f);
      addStreaks(tread, rng.uniform(2.0, 6.0), rng.uniform(10.0, 40.0), angle, 0.3, rng);
      for (int k = 0; k < 2; ++k) {
        Field m = band(p + normal * (k * gap), angle, w, rng.uniform(2.0, 8.0));
        for (size_t i = 0; i < m.size(); ++i) m[i] *= tread[i];
        blendTo(v, m, rng.uniform(20.0, 60.0), rng.uniform(0.2, 0.6));
      }
      break;
    }
    case 6: {  // tie holes of the formwork: a row of round dark holes
      const double angle = rng.uniform(0.0, M_PI), spacing = rng.uniform(30.0, 90.0), rad = rng.uniform(2.5, 7.0);
      const Vec2 p = anyPoint(rng), dir(std::cos(angle), std::sin(angle));
      for (int k = -4; k <= 4; ++k) {
        const Vec2 h = p + dir * (k * spacing);
        for (int r = std::max(0, int(h.y() - rad)); r <= std::min(kN - 1, int(h.y() + rad)); ++r)
          for (int c = std::max(0, int(h.x() - rad)); c <= std::min(kN - 1, int(h.x() + rad)); ++c)
            if ((Vec2(c, r) - h).norm() <= rad) at(v, r, c) = float(0.5 * at(v, r, c) + rng.uniform(5.0, 25.0));
      }
      break;
    }
    default: {  // a repaired patch: a lighter or darker rectangle of smoother mortar
      const double angle = rng.uniform(0.0, M_PI), w = rng.uniform(40.0, 200.0);
      blendTo(v, band(anyPoint(rng), angle, w, rng.uniform(0.5, 3.0)), mean + rng.uniform(-30.0, 30.0), rng.uniform(0.4, 0.9));
      break;
    }
  }
}

// Shadows and wet patches darken everything under them, cracks included.
void overlay(Field& v, core::Rng& rng) {
  switch (rng.index(3)) {
    case 0: {  // railing: parallel posts, sometimes a rail across them
      const double angle = rng.uniform(0.0, M_PI), spacing = rng.uniform(15.0, 70.0), w = rng.uniform(3.0, 16.0);
      const double soft = rng.uniform(1.0, 6.0), f = rng.uniform(0.4, 0.8);
      const Vec2 p = anyPoint(rng), normal(-std::sin(angle), std::cos(angle));
      for (int k = -6; k <= 6; ++k) darken(v, band(p + normal * (k * spacing), angle, w, soft), f);
      if (rng.bernoulli(0.5)) darken(v, band(anyPoint(rng), angle + M_PI / 2, rng.uniform(6.0, 25.0), soft), f);
      break;
    }
    case 1: {  // a vehicle: a large dark region with a soft straight edge
      const double angle = rng.uniform(0.0, 2 * M_PI);
      darken(v, band(anyPoint(rng), angle, rng.uniform(60.0, 300.0), rng.uniform(1.5, 10.0)), rng.uniform(0.35, 0.75));
      break;
    }
    default:  // wet: darker, edges from sharp to soft
      darken(v, blob(rng), rng.uniform(0.55, 0.85));
      break;
  }
}

void drawCrack(core::Raster<std::uint8_t>& grey, double mean, core::Rng& rng) {
  config::CrackConfig cfg;
  cfg.min_length_m = 1.5, cfg.max_length_m = 7.0;
  cfg.min_width_m = 0.02, cfg.max_width_m = 0.36;  // 1-18 px at the widest
  const deck::Crack local = deck::makeCrack(deck::drawCrackKind(rng), cfg, rng);
  const double angle = rng.uniform(0.0, 2 * M_PI);
  const Vec2 mid(rng.uniform(0.25, 0.75) * kCloseUpMetres, rng.uniform(0.25, 0.75) * kCloseUpMetres);
  deck::Marking m = deck::placed(local, mid - core::direction(angle) * (0.5 * local.length_m), angle).marking;
  // Spalled edges: a lighter rim where the crack's lips have broken off.
  if (rng.bernoulli(0.3)) {
    deck::Marking rim = m;
    const double widen = rng.uniform(1.4, 2.5), tone = std::min(255.0, mean + rng.uniform(15.0, 50.0)), alpha = rng.uniform(0.3, 0.7);
    for (deck::Stroke& s : rim.strokes) {
      for (double& w : s.widths) w *= widen;
      s.tone = tone, s.alpha = alpha;
    }
    deck::paint(grey, rim);
  }
  // The shadowed inside of an open crack, darker than the surface by a varying amount.
  const double tone = std::max(0.0, mean * rng.uniform(0.05, 0.55)), alpha = rng.uniform(0.6, 0.97);
  for (deck::Stroke& s : m.strokes) s.tone = tone, s.alpha = alpha;
  deck::paint(grey, m);
}

}  // namespace

deck::Image makeConcretePatch(bool crack, std::uint64_t seed, std::uint64_t index) {
  core::Rng rng(core::splitmix64(core::splitmix64(seed ^ 0xC0C1E7EULL) ^ (index * 2 + (crack ? 1 : 0))));
  Field v = surface(rng);
  const int distractors = rng.bernoulli(crack ? 0.5 : 0.85) ? 1 + int(rng.index(crack ? 2 : 3)) : 0;
  for (int k = 0; k < distractors; ++k) distractor(v, rng);
  core::Raster<std::uint8_t> grey(kN, kN, kRes);
  double mean = 0.0;
  for (size_t i = 0; i < v.size(); ++i) grey.data[i] = std::uint8_t(std::clamp(v[i], 0.0f, 255.0f)), mean += grey.data[i];
  mean /= double(v.size());
  if (crack) {
    const int cracks = 1 + int(rng.bernoulli(0.25)) + int(rng.bernoulli(0.1));
    for (int k = 0; k < cracks; ++k) drawCrack(grey, mean, rng);
  }
  for (size_t i = 0; i < v.size(); ++i) v[i] = grey.data[i];
  if (rng.bernoulli(0.35)) overlay(v, rng);
  // Light falling off across the patch, vignetting, exposure and contrast of the camera.
  const Vec2 dir = core::direction(rng.uniform(0.0, 2 * M_PI));
  const double slope = rng.uniform(0.0, 0.5) / kN, vignette = rng.uniform(0.0, 0.35);
  const double gain = rng.uniform(0.7, 1.3), contrast = rng.uniform(0.6, 1.4), gamma = rng.uniform(0.75, 1.35);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      const double x = c - kN / 2.0, y = r - kN / 2.0;
      const double light = (1.0 + slope * (x * dir.x() + y * dir.y())) * (1.0 - vignette * (x * x + y * y) / (0.5 * kN * kN));
      const double g = std::clamp((mean + contrast * (at(v, r, c) - mean)) * gain * light, 0.0, 255.0);
      at(v, r, c) = float(255.0 * std::pow(g / 255.0, gamma));
    }
  cv::Mat f(kN, kN, CV_32FC1, v.data());
  cv::GaussianBlur(f, f, cv::Size(0, 0), rng.uniform(0.3, 1.4));
  const double warm = rng.uniform(-0.08, 0.15), green = rng.uniform(-0.03, 0.03);
  const double tint[3] = {1.0 + warm, 1.0 + 0.3 * warm + green, 1.0 - warm};
  const double sigma = rng.uniform(0.5, 6.0);  // sensor noise, grey levels
  deck::Image img(kN, kN, 3);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c) {
      const double g = at(v, r, c), noise = sigma * rng.normal();
      for (int ch = 0; ch < 3; ++ch) img.at(r, c, ch) = std::uint8_t(std::clamp(g * tint[ch] + noise, 0.0, 255.0));
    }
  return img;
}

}  // namespace shm::detect
