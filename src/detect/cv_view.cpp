#include "detect/cv_view.hpp"

#include "core/error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace shm::detect {

cv::Mat matView(const deck::Image& image) {
  if ((image.channels != 1 && image.channels != 3) || image.width <= 0 || image.height <= 0 ||
      image.data.size() != size_t(image.width) * image.height * image.channels)
    throw core::Error("detect", "image of " + std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
                                    std::to_string(image.channels) + " is not a grey or RGB image");
  return cv::Mat(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
                 const_cast<std::uint8_t*>(image.data.data()));
}

cv::Mat greyView(const deck::Image& image) {
  const cv::Mat m = matView(image);
  if (image.channels == 1) return m;
  cv::Mat grey;
  cv::cvtColor(m, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

deck::Image toImage(const cv::Mat& m) {
  deck::Image img(m.cols, m.rows, m.channels());
  for (int r = 0; r < m.rows; ++r) std::copy(m.ptr<std::uint8_t>(r), m.ptr<std::uint8_t>(r) + size_t(m.cols) * m.channels(), img.row(r));
  return img;
}

}  // namespace shm::detect
