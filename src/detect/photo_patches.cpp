#include "detect/photo_patches.hpp"

#include "core/error.hpp"
#include "core/progress.hpp"
#include "detect/dataset.hpp"
#include "detect/cv_view.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace shm::detect {

namespace fs = std::filesystem;

namespace {

// Image files of a folder by stem, sorted by name.
std::map<std::string, fs::path> imagesIn(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw core::Error("dataset", "no folder " + dir.string() + " (photos need images/ and masks/)");
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (isImageName(e.path())) out[e.path().stem().string()] = e.path();
  if (out.empty()) throw core::Error("dataset", "no png or jpg images in " + dir.string());
  return out;
}

int count(const cv::Mat& crack, int r0, int c0, int r1, int c1) {
  r0 = std::max(0, r0), c0 = std::max(0, c0), r1 = std::min(crack.rows, r1), c1 = std::min(crack.cols, c1);
  return r1 > r0 && c1 > c0 ? cv::countNonZero(crack(cv::Range(r0, r1), cv::Range(c0, c1))) : 0;
}

}  // namespace

PatchCounts writePhotoPatches(const std::string& dir, const std::string& out, int patch_px, int heldout_stride,
                              double max_image_mb, bool quiet) {
  if (patch_px < 8) throw core::Error("dataset", "--patch must be at least 8 px, got " + std::to_string(patch_px));
  if (heldout_stride < 2) throw core::Error("dataset", "the held-out stride must be at least 2, got " + std::to_string(heldout_stride));
  const auto photos = imagesIn(fs::path(dir) / "images");
  const auto masks = imagesIn(fs::path(dir) / "masks");
  for (const char* part : {"train", "heldout"}) createClassFolders((fs::path(out) / part).string());
  PatchCounts n;
  core::Progress progress("patches", double(photos.size()), quiet);
  const int half = patch_px / 4, margin = patch_px / 8, step = patch_px / 2;
  for (const auto& [stem, path] : photos) {
    const auto m = masks.find(stem);
    if (m == masks.end()) throw core::Error("dataset", "photo " + path.string() + " has no mask " + stem + ".png in " + dir + "/masks");
    const deck::Image photo = loadSample(path.string(), 0, max_image_mb);
    const deck::Image maskImg = loadSample(m->second.string(), 0, max_image_mb);
    if (maskImg.width != photo.width || maskImg.height != photo.height)
      throw core::Error("dataset", "mask " + m->second.string() + " is " + std::to_string(maskImg.width) + "x" +
                                       std::to_string(maskImg.height) + ", its photo " + std::to_string(photo.width) + "x" +
                                       std::to_string(photo.height));
    cv::Mat crack;
    cv::threshold(greyView(maskImg), crack, 127, 255, cv::THRESH_BINARY);
    const cv::Mat grey = greyView(photo);
    const bool held = n.photos++ % heldout_stride == 0;
    for (int r0 = 0; r0 + patch_px <= photo.height; r0 += step)
      for (int c0 = 0; c0 + patch_px <= photo.width; c0 += step) {
        const int centre = count(crack, r0 + half, c0 + half, r0 + patch_px - half, c0 + patch_px - half);
        const int around = count(crack, r0 - margin, c0 - margin, r0 + patch_px + margin, c0 + patch_px + margin);
        const bool positive = centre >= patch_px / 4;
        if (!positive && around > 0) continue;
        int& k = held ? (positive ? n.heldout_positive : n.heldout_negative) : (positive ? n.train_positive : n.train_negative);
        ++k;
        char name[64];
        std::snprintf(name, sizeof name, "_%02d_%02d.png", r0 / step, c0 / step);
        const fs::path file = fs::path(out) / (held ? "heldout" : "train") / (positive ? "Positive" : "Negative") / (stem + name);
        deck::writePng(file.string(), toImage(grey(cv::Rect(c0, r0, patch_px, patch_px)).clone()));
      }
    progress.update(double(n.photos));
  }
  progress.finish();
  return n;
}

}  // namespace shm::detect
