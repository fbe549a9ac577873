#include "core/size_limit.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

namespace shm::core {

double countAlong(double extent, double step, double slack) { return std::max(1.0, std::ceil(extent / step - slack)); }

namespace {

// Whole counts print whole (80000, not 8e+04) while they fit a 64-bit integer.
std::string whole(double v) {
  if (v < 9e18) return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

void requireWithin(const SizeCheck& c) {
  const double elements = c.cols * c.rows;
  const bool bytes = c.bytes_per_element > 0.0;
  const double size = bytes ? elements * c.bytes_per_element / 1e6 : elements;
  // The int bound holds whatever the limit: every raster and grid indexes its sides with int.
  if (size <= c.limit && c.cols <= INT_MAX && c.rows <= INT_MAX) return;
  std::ostringstream s;
  s.precision(3);
  s << c.produced_by << " give a " << c.what << " of " << whole(c.cols) << " x " << whole(c.rows);
  if (bytes) s << " (" << size << " MB)";
  else s << " (" << whole(size) << " cells)";
  if (size <= c.limit) s << ", more than " << INT_MAX << " along a side";
  else s << ", over " << c.limit_key << " = " << c.limit;
  throw Error(c.where, s.str());
}

}  // namespace shm::core
