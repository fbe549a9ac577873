#pragma once
// sumo-gui as a live view of an inspection (traffic.gui, shm_cosim --gui): after the reset and
// after every step the survey cells are drawn as TraCI polygons coloured by state (complete,
// occupied by traffic, queued for a revisit, visited, pending), the camera footprint as an
// outline, the UAV as a marker and point of interest, each logged detection as its region and a
// POI; the view keeps the UAV's cell and its neighbours in sight. Net coordinates, m. It draws
// into the TraCI connection the env's traffic source opened (traffic.backend traci), through
// traffic/sumo's gui canvas.

#include "env/inspection_env.hpp"
#include "env/run_episode.hpp"
#include "traffic/sumo/gui_canvas.hpp"

#include <string>
#include <vector>

namespace shm::experiment {

/// The state a survey cell is drawn in, in order of precedence.
enum class CellLook { Complete, Occupied, Queued, Visited, Pending };

/// A cell's look (a grid index into `s`'s per-cell vectors): complete before occupied (traffic
/// no longer matters there), occupied before queued and visited (what blocks the survey now).
CellLook cellLook(const env::EpisodeState& s, int index);

using traffic::sumo::Rgba;

/// The fill of a cell of `look` (half transparent, so traffic shows through).
Rgba lookColour(CellLook look);
/// The camera footprint's outline and the UAV marker.
inline constexpr Rgba kFootprintColour{0, 70, 255, 255};
/// A logged detection's region and POI.
inline constexpr Rgba kDetectionColour{255, 0, 255, 255};

class GuiView {
public:
  /// `margin_cells`: cells shown around the UAV's cell on each side as the view follows it.
  explicit GuiView(int margin_cells = 2) : margin_(margin_cells) {}

  /// Draws `env`'s state; a fresh episode (step 0) draws everything anew into its new simulation.
  /// A TraCI failure (sumo-gui closed) is core::Error("gui", ...).
  void draw(const env::InspectionEnv& env);

private:
  int margin_;
  std::vector<int> drawn_;  ///< per cell: the CellLook drawn, -1 none
  size_t detections_ = 0;   ///< logged detections drawn
};

/// `inner` when `gui` is off; with it, a callback drawing each state into sumo-gui and then
/// calling `inner` (if any). Each call gives a view of its own: one per episode, as each episode
/// opens its own simulation.
env::FrameCallback withGuiView(bool gui, env::FrameCallback inner);

/// Asks sumo-gui for a `width` x `height` PNG of its view at `path`, written during the next
/// simulation step.
void guiScreenshot(const std::string& path, int width, int height);

}  // namespace shm::experiment
