#include "detect/canny.hpp"

#include "core/error.hpp"
#include "detect/cv_view.hpp"
#include "detect/measure.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace shm::detect {

namespace {

// Per-component moments and darkness, gathered in one pass over the label image.
struct Moments {
  int area = 0, r0 = 0, c0 = 0, r1 = 0, c1 = 0;  // pixel count, inclusive bounding box
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, dark = 0;
};

double factorProduct(const Candidate& c, const config::CannyConfig& cfg) {
  const double w[4] = {cfg.weight_elongation, cfg.weight_length, cfg.weight_contrast, cfg.weight_continuity};
  const double f[4] = {c.elongation, c.length, c.contrast, c.continuity};
  double logSum = 0.0, wSum = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (w[i] <= 0.0) continue;
    if (f[i] <= 0.0) return 0.0;
    logSum += w[i] * std::log(f[i]);
    wSum += w[i];
  }
  return wSum > 0.0 ? std::exp(logSum / wSum) : 0.0;
}

// Calls fn(row, col) for every pixel of component `label` inside the candidate's box.
template <typename Fn>
void forEachPixel(const cv::Mat& labels, int label, const Candidate& c, Fn&& fn) {
  for (int r = c.row0; r < c.row1; ++r) {
    const int* lab = labels.ptr<int>(r);
    for (int col = c.col0; col < c.col1; ++col)
      if (lab[col] == label) fn(r, col);
  }
}

}  // namespace

std::vector<Candidate> cannyCandidates(const deck::Image& image, const core::Mask* occlusion,
                                       const config::CannyConfig& cfg) {
  // Per-thread scratch images, reused between calls: freshly allocated ones are fresh pages from
  // the kernel, and faulting them in cost several times the image work itself on a 512 x 512 frame.
  thread_local struct {
    cv::Mat smooth, dx, dy, edges, wide, blackhat, rawBlackhat, padded, paddedBlackhat, labels;
  } scratch;
  cv::Mat& smooth = scratch.smooth;
  cv::Mat& dx = scratch.dx;
  cv::Mat& dy = scratch.dy;
  cv::Mat& edges = scratch.edges;
  cv::Mat& blackhat = scratch.blackhat;
  cv::Mat& labels = scratch.labels;
  const cv::Mat grey = greyView(image);
  if (cfg.gaussian_sigma_px > 0.0)
    cv::GaussianBlur(grey, smooth, cv::Size(0, 0), cfg.gaussian_sigma_px, cfg.gaussian_sigma_px, cv::BORDER_REPLICATE);
  else
    grey.copyTo(smooth);
  // Gradients first, then Canny on them: OpenCV's image overload runs a parallel loop whose
  // per-call set-up costs more than the whole edge pass on one 512 x 512 frame.
  cv::Sobel(smooth, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Canny(dx, dy, edges, cfg.low_threshold, cfg.high_threshold, false);
  if (occlusion) {
    if (occlusion->width != image.width || occlusion->height != image.height)
      throw core::Error("detect", "occlusion mask " + std::to_string(occlusion->width) + "x" +
                                      std::to_string(occlusion->height) + " does not match the frame");
    const cv::Mat occ(occlusion->height, occlusion->width, CV_8UC1, const_cast<std::uint8_t*>(occlusion->data.data()));
    if (cv::countNonZero(occ) > 0) {
      // A vehicle's outline edges lie just outside its body: widen the mask by two pixels.
      cv::dilate(occ, scratch.wide, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
      edges.setTo(0, scratch.wide);
    }
  }
  const int bh = std::max(3, cfg.blackhat_px | 1);
  // The surface goes on past the frame's border: padded with its border pixels, a strip of concrete
  // between a paint line and the border stays concrete. Unpadded, morphology ignores what lies
  // outside, and the closing fills such a strip as if it were a dark crack between two bright sides.
  cv::copyMakeBorder(smooth, scratch.padded, bh, bh, bh, bh, cv::BORDER_REPLICATE);
  cv::morphologyEx(scratch.padded, scratch.paddedBlackhat, cv::MORPH_BLACKHAT,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(bh, bh)));
  scratch.rawBlackhat = scratch.paddedBlackhat(cv::Rect(bh, bh, smooth.cols, smooth.rows));
  // Canny's edges lie on a crack's rim, where a crack wider than a few pixels is only half dark: an
  // edge pixel's darkness is the darkest black-hat value within one pixel of it, the crack's own.
  cv::dilate(scratch.rawBlackhat, blackhat, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  // Only the rims of dark structures can belong to a crack: the edges of paint lines, kerbs and
  // shadows' bright sides would otherwise join a crack that touches them into one frame-long
  // component whose contrast and continuity no longer describe the crack.
  cv::compare(blackhat, 0.5 * cfg.reference_contrast, scratch.wide, cv::CMP_LT);
  edges.setTo(0, scratch.wide);
  if (cfg.close_px > 1)
    cv::morphologyEx(edges, edges, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(cfg.close_px, cfg.close_px)));

  // Labels without OpenCV's statistics (whose parallel pass is slow on one core); area, box,
  // moments and darkness come from one pass of our own.
  const int n = cv::connectedComponents(edges, labels, 8, CV_32S);
  std::vector<Moments> mom(n);
  for (int r = 0; r < labels.rows; ++r) {
    const int* lab = labels.ptr<int>(r);
    const std::uint8_t* dark = blackhat.ptr<std::uint8_t>(r);
    for (int c = 0; c < labels.cols; ++c) {
      if (lab[c] == 0) continue;
      Moments& m = mom[lab[c]];
      if (m.area++ == 0) m.r0 = m.r1 = r, m.c0 = m.c1 = c;
      m.r1 = r, m.c0 = std::min(m.c0, c), m.c1 = std::max(m.c1, c);
      m.sx += c, m.sy += r, m.sxx += double(c) * c, m.syy += double(r) * r, m.sxy += double(c) * r, m.dark += dark[c];
    }
  }

  std::vector<Candidate> out;
  const int bins = std::max(1, cfg.continuity_bins);
  std::vector<double> binDark(bins);
  std::vector<int> binCount(bins);
  for (int l = 1; l < n; ++l) {
    const Moments& m = mom[l];
    if (m.area < std::max(1, cfg.min_area_px)) continue;
    Candidate c;
    c.area_px = m.area;
    c.row0 = m.r0, c.col0 = m.c0, c.row1 = m.r1 + 1, c.col1 = m.c1 + 1;
    const double a = c.area_px;
    c.centre_col = m.sx / a, c.centre_row = m.sy / a;
    const double vxx = m.sxx / a - c.centre_col * c.centre_col, vyy = m.syy / a - c.centre_row * c.centre_row;
    const double vxy = m.sxy / a - c.centre_col * c.centre_row;
    const double mean = 0.5 * (vxx + vyy), dev = std::sqrt(0.25 * (vxx - vyy) * (vxx - vyy) + vxy * vxy);
    const double lmax = mean + dev, lmin = std::max(0.0, mean - dev);
    c.angle = 0.5 * std::atan2(2.0 * vxy, vxx - vyy);
    c.elongation = lmax > 0.0 ? 1.0 - std::sqrt(lmin / lmax) : 0.0;

    const double ux = std::cos(c.angle), uy = std::sin(c.angle);
    double tmin = 1e30, tmax = -1e30, nmin = 1e30, nmax = -1e30;
    forEachPixel(labels, l, c, [&](int py, int px) {
      const double x = px - c.centre_col, y = py - c.centre_row;
      const double t = x * ux + y * uy, q = -x * uy + y * ux;
      tmin = std::min(tmin, t), tmax = std::max(tmax, t), nmin = std::min(nmin, q), nmax = std::max(nmax, q);
    });
    c.length_px = tmax - tmin + 1.0, c.width_px = nmax - nmin + 1.0;
    c.length = std::min(1.0, c.length_px / std::max(1.0, cfg.reference_length_px));
    c.contrast = std::min(1.0, m.dark / a / std::max(1e-9, cfg.reference_contrast));

    std::fill(binDark.begin(), binDark.end(), 0.0);
    std::fill(binCount.begin(), binCount.end(), 0);
    forEachPixel(labels, l, c, [&](int py, int px) {
      const double t = (px - c.centre_col) * ux + (py - c.centre_row) * uy;
      const int b = std::min(bins - 1, int((t - tmin) / c.length_px * bins));
      binDark[b] += blackhat.at<std::uint8_t>(py, px);
      ++binCount[b];
    });
    int used = 0, darkBins = 0;
    for (int b = 0; b < bins; ++b) {
      if (binCount[b] == 0) continue;
      ++used;
      darkBins += binDark[b] / binCount[b] >= 0.5 * cfg.reference_contrast;
    }
    c.continuity = used > 0 ? double(darkBins) / used : 0.0;
    // Report the oriented box's centre rather than the centroid, which bends towards a fork.
    const double tm = 0.5 * (tmin + tmax), nm = 0.5 * (nmin + nmax);
    c.centre_col += ux * tm - uy * nm, c.centre_row += uy * tm + ux * nm;
    c.score = factorProduct(c, cfg);
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  return out;
}

namespace {

Detection region(const Candidate& c, const FrameGeometry& where) {
  Detection d;
  const core::Vec2 u(std::cos(c.angle), std::sin(c.angle));
  const core::Vec2 centre = where.toDeck(c.centre_row, c.centre_col);
  d.region = core::OrientedBox{centre, c.length_px * where.m_per_px, c.width_px * where.m_per_px, c.angle};
  d.axis = {centre - u * (0.5 * d.region.length), centre + u * (0.5 * d.region.length)};
  d.confidence = c.score;
  d.area_px = c.area_px;
  d.m_per_px = where.m_per_px;
  return d;
}

}  // namespace

std::vector<Detection> CannyDetector::detect(const deck::Image& frame, const core::Mask* occlusion,
                                             const FrameGeometry& where) const {
  std::vector<Detection> out;
  constexpr int kMargin = 4;  // crop margin, pixels: enough context for a second look
  for (const Candidate& c : cannyCandidates(frame, occlusion, cfg_)) {
    if (c.score < cfg_.score_threshold) break;  // sorted best first
    Detection d = region(c, where);
    const CrackSize size = measureCrack(frame, occlusion, where, d.region);
    d.length_m = size.length_m, d.width_m = size.width_m;
    d.crop = cropImage(frame, c.row0 - kMargin, c.col0 - kMargin, c.row1 + kMargin, c.col1 + kMargin);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Detection> CannyDetector::candidates(const deck::Image& frame, const core::Mask* occlusion,
                                                 const FrameGeometry& where) const {
  std::vector<Detection> out;
  for (const Candidate& c : cannyCandidates(frame, occlusion, cfg_)) out.push_back(region(c, where));
  return out;
}

std::vector<Detection> CannyDetector::doubtful(const deck::Image& frame, const core::Mask* occlusion,
                                               const FrameGeometry& where) const {
  std::vector<Detection> out;
  if (!secondLook()) return out;
  config::CannyConfig faint = cfg_;
  faint.low_threshold *= cfg_.doubt_edge_scale;
  faint.high_threshold *= cfg_.doubt_edge_scale;
  // Over the threshold at the lower edge thresholds is in doubt too: the report pass scored it
  // lower, or found no edge of it at all.
  for (const Candidate& c : cannyCandidates(frame, occlusion, faint))
    if (c.score >= cfg_.score_threshold || inDoubt(c.score, cfg_.score_threshold, cfg_.doubt_band))
      out.push_back(region(c, where));
  return out;
}

Verdict CannyDetector::classify(const deck::Image& image) const {
  const std::vector<Candidate> cands = cannyCandidates(image, nullptr, cfg_);
  const double best = cands.empty() ? 0.0 : cands.front().score;
  return {best >= cfg_.score_threshold, best};
}

}  // namespace shm::detect
