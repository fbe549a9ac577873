#pragma once
// Bridges between deck::Image and cv::Mat, for the detect module's own sources only (OpenCV
// stays out of the public headers).

#include "deck/image.hpp"

#include <opencv2/core.hpp>

namespace shm::detect {

/// A cv::Mat header over the image's bytes (CV_8UC1 or CV_8UC3, RGB order), no copy.
cv::Mat matView(const deck::Image& image);

/// The image as one grey channel: a view when it is grey already, else an RGB -> grey conversion.
cv::Mat greyView(const deck::Image& image);

/// A deck::Image copy of an 8-bit 1- or 3-channel Mat (RGB order assumed for 3 channels).
deck::Image toImage(const cv::Mat& m);

}  // namespace shm::detect
