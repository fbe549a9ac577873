#include "traffic/net_file.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "traffic/xml_scan.hpp"


namespace shm::traffic {

namespace {

void requireNetRoot(const std::string& text, const std::string& path) {
  XmlScanner scan(text);
  XmlTag tag;
  try {
    if (scan.next(tag) && !tag.closing && tag.name == "net") return;
  } catch (const core::Error&) {
  }
  throw core::Error("net", "'" + path + "' is not a SUMO network");
}

}  // namespace

void checkNetFile(const std::string& path) {
  // The root element follows the XML declaration and netconvert's configuration comment, which
  // lists every option: 1 MB holds them.
  requireNetRoot(core::readInputHead(path, "net", 1u << 20), path);
}

std::vector<NetEdge> readNetEdges(const std::string& path) {
  const std::string text = core::readInputFile(path, "net", core::kMaxNetBytes);
  requireNetRoot(text, path);
  std::vector<NetEdge> edges;
  XmlScanner scan(text);
  XmlTag tag;
  try {
    while (scan.next(tag)) {
      if (tag.closing || tag.name != "edge") continue;
      if (tag.attr("function").value_or("") == "internal") continue;
      NetEdge e;
      e.id = xmlUnescape(tag.attr("id").value_or(""));
      e.type = xmlUnescape(tag.attr("type").value_or(""));
      e.from = xmlUnescape(tag.attr("from").value_or(""));
      e.to = xmlUnescape(tag.attr("to").value_or(""));
      if (!e.id.empty() && e.id[0] != ':') edges.push_back(std::move(e));
    }
  } catch (const core::Error& err) {
    throw core::Error("net", "'" + path + "': " + err.what());
  }
  return edges;
}

}  // namespace shm::traffic
