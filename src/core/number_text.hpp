#pragma once
// Numbers as text, the same way everywhere a table, CSV, message or label prints one: printf's
// fixed and general forms (%.Nf, %.Ng), locale-independent and never truncated.

#include <string>

namespace shm::core {

/// `v` with `digits` digits after the point (printf "%.*f"): fixed(0.25, 1) = "0.2".
std::string fixed(double v, int digits);

/// `v` to `digits` significant digits, exponent form for very large or small values (printf
/// "%.*g", as an iostream at that precision prints): significant(4.8e11, 3) = "4.8e+11".
std::string significant(double v, int digits);

}  // namespace shm::core
