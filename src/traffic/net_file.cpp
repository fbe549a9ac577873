#include "traffic/net_file.hpp"

#include "core/error.hpp"
#include "traffic/xml_scan.hpp"

#include <fstream>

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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error("net", "cannot read '" + path + "'");
  // The root element follows the XML declaration and netconvert's configuration comment, which
  // lists every option: read until the first element or 1 MB, whichever comes first.
  std::string head;
  char buf[65536];
  while (head.size() < (1u << 20) && in.read(buf, sizeof buf).gcount() > 0) {
    head.append(buf, size_t(in.gcount()));
    XmlScanner scan(head);
    XmlTag tag;
    try {
      if (scan.next(tag)) break;
    } catch (const core::Error&) {
      // A tag or comment cut by the buffer end: read more.
    }
  }
  requireNetRoot(head, path);
}

std::vector<NetEdge> readNetEdges(const std::string& path) {
  const std::string text = readTextFile(path, "net");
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
