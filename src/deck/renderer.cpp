#include "deck/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shm::deck {

FrameRenderer::FrameRenderer(const DeckTexture& texture, const Camera& camera, const config::CameraConfig& cfg)
    : texture_(texture),
      camera_(camera),
      blur_px_(cfg.motion_blur_px),
      noise_(cfg.noise_sigma, camera.frame_px),
      noisy_(cfg.noise_sigma > 0.0) {}

void FrameRenderer::render(const core::Vec2& centre, const std::vector<VehicleView>& vehicles, const core::Vec2& motion,
                           core::Rng& rng, Frame& out) const {
  const int n = camera_.frame_px;
  const double g = camera_.gsd_m;
  if (out.image.width != n || out.image.height != n || out.image.channels != 1) out.image = Image(n, n, 1);
  if (out.occlusion.width != n || out.occlusion.height != n) out.occlusion = core::Mask(n, n, g);
  out.occlusion.resolution = g;
  std::fill(out.occlusion.data.begin(), out.occlusion.data.end(), 0);
  out.gsd_m = g;
  out.origin = centre - core::Vec2(0.5 * camera_.footprint_m, 0.5 * camera_.footprint_m);

  // Texture column per frame column, -1 off the texture.
  const double res = texture_.resolution();
  const double step = g / res;
  const double x0 = out.origin.x() / res, y0 = out.origin.y() / res;
  thread_local std::vector<int> cols;
  cols.resize(n);
  for (int c = 0; c < n; ++c) {
    const int tc = int(std::floor(x0 + (c + 0.5) * step));
    cols[c] = tc >= 0 && tc < texture_.width() ? tc : -1;
  }
  const int first = int(std::find_if(cols.begin(), cols.end(), [](int v) { return v >= 0; }) - cols.begin());
  int last = n - 1;
  while (last >= first && cols[last] < 0) --last;
  // Texture columns and rows rise with the frame's, so the frame reads the box of its corners.
  const PixelBox seen{int(std::floor(y0 + 0.5 * step)), first <= last ? cols[first] : 0,
                      int(std::floor(y0 + (n - 0.5) * step)) + 1, first <= last ? cols[last] + 1 : 0};
  const auto& tex = texture_.grey(seen);
  // A run of consecutive texture columns (the texture at the GSD) is copied with memcpy.
  const bool contiguous = first <= last && cols[last] - cols[first] == last - first;
  for (int r = 0; r < n; ++r) {
    std::uint8_t* dst = out.image.row(r);
    const int tr = int(std::floor(y0 + (r + 0.5) * step));
    if (tr < 0 || tr >= tex.height || first > last) {
      std::memset(dst, kOutsideGrey, n);
      continue;
    }
    const std::uint8_t* src = &tex.at(tr, 0);
    std::memset(dst, kOutsideGrey, first);
    if (contiguous)
      std::memcpy(dst + first, src + cols[first], last - first + 1);
    else
      for (int c = first; c <= last; ++c) dst[c] = cols[c] >= 0 ? src[cols[c]] : kOutsideGrey;
    std::memset(dst + last + 1, kOutsideGrey, n - 1 - last);
  }

  drawVehicles(out.image, out.occlusion, vehicles, out.origin, g);
  if (blur_px_ >= 1.0 && motion.norm() > 0.0) motionBlur(out.image, blur_px_, std::abs(motion.x()) >= std::abs(motion.y()));
  if (noisy_) noise_.apply(out.image, rng.next());
}

void FrameRenderer::renderCloseUp(const core::Vec2& origin, int side_px, double gsd_m,
                                  const std::vector<VehicleView>& vehicles, core::Rng& rng, Frame& out) const {
  const int n = std::clamp(side_px, 1, camera_.frame_px);
  out.image = Image(n, n, 1);
  out.occlusion = core::Mask(n, n, gsd_m);
  out.origin = origin;
  out.gsd_m = gsd_m;
  core::Raster<std::uint8_t> grey(n, n, gsd_m);
  texture_.drawPatch(origin, grey);
  std::copy(grey.data.begin(), grey.data.end(), out.image.data.begin());
  drawVehicles(out.image, out.occlusion, vehicles, out.origin, gsd_m);
  if (noisy_) noise_.apply(out.image, rng.next());
}

namespace {

// Sliding mean of k samples centred on each position of `line` (len values, stride 1), edges
// replicated, written to `out`.
void boxLine(const std::uint8_t* line, int len, int k, std::uint8_t* out, std::vector<std::uint8_t>& padded) {
  const int lo = k / 2;
  padded.resize(size_t(len) + k);
  std::fill(padded.begin(), padded.begin() + lo, line[0]);
  std::copy(line, line + len, padded.begin() + lo);
  std::fill(padded.begin() + lo + len, padded.end(), line[len - 1]);
  int sum = 0;
  for (int j = 0; j < k; ++j) sum += padded[j];
  for (int i = 0; i < len; ++i) {
    out[i] = std::uint8_t((sum + k / 2) / k);
    sum += padded[i + k] - padded[i];
  }
}

}  // namespace

void motionBlur(Image& image, double length, bool horizontal) {
  const int k = int(std::lround(length));
  if (k <= 1) return;
  const int w = image.width, h = image.height, ch = image.channels;
  std::vector<std::uint8_t> padded, line, out;
  if (horizontal) {
    line.resize(w), out.resize(w);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < ch; ++c) {
        std::uint8_t* row = image.row(r);
        for (int i = 0; i < w; ++i) line[i] = row[i * ch + c];
        boxLine(line.data(), w, k, out.data(), padded);
        for (int i = 0; i < w; ++i) row[i * ch + c] = out[i];
      }
    return;
  }
  // Along columns: running sums of whole rows, so memory is walked row by row.
  const std::vector<std::uint8_t> src = image.data;
  const size_t n = size_t(w) * ch;
  const int lo = -(k / 2), hi = k - 1 - k / 2;
  auto rowOf = [&](int r) { return src.data() + size_t(std::clamp(r, 0, h - 1)) * n; };
  std::vector<int> sum(n, 0);
  for (int j = lo; j <= hi; ++j) {
    const std::uint8_t* s = rowOf(j);
    for (size_t i = 0; i < n; ++i) sum[i] += s[i];
  }
  for (int r = 0; r < h; ++r) {
    std::uint8_t* dst = image.row(r);
    for (size_t i = 0; i < n; ++i) dst[i] = std::uint8_t((sum[i] + k / 2) / k);
    const std::uint8_t* add = rowOf(r + hi + 1);
    const std::uint8_t* sub = rowOf(r + lo);
    for (size_t i = 0; i < n; ++i) sum[i] += int(add[i]) - int(sub[i]);
  }
}

SensorNoise::SensorNoise(double sigma, int max_row) : max_row_(max_row) {
  // 64 Ki samples: a row's run starts anywhere in it, so 512-px rows rarely meet twice.
  constexpr int kPool = 1 << 16;
  pool_.resize(size_t(kPool) + max_row);
  core::Rng rng(0x5E150A);  // the pool is fixed; frames differ by their run starts
  for (std::int8_t& v : pool_) v = std::int8_t(std::clamp(std::lround(sigma * rng.normal()), -127L, 127L));
}

void SensorNoise::apply(Image& image, std::uint64_t seed) const {
  const int n = image.width * image.channels;
  const std::uint64_t starts = pool_.size() - size_t(max_row_);
  // xorshift needs a non-zero state; a multiplicative scramble keeps every seed distinct.
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL;
  if (s == 0) s = 1;
  for (int r = 0; r < image.height; ++r) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;  // xorshift64
    const std::int8_t* add = pool_.data() + (s % starts);
    std::uint8_t* p = image.row(r);
    for (int c = 0; c < std::min(n, max_row_); ++c) p[c] = std::uint8_t(std::clamp(int(p[c]) + int(add[c]), 0, 255));
  }
}

}  // namespace shm::deck
