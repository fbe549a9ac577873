#include "traffic/net_location.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "traffic/net_file.hpp"
#include "traffic/xml_scan.hpp"

namespace shm::traffic {

namespace {

// "x,y" of netOffset; the message names the net, the line and the value.
core::Vec2 parseOffset(const std::string& text, const std::string& origin, size_t line) {
  const size_t comma = text.find(',');
  try {
    if (comma != std::string::npos)
      return {parseNumber(std::string_view(text).substr(0, comma), "x", "net"),
              parseNumber(std::string_view(text).substr(comma + 1), "y", "net")};
  } catch (const core::Error&) {
  }
  throw core::Error("net", "'" + origin + "' line " + std::to_string(line) + ": netOffset '" + text +
                               "' is not two numbers 'x,y'");
}

}  // namespace

NetLocation parseNetLocation(const std::string& text, const std::string& origin) {
  XmlScanner scan(text);
  XmlTag tag;
  NetLocation loc;
  try {
    if (!scan.next(tag) || tag.closing || tag.name != "net") throw core::Error("net", "'" + origin + "' is not a SUMO network");
    // netconvert writes <location> first inside <net>; an edge before it means there is none.
    while (scan.next(tag)) {
      if (tag.closing || tag.name == "edge") break;
      if (tag.name != "location") continue;
      loc.proj_parameter = xmlUnescape(tag.attr("projParameter").value_or("!"));
      loc.net_offset_m = parseOffset(xmlUnescape(tag.attr("netOffset").value_or("0,0")), origin, scan.line());
      break;
    }
  } catch (const core::Error& e) {
    if (e.where() != "xml") throw;
    throw core::Error("net", "'" + origin + "': " + e.what());
  }
  return loc;
}

NetLocation readNetLocation(const std::string& path) {
  checkNetFile(path);
  return parseNetLocation(core::readInputFile(path, "net", core::kMaxNetBytes), path);
}

}  // namespace shm::traffic
