#pragma once
// How the SUMO source calls its client: SUMO's exceptions become one-line core::Errors naming the
// client ("libsumo" / "TraCI") and what was being done.

#include "core/error.hpp"

#include <exception>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

/// Options that keep SUMO's console quiet; real errors still come back as exceptions.
const std::vector<std::string>& quietOptions();

/// The first line of a SUMO error message without libsumo's "Process Error" / "Error: " prefix.
std::string firstLine(const std::string& message);

/// core::Error naming traffic.port if `port` (> 0; 0 is picked free) cannot be bound: TraCI would
/// otherwise talk to whatever listens there, or wait for a SUMO that could not open it.
void checkPortFree(int port);

/// Runs `fn`, turning SUMO's exceptions into core::Error("traffic", "<what>: <SUMO's first line>").
template <class Fn>
auto sumoCall(const std::string& what, Fn&& fn) {
  try {
    return fn();
  } catch (const core::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw core::Error("traffic", what + ": " + firstLine(e.what()));
  }
}

}  // namespace shm::traffic::sumo
