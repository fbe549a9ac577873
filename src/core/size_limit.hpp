#pragma once
// Guards for sizes derived from settings. A grid, raster or image whose element count is an
// extent divided by a user's step can outgrow memory by orders of magnitude (0.01 m cells on the
// 800 x 600 m deck are 4.8e9 cells), so each count is worked out in double, where it cannot
// overflow, and checked against its limit (config `limits:`) before anything is allocated.

#include <string>

namespace shm::core {

/// Elements along `extent` at `step` (both > 0): ceil(extent / step - slack), at least 1. In
/// double, so a tiny step gives a huge count rather than an integer overflow.
double countAlong(double extent, double step, double slack);

/// A size to check: a cols x rows array of `bytes_per_element` bytes (0 = count elements, not
/// bytes), what it is, the settings that produced it, and the limit it must stay within.
struct SizeCheck {
  std::string where;              ///< error prefix: the subsystem ("deck", "env", "dataset")
  std::string what;               ///< "coverage raster", "survey grid", "image a.png"
  std::string produced_by;        ///< the keys (and values) that gave the size
  double cols = 0.0;              ///< elements along x
  double rows = 0.0;              ///< elements along y
  double bytes_per_element = 0.0; ///< > 0: the limit is in MB (10^6 bytes); 0: in elements
  double limit = 0.0;             ///< the largest allowed size, MB or elements
  std::string limit_key;          ///< the config key of the limit ("limits.max_raster_mb")
};

/// Throws core::Error(check.where, ...) in one line naming the size, the keys that produced it
/// and the limit when cols x rows (x bytes) exceeds it; when they fit, each side fits an int.
void requireWithin(const SizeCheck& check);

}  // namespace shm::core
