#include "detect/measure.hpp"

#include "detect/cv_view.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace shm::detect {

namespace {

constexpr double kMinContrast = 16.0;  // grey levels between surface and core for a dark core to exist
constexpr double kSlicePx = 4.0;       // slice length along the crack, px: widths in steps of 1/4 px
constexpr double kWidestShare = 0.2;   // the crack's width: the mean of its widest fifth of slices

double quantile(std::vector<double> v, double q) {
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

}  // namespace

CrackSize measureCrack(const deck::Image& frame, const core::Mask* occlusion, const FrameGeometry& where,
                       const core::OrientedBox& region) {
  const CrackSize fallback{region.length, region.width};
  const cv::Mat grey = greyView(frame);
  const double px = where.m_per_px;
  // The box in pixels, grown across so that the surface beside a wide crack is in it.
  const double margin = std::max(3.0, 0.5 * region.width / px);
  double cmin = 1e30, cmax = -1e30, rmin = 1e30, rmax = -1e30;
  for (const core::Vec2& p : region.corners()) {
    const double c = (p.x() - where.origin.x()) / px - 0.5, r = (p.y() - where.origin.y()) / px - 0.5;
    cmin = std::min(cmin, c), cmax = std::max(cmax, c), rmin = std::min(rmin, r), rmax = std::max(rmax, r);
  }
  const int c0 = std::max(0, int(std::floor(cmin - margin))), c1 = std::min(grey.cols - 1, int(std::ceil(cmax + margin)));
  const int r0 = std::max(0, int(std::floor(rmin - margin))), r1 = std::min(grey.rows - 1, int(std::ceil(rmax + margin)));
  if (c1 < c0 || r1 < r0) return fallback;
  const auto hidden = [&](int r, int c) {
    return occlusion && occlusion->data[size_t(r) * size_t(occlusion->width) + size_t(c)] != 0;
  };
  std::vector<double> values;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if (!hidden(r, c)) values.push_back(grey.at<std::uint8_t>(r, c));
  if (values.size() < 9) return fallback;
  const double surface = quantile(values, 0.5), core = quantile(values, 0.02);
  if (surface - core < kMinContrast) return fallback;
  const double threshold = 0.5 * (surface + core);

  // Dark pixels inside the region (a pixel of slack), and their principal axis: the margin is for
  // the surface only, so that a shadow or the deck's edge beside the crack is not measured.
  const core::Vec2 u = core::direction(region.heading);
  const double halfL = 0.5 * region.length / px + 1.0, halfW = 0.5 * region.width / px + 1.0;
  const core::Vec2 centre((region.center.x() - where.origin.x()) / px - 0.5, (region.center.y() - where.origin.y()) / px - 0.5);
  std::vector<std::pair<double, double>> dark;  // (col, row)
  double sx = 0, sy = 0;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const core::Vec2 d = core::Vec2(c, r) - centre;
      if (std::abs(d.dot(u)) > halfL || std::abs(d.x() * u.y() - d.y() * u.x()) > halfW) continue;
      if (!hidden(r, c) && grey.at<std::uint8_t>(r, c) < threshold) dark.emplace_back(c, r), sx += c, sy += r;
    }
  if (dark.size() < 3) return fallback;
  const double n = double(dark.size()), mx = sx / n, my = sy / n;
  double vxx = 0, vyy = 0, vxy = 0;
  for (const auto& [x, y] : dark) vxx += (x - mx) * (x - mx), vyy += (y - my) * (y - my), vxy += (x - mx) * (y - my);
  const double angle = 0.5 * std::atan2(2.0 * vxy, vxx - vyy);
  const double ux = std::cos(angle), uy = std::sin(angle);
  double tmin = 1e30, tmax = -1e30;
  for (const auto& [x, y] : dark) {
    const double t = (x - mx) * ux + (y - my) * uy;
    tmin = std::min(tmin, t), tmax = std::max(tmax, t);
  }
  const double length_px = tmax - tmin + 1.0;
  // Per slice the positions across the axis; a slice's width is its widest cluster of dark pixels
  // (gaps over 1.5 px split clusters), so a fork's branch running beside the stem is not added to it.
  std::vector<std::vector<double>> across(size_t(std::ceil(length_px / kSlicePx)));
  for (const auto& [x, y] : dark) {
    const double t = (x - mx) * ux + (y - my) * uy, q = -(x - mx) * uy + (y - my) * ux;
    across[std::min(across.size() - 1, size_t((t - tmin) / kSlicePx))].push_back(q);
  }
  std::vector<double> widths;
  for (std::vector<double>& qs : across) {
    if (qs.empty()) continue;
    std::sort(qs.begin(), qs.end());
    size_t best = 1, run = 1;
    for (size_t i = 1; i < qs.size(); ++i) {
      run = qs[i] - qs[i - 1] > 1.5 ? 1 : run + 1;
      best = std::max(best, run);
    }
    widths.push_back(double(best) / kSlicePx);
  }
  std::sort(widths.begin(), widths.end(), std::greater<>());
  const size_t k = std::max<size_t>(1, size_t(std::ceil(kWidestShare * double(widths.size()))));
  double sum = 0;
  for (size_t i = 0; i < k; ++i) sum += widths[i];
  return {length_px * px, sum / double(k) * px};
}

}  // namespace shm::detect
