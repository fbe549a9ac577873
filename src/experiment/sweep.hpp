#pragma once
// Sweeps: each command-line list becomes an axis; a run is one cell of their product.

#include "config/settings.hpp"

#include <string>
#include <vector>

namespace shm::experiment {

/// One swept setting: its config key, the flag it came from and the values to try.
struct Axis {
  std::string key;    ///< config key path, e.g. "traffic.density"
  std::string flag;   ///< e.g. "--density"
  std::vector<std::string> values;
};

/// A cell of the sweep: one value per axis, as config overrides in axis order.
using Cell = std::vector<config::Override>;

/// Every combination of the axes' values, the first axis varying slowest. No axes: one empty cell.
std::vector<Cell> expand(const std::vector<Axis>& axes);

/// Splits "a,b,c" into its non-empty items, trimmed of spaces.
std::vector<std::string> splitList(const std::string& text);

}  // namespace shm::experiment
