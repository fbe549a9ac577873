#pragma once
// The paper's claims (Sec. VI: detectors, rewards, PPO against random flight, Alg. 1's pause, skip
// and revisit) and this tool's own targets, each checked against the sweeps' summary cells: what
// was measured, a verdict and why. results/README.md prints them as they come; nothing is judged
// anywhere else.

#include "experiment/report.hpp"

#include <string>
#include <vector>

namespace shm::experiment {

struct Claim {
  std::string claim;     ///< the claim as the paper (or this tool's target) states it
  std::string measured;  ///< the figures it was checked against
  std::string verdict;   ///< "holds", "does not hold", or a qualified "in part" / "in kind ..." / "mostly ..."
  std::string why;       ///< what in the model makes the figure what it is
};

/// The claims on the detectors and the policies, from the Tables IV/V, density and random cells.
std::vector<Claim> tableClaims(const ReportCells& cells);

/// Alg. 1's claims and the congestion target, from the congestion sweeps' cells; none without any.
std::vector<Claim> congestionClaims(const CongestionCells& cells);

/// [{"claim", "measured", "verdict", "why"}, ...]
nlohmann::json toJson(const std::vector<Claim>& claims);

}  // namespace shm::experiment
