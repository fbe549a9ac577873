#pragma once
// A SUMO net's <location> element: how its metres relate to the Earth. SUMO stores a projected net
// shifted so that it starts near (0, 0): net = projected + netOffset. projParameter is the PROJ
// definition of the projection (netconvert writes UTM for OpenStreetMap imports), or "!" for a
// net that has none (hand-made nets such as the shipped bridges).

#include "core/geometry.hpp"

#include <string>

namespace shm::traffic {

struct NetLocation {
  core::Vec2 net_offset_m = core::Vec2::Zero();  ///< m, added to projected coordinates to give net ones
  std::string proj_parameter = "!";               ///< PROJ definition, "!" = no projection

  bool projected() const { return !proj_parameter.empty() && proj_parameter != "!"; }
};

/// The <location> of the net file at `path`; a net without the element has no projection. Throws
/// core::Error("net", ...) naming the file for an unreadable file, a non-net or a malformed netOffset.
NetLocation readNetLocation(const std::string& path);

/// The same from the text of a net file; `origin` names it in messages.
NetLocation parseNetLocation(const std::string& text, const std::string& origin);

}  // namespace shm::traffic
