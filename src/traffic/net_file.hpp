#pragma once
// What the tool reads from a SUMO .net.xml itself, before and besides libsumo: whether the file
// is a network at all (checked before SUMO sees it, since SUMO's own failure on a wrong file is
// a screenful of noise), and edge attributes libsumo 1.15 does not expose (type, junctions).

#include <string>
#include <vector>

namespace shm::traffic {

/// A normal (non-internal) edge as declared in the net file.
struct NetEdge {
  std::string id;
  std::string type;  ///< edge type id, "" when untyped
  std::string from;  ///< junction ids
  std::string to;
};

/// Checks that `path` is a readable SUMO network: throws core::Error("net", "cannot read '<path>': <why>")
/// (missing, not a regular file: core/input_file.hpp) or core::Error("net", "'<path>' is not a SUMO
/// network") (root element other than <net>).
void checkNetFile(const std::string& path);

/// The normal edges of a SUMO network file (at most core::kMaxNetBytes), in file order; checks the
/// file as checkNetFile does.
std::vector<NetEdge> readNetEdges(const std::string& path);

}  // namespace shm::traffic
