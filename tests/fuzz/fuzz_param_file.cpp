// Fuzz target: SHMNN parameter files (nn::loadModel), as shm_cosim --model and shm_train --resume
// read them. Each input is loaded twice: as it is, and with its checksum recomputed, since the
// checksum would otherwise stop nearly every mutation before the architecture and payload checks.
// Receivers: one float MLP (a shipped-model shape) and a double actor/critic pair with Adam state
// and caller bytes (a checkpoint). A model error is the expected outcome; anything else is a finding.

#include "core/error.hpp"
#include "core/rng.hpp"
#include "nn/models.hpp"
#include "nn/param_file.hpp"
#include "fuzz_util.hpp"

#include <cstring>

namespace {

using namespace shm;

void loadAll(const std::string& path) {
  static core::Rng rng(1);
  static nn::Sequential<float> model = nn::makeMlp<float>(3, {4}, 2, 1.0, rng);
  static nn::Sequential<double> actor = nn::makeMlp<double>(3, {4}, 2, 0.01, rng);
  static nn::Sequential<double> critic = nn::makeMlp<double>(3, {4}, 1, 1.0, rng);
  try {
    nn::loadModel<float>(path, {&model});
  } catch (const core::Error&) {
  }
  try {
    nn::AdamState<double> adam;
    std::string extra;
    nn::loadModel<double>(path, {&actor, &critic}, &adam, &extra);
  } catch (const core::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const auto path = fuzz::scratchDir() / "fuzz.shmnn";
  fuzz::writeFile(path, bytes);
  loadAll(path.string());
  constexpr std::size_t kMagic = 5, kSum = 8;
  if (bytes.size() >= kMagic + kSum) {
    const std::uint64_t sum = nn::fnv1a(bytes.data() + kMagic, bytes.size() - kMagic - kSum);
    std::memcpy(bytes.data() + bytes.size() - kSum, &sum, kSum);
    fuzz::writeFile(path, bytes);
    loadAll(path.string());
  }
  return 0;
}
