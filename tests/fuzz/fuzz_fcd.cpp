// Fuzz target: FCD replay (traffic::FcdReplay with its vType sizes), as shm_cosim replays recorded
// traffic. Input: the FCD file, optionally followed by a NUL and the vType sidecar
// ("<fcd>.vtypes.xml"). The replay is built over a 100 m two-lane deck with no warm-up and then
// stepped to its end. An fcd or xml error is the expected outcome; anything else is a finding.

#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/fcd_replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shm;
  static const core::BridgeGeometry deck = traffic::bridgeGeometry(
      {core::LaneShape{"e_0", "e", {{0, 0}, {100, 0}}, 3.2}, core::LaneShape{"e_1", "e", {{0, 3.2}, {100, 3.2}}, 3.2}},
      0.5);
  const auto [fcd_text, vtypes_text] = fuzz::splitAtNul(data, size);
  const auto fcd = fuzz::scratchDir() / "run.fcd.xml";
  fuzz::writeFile(fcd, fcd_text);
  fuzz::writeFile(traffic::vehicleSizesPath(fcd.string()), vtypes_text);
  try {
    traffic::FcdReplay replay(fcd.string(), deck, 0.0);
    // Bounded: a recording is at most the input's size in steps.
    for (std::size_t i = 0; i <= size; ++i) {
      for (const auto& f : replay.footprints()) (void)f.box.corners();
      replay.advance(replay.stepLength());
    }
  } catch (const core::Error&) {
  }
  return 0;
}
