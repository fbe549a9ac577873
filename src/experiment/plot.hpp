#pragma once
// The plots of a sweep in --out/plots/: one bar chart per headline figure, a bar per sweep cell
// with its 95 % interval, drawn with OpenCV so the main job needs no plotting package.

#include "deck/image.hpp"
#include "core/output_dir.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace shm::experiment {

struct Bar {
  std::string label;
  double value = 0.0;
  double half = 0.0;  ///< half-width of the interval drawn as a whisker; 0 = none
};

/// Renders a bar chart (RGB) with a zero line, whiskers, the bars' values and their labels
/// written upwards under each bar. Negative values hang below the zero line.
deck::Image barChart(const std::string& title, const std::string& axis_label, const std::vector<Bar>& bars);

/// A short label of a sweep cell from its summary (summaryJson): traffic (density or fixed
/// cars), cracks, false cracks, detector and policy, e.g. "high c10 f0 canny ppo".
std::string cellLabel(const nlohmann::json& run);

/// Writes plots/reward.png, plots/completion_time.png and plots/cracks_detected.png (the share
/// of real cracks found) into `dir`, a bar per cell of `runs` (summary.json's array).
void writePlots(core::OutputDir& dir, const nlohmann::json& runs);

}  // namespace shm::experiment
