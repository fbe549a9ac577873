#include "detect/measure.hpp"

#include "detect/cv_view.hpp"

#include <opencv2/imgproc.hpp>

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

// The principal axis of a set of pixels: their mean, the unit direction of their largest spread,
// and their extents along it (t) and across it (q), pixels from the mean.
struct Axis {
  double mx = 0, my = 0, ux = 1, uy = 0, tmin = 1e30, tmax = -1e30, qmin = 1e30, qmax = -1e30;
};

Axis axisOf(const std::vector<cv::Point>& px) {
  Axis a;
  for (const cv::Point& p : px) a.mx += p.x, a.my += p.y;
  a.mx /= double(px.size()), a.my /= double(px.size());
  double vxx = 0, vyy = 0, vxy = 0;
  for (const cv::Point& p : px)
    vxx += (p.x - a.mx) * (p.x - a.mx), vyy += (p.y - a.my) * (p.y - a.my), vxy += (p.x - a.mx) * (p.y - a.my);
  const double angle = 0.5 * std::atan2(2.0 * vxy, vxx - vyy);
  a.ux = std::cos(angle), a.uy = std::sin(angle);
  for (const cv::Point& p : px) {
    const double t = (p.x - a.mx) * a.ux + (p.y - a.my) * a.uy, q = -(p.x - a.mx) * a.uy + (p.y - a.my) * a.ux;
    a.tmin = std::min(a.tmin, t), a.tmax = std::max(a.tmax, t), a.qmin = std::min(a.qmin, q), a.qmax = std::max(a.qmax, q);
  }
  return a;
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
  std::vector<cv::Point> dark;  // (col, row)
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const core::Vec2 d = core::Vec2(c, r) - centre;
      if (std::abs(d.dot(u)) > halfL || std::abs(d.x() * u.y() - d.y() * u.x()) > halfW) continue;
      if (!hidden(r, c) && grey.at<std::uint8_t>(r, c) < threshold) dark.emplace_back(c, r);
    }
  if (dark.size() < 3) return fallback;
  const Axis axis = axisOf(dark);
  const double mx = axis.mx, my = axis.my, ux = axis.ux, uy = axis.uy, tmin = axis.tmin;
  const double length_px = axis.tmax - tmin + 1.0;
  // Per slice the positions across the axis; a slice's width is its widest cluster of dark pixels
  // (gaps over 1.5 px split clusters), so a fork's branch running beside the stem is not added to it.
  std::vector<std::vector<double>> across(size_t(std::ceil(length_px / kSlicePx)));
  for (const cv::Point& p : dark) {
    const double t = (p.x - mx) * ux + (p.y - my) * uy, q = -(p.x - mx) * uy + (p.y - my) * ux;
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

std::vector<core::OrientedBox> crackPieces(const deck::Image& frame, const core::Mask* occlusion, const FrameGeometry& where,
                                           const std::vector<deck::PixelBox>& area, double join_m) {
  const cv::Mat grey = greyView(frame);
  const double px = where.m_per_px;
  int r0 = grey.rows, c0 = grey.cols, r1 = 0, c1 = 0;
  for (const deck::PixelBox& b : area)
    r0 = std::min(r0, std::max(0, b.row0)), c0 = std::min(c0, std::max(0, b.col0)),
    r1 = std::max(r1, std::min(grey.rows, b.row1)), c1 = std::max(c1, std::min(grey.cols, b.col1));
  if (r1 <= r0 || c1 <= c0) return {};
  // The black-hat of the smoothed frame over the area's bounds grown by its window, so the
  // area's border sees the surface beyond it.
  const int window = 2 * int(std::ceil(0.5 * kLineWindowM / px)) + 1;
  const int g0 = std::max(0, r0 - window), h0 = std::max(0, c0 - window);
  const int g1 = std::min(grey.rows, r1 + window), h1 = std::min(grey.cols, c1 + window);
  cv::Mat smooth, hat;
  cv::GaussianBlur(grey(cv::Range(g0, g1), cv::Range(h0, h1)), smooth, cv::Size(0, 0), kSmoothPx);
  // Lane paint clipped to the surface: else the concrete between a line and the deck's edge, or
  // between two lines, would be a dark gap in the black-hat.
  int histogram[256] = {0}, seen = 0;
  for (int r = 0; r < smooth.rows; ++r)
    for (int c = 0; c < smooth.cols; ++c) ++histogram[smooth.at<std::uint8_t>(r, c)], ++seen;
  int median = 0;
  for (int acc = 0; median < 255 && (acc += histogram[median]) < seen / 2;) ++median;
  smooth = cv::min(smooth, cv::Scalar(median));
  cv::morphologyEx(smooth, hat, cv::MORPH_BLACKHAT, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(window, window)));
  cv::Mat mask = cv::Mat::zeros(r1 - r0, c1 - c0, CV_8U);
  for (const deck::PixelBox& b : area)
    for (int r = std::max(b.row0, r0); r < std::min(b.row1, r1); ++r)
      for (int c = std::max(b.col0, c0); c < std::min(b.col1, c1); ++c) {
        const bool hidden = occlusion && occlusion->data[size_t(r) * size_t(occlusion->width) + size_t(c)] != 0;
        if (!hidden && hat.at<std::uint8_t>(r - g0, c - h0) >= kPieceContrast) mask.at<std::uint8_t>(r - r0, c - c0) = 255;
      }

  const auto pixelsOf = [](const cv::Mat& labels, int count) {
    std::vector<std::vector<cv::Point>> out(static_cast<size_t>(count));
    for (int r = 0; r < labels.rows; ++r)
      for (int c = 0; c < labels.cols; ++c)
        if (const int l = labels.at<int>(r, c); l > 0) out[size_t(l)].emplace_back(c, r);
    return out;
  };

  // Thin pieces only: a crack, not a stain or a vehicle's shadow.
  cv::Mat labels;
  const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  cv::Mat kept = cv::Mat::zeros(mask.size(), CV_8U);
  const std::vector<std::vector<cv::Point>> pieces = pixelsOf(labels, n);
  for (int l = 1; l < n; ++l) {
    const std::vector<cv::Point>& p = pieces[size_t(l)];
    const Axis a = axisOf(p);
    const double length = a.tmax - a.tmin + 1.0, width = double(p.size()) / length;
    if (width > kMaxPieceWidthM / px || length < kMinElongation * width) continue;
    for (const cv::Point& q : p) kept.at<std::uint8_t>(q) = 255;
  }
  // Pieces closer than join_m are one crack: each grown by half of it, then connected.
  const int grow = std::max(0, int(std::ceil(0.5 * join_m / px)));
  cv::Mat joined;
  cv::dilate(kept, joined, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * grow + 1, 2 * grow + 1)));
  const int m = cv::connectedComponents(joined, labels, 8, CV_32S);
  labels.setTo(0, kept == 0);
  std::vector<core::OrientedBox> out;
  for (const std::vector<cv::Point>& p : pixelsOf(labels, m)) {
    if (p.empty()) continue;
    const Axis a = axisOf(p);
    if ((a.tmax - a.tmin + 1.0) * px < kMinPieceM) continue;
    int peak = 0;
    for (const cv::Point& q : p) peak = std::max(peak, int(hat.at<std::uint8_t>(q.y + r0 - g0, q.x + c0 - h0)));
    if (peak < kPeakContrast) continue;
    const double t = 0.5 * (a.tmin + a.tmax), q = 0.5 * (a.qmin + a.qmax);
    const double col = c0 + a.mx + t * a.ux - q * a.uy, row = r0 + a.my + t * a.uy + q * a.ux;
    // A pixel of margin each side: the box holds the pixels' whole squares.
    out.push_back({where.toDeck(row, col), (a.tmax - a.tmin + 2.0) * px, (a.qmax - a.qmin + 2.0) * px,
                   std::atan2(a.uy, a.ux)});
  }
  std::sort(out.begin(), out.end(), [](const core::OrientedBox& x, const core::OrientedBox& y) { return x.length > y.length; });
  return out;
}

}  // namespace shm::detect
