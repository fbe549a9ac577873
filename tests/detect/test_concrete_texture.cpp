#include "detect/concrete_texture.hpp"
#include "detect/dataset.hpp"
#include "detect/synthetic.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace shm;
namespace fs = std::filesystem;

namespace {

double mean(const deck::Image& img) {
  double s = 0.0;
  for (std::uint8_t v : img.data) s += v;
  return s / double(img.data.size());
}

// Pixels (of the green channel) at least 45 grey levels below the patch's median: an open crack's shadow.
int darkPixels(const deck::Image& img) {
  std::vector<std::uint8_t> g;
  for (size_t k = 1; k < img.data.size(); k += 3) g.push_back(img.data[k]);
  std::vector<std::uint8_t> sorted = g;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  const int median = sorted[sorted.size() / 2];
  return int(std::count_if(g.begin(), g.end(), [&](std::uint8_t v) { return v + 45 < median; }));
}

}  // namespace

TEST_CASE("concrete patches are deterministic per seed and differ between seeds, indices and classes", "[detect]") {
  const deck::Image a = detect::makeConcretePatch(true, 5, 3), b = detect::makeConcretePatch(true, 5, 3);
  CHECK(a.width == detect::kCloseUpPx);
  CHECK(a.height == detect::kCloseUpPx);
  CHECK(a.channels == 3);
  CHECK(a.data == b.data);
  CHECK(a.data != detect::makeConcretePatch(true, 6, 3).data);
  CHECK(a.data != detect::makeConcretePatch(false, 5, 3).data);
  CHECK(a.data != detect::makeConcretePatch(true, 5, 4).data);
  CHECK(a.data != detect::makeCloseUp(true, 5, 3).data);
}

TEST_CASE("concrete patches vary widely in tone, and positives show a crack's dark pixels more often", "[detect]") {
  double lo = 255.0, hi = 0.0;
  int darkerPos = 0, darkerNeg = 0;
  long darkPos = 0, darkNeg = 0;
  for (std::uint64_t i = 0; i < 40; ++i) {
    const deck::Image pos = detect::makeConcretePatch(true, 1, i), neg = detect::makeConcretePatch(false, 1, i);
    lo = std::min({lo, mean(pos), mean(neg)}), hi = std::max({hi, mean(pos), mean(neg)});
    const int p = darkPixels(pos), n = darkPixels(neg);
    darkerPos += p > 150, darkerNeg += n > 150, darkPos += p, darkNeg += n;
  }
  INFO("mean tone " << lo << " - " << hi << ", dark patches " << darkerPos << " positive, " << darkerNeg << " negative; dark pixels "
                    << darkPos << " and " << darkNeg);
  CHECK(hi - lo > 80.0);  // domain randomisation: dim and bright surfaces alike
  CHECK(darkerPos >= 28); // most positives carry an open crack far darker than the surface
  CHECK(darkerNeg >= 5);  // and negatives dark distractors (joints, oil, shadows), so darkness alone is no crack
  CHECK(darkerNeg < darkerPos);
}

TEST_CASE("a concrete set is written in the public layout and reads back", "[detect]") {
  const fs::path dir = fs::temp_directory_path() / "shm_detect_concrete_test";
  fs::remove_all(dir);
  detect::writeSyntheticDataset(dir.string(), 5, 9, true, detect::makeConcretePatch);
  const auto samples = detect::listDataset(dir.string());
  REQUIRE(samples.size() == 5);
  CHECK(std::count_if(samples.begin(), samples.end(), [](const auto& s) { return s.crack; }) == 3);
  CHECK(detect::loadSample((dir / "Negative" / "00002.png").string()).data == detect::makeConcretePatch(false, 9, 1).data);
  fs::remove_all(dir);
}

TEST_CASE("value noise stays within its amplitude and is smooth across a cell", "[detect]") {
  core::Rng rng(4);
  std::vector<float> v(64 * 64, 0.0f);
  detect::addValueNoise(v, 64, 16.0, 10.0, rng);
  CHECK(*std::max_element(v.begin(), v.end()) <= 10.0f);
  CHECK(*std::min_element(v.begin(), v.end()) >= -10.0f);
  CHECK(*std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end()) > 2.0f);
  double step = 0.0;  // neighbours differ by far less than the amplitude
  for (int r = 0; r < 64; ++r)
    for (int c = 1; c < 64; ++c) step = std::max(step, double(std::abs(v[size_t(r) * 64 + c] - v[size_t(r) * 64 + c - 1])));
  CHECK(step < 3.0);
}
