#include "deck/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shm::deck {

FrameRenderer::FrameRenderer(const DeckTexture& texture, const Camera& camera, const config::CameraConfig& cfg)
    : texture_(texture), camera_(camera), noise_sigma_(cfg.noise_sigma), blur_px_(cfg.motion_blur_px) {}

void FrameRenderer::render(const core::Vec2& centre, const std::vector<VehicleView>& vehicles, const core::Vec2& motion,
                           core::Rng& rng, Frame& out) const {
  const int n = camera_.frame_px;
  const double g = camera_.gsd_m;
  const auto& tex = texture_.grey;
  if (out.image.width != n || out.image.height != n || out.image.channels != 1) out.image = Image(n, n, 1);
  if (out.occlusion.width != n || out.occlusion.height != n) out.occlusion = core::Mask(n, n, g);
  out.occlusion.resolution = g;
  std::fill(out.occlusion.data.begin(), out.occlusion.data.end(), 0);
  out.gsd_m = g;
  out.origin = centre - core::Vec2(0.5 * camera_.footprint_m, 0.5 * camera_.footprint_m);

  // Texture column per frame column, -1 off the texture.
  const double step = g / tex.resolution;
  const double x0 = out.origin.x() / tex.resolution, y0 = out.origin.y() / tex.resolution;
  thread_local std::vector<int> cols;
  cols.resize(n);
  for (int c = 0; c < n; ++c) {
    const int tc = int(std::floor(x0 + (c + 0.5) * step));
    cols[c] = tc >= 0 && tc < tex.width ? tc : -1;
  }
  const int first = int(std::find_if(cols.begin(), cols.end(), [](int v) { return v >= 0; }) - cols.begin());
  int last = n - 1;
  while (last >= first && cols[last] < 0) --last;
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
  if (noise_sigma_ > 0.0) addSensorNoise(out.image, noise_sigma_, rng.next());
}

void motionBlur(Image& image, double length, bool horizontal) {
  const int k = std::max(1, int(std::lround(length)));
  if (k <= 1) return;
  const int w = image.width, h = image.height, ch = image.channels;
  const int lines = horizontal ? h : w, len = horizontal ? w : h;
  const size_t stride = horizontal ? size_t(ch) : size_t(w) * ch;
  std::vector<std::uint8_t> line(len);
  for (int l = 0; l < lines; ++l)
    for (int c = 0; c < ch; ++c) {
      std::uint8_t* base = horizontal ? image.row(l) + c : image.data.data() + size_t(l) * ch + c;
      for (int i = 0; i < len; ++i) line[i] = base[i * stride];
      // Running sum over a window of k pixels centred on i, clamped at the borders.
      const int lo = -(k / 2), hi = k - 1 - k / 2;
      int sum = 0;
      for (int j = lo; j <= hi; ++j) sum += line[std::clamp(j, 0, len - 1)];
      for (int i = 0; i < len; ++i) {
        base[i * stride] = std::uint8_t((sum + k / 2) / k);
        sum += line[std::clamp(i + hi + 1, 0, len - 1)] - line[std::clamp(i + lo, 0, len - 1)];
      }
    }
}

void addSensorNoise(Image& image, double sigma, std::uint64_t seed) {
  // Sum of four uniform bytes: mean 510, sd sqrt(4 (256^2 - 1) / 12) = 147.8.
  const int scale = int(std::lround(sigma / 147.8 * 65536.0));
  std::uint64_t s = seed | 1;
  std::uint8_t* p = image.data.data();
  const size_t n = image.data.size();
  for (size_t i = 0; i < n; i += 2) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;  // xorshift64: two pixels per draw
    const int a = int(s & 0xFF) + int((s >> 8) & 0xFF) + int((s >> 16) & 0xFF) + int((s >> 24) & 0xFF) - 510;
    const int b = int((s >> 32) & 0xFF) + int((s >> 40) & 0xFF) + int((s >> 48) & 0xFF) + int((s >> 56) & 0xFF) - 510;
    p[i] = std::uint8_t(std::clamp(int(p[i]) + ((a * scale + 32768) >> 16), 0, 255));
    if (i + 1 < n) p[i + 1] = std::uint8_t(std::clamp(int(p[i + 1]) + ((b * scale + 32768) >> 16), 0, 255));
  }
}

}  // namespace shm::deck
