#include "core/size_limit.hpp"

#include "core/error.hpp"
#include "core/number_text.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace shm::core {

double countAlong(double extent, double step, double slack) { return std::max(1.0, std::ceil(extent / step - slack)); }

namespace {

// Whole counts print whole (80000, not 8e+04) while they fit a 64-bit integer.
std::string whole(double v) { return v < 9e18 ? std::to_string(static_cast<long long>(v)) : significant(v, 3); }

}  // namespace

void requireWithin(const SizeCheck& c) {
  const double elements = c.cols * c.rows;
  const bool bytes = c.bytes_per_element > 0.0;
  const double size = bytes ? elements * c.bytes_per_element / 1e6 : elements;
  // The int bound holds whatever the limit: every raster and grid indexes its sides with int.
  if (size <= c.limit && c.cols <= INT_MAX && c.rows <= INT_MAX) return;
  std::string s = c.produced_by + " give a " + c.what + " of " + whole(c.cols) + " x " + whole(c.rows);
  s += bytes ? " (" + significant(size, 3) + " MB)" : " (" + whole(size) + " cells)";
  if (size <= c.limit) s += ", more than " + std::to_string(INT_MAX) + " along a side";
  else s += ", over " + c.limit_key + " = " + significant(c.limit, 3);
  throw Error(c.where, s);
}

}  // namespace shm::core
