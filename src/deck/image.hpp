#pragma once
// The deck module's own 8-bit image: frames, crack maps and crops. Row-major and tightly packed
// (row stride = width * channels) so detect/ can wrap the buffer in a cv::Mat without copying.
// Row 0 is the deck's y = 0 side: images are not flipped to "north up".

#include <cstdint>
#include <string>
#include <vector>

namespace shm::deck {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;                ///< 1 = grey, 3 = RGB
  std::vector<std::uint8_t> data;  ///< height * width * channels bytes

  Image() = default;
  Image(int w, int h, int ch, std::uint8_t fill = 0)
      : width(w), height(h), channels(ch), data(size_t(w) * h * ch, fill) {}

  std::uint8_t* row(int r) { return data.data() + size_t(r) * width * channels; }
  const std::uint8_t* row(int r) const { return data.data() + size_t(r) * width * channels; }
  std::uint8_t& at(int r, int c, int ch = 0) { return data[(size_t(r) * width + c) * channels + ch]; }
  std::uint8_t at(int r, int c, int ch = 0) const { return data[(size_t(r) * width + c) * channels + ch]; }
};

/// Writes a grey or RGB image as PNG; throws core::Error("deck", ...) naming the path on failure.
void writePng(const std::string& path, const Image& image);

/// Reads a PNG (or any format OpenCV reads) as grey (channels = 1) or RGB (channels = 3).
Image readImage(const std::string& path, int channels);

}  // namespace shm::deck
