// Fuzz target: the SUMO net-file scan (traffic::checkNetFile, traffic::readNetEdges over the
// XmlScanner), which every run does before SUMO sees the net. Input: the .net.xml text. A net or
// xml error is the expected outcome; anything else is a finding.

#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "traffic/net_file.hpp"
#include "traffic/xml_scan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shm;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto net = fuzz::scratchDir() / "fuzz.net.xml";
  fuzz::writeFile(net, text);
  try {
    traffic::checkNetFile(net.string());
    for (const auto& e : traffic::readNetEdges(net.string())) (void)e.id.size();
  } catch (const core::Error&) {
  }
  // The scanner and the unescaping directly, as the FCD and route readers use them.
  try {
    traffic::XmlScanner scan(text);
    traffic::XmlTag tag;
    while (scan.next(tag))
      for (const auto& [key, value] : tag.attrs) (void)traffic::xmlUnescape(value);
  } catch (const core::Error&) {
  }
  return 0;
}
