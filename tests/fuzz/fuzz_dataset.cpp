// Fuzz target: image folders (detect::listDataset, detect::loadSample), as shm_detect and
// shm_train_cnn read a Positive/Negative set. Input: one image file, placed as Positive/a.png and
// Negative/b.jpg (the loader goes by content, not by name), listed, and loaded at its own size
// (the positive) and resized to a 32 px tile (the negative), under a limits.max_image_mb of 12 MB
// (4 Mpixel RGB, so each input decodes fast; the header check before decoding is what is fuzzed).
// A dataset error is the expected outcome; anything else is a finding.

#include "core/error.hpp"
#include "detect/dataset.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shm;
  namespace fs = std::filesystem;
  const fs::path root = fuzz::scratchDir() / "set";
  static const bool made = fs::create_directories(root / "Positive") && fs::create_directories(root / "Negative");
  (void)made;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::writeFile(root / "Positive" / "a.png", bytes);
  fuzz::writeFile(root / "Negative" / "b.jpg", bytes);
  try {
    for (const auto& s : detect::listDataset(root.string())) {
      try {
        (void)detect::loadSample(s.path, s.crack ? 0 : 32, 12.0);
      } catch (const core::Error&) {
      }
    }
  } catch (const core::Error&) {
  }
  return 0;
}
