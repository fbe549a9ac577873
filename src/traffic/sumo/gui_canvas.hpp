#pragma once
// Drawing on the running sumo-gui, over the TraCI connection a traffic source opened
// (traffic.backend traci with traffic.gui): polygons and points of interest by id, the view's
// boundary and screenshots. Net coordinates, m. SUMO types stay in the .cpp; a TraCI failure
// (sumo-gui closed) comes out as the std::exception SUMO threw.

#include "core/geometry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

/// A colour, 0-255 per channel, alpha 255 opaque.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

/// Drawing on sumo-gui's first view.
namespace gui {

/// A polygon `id` of net points; `line_width_m` is the outline's width when not filled.
void addPolygon(const std::string& id, const std::vector<core::Vec2>& shape, const Rgba& colour, bool fill,
                const std::string& type, int layer, double line_width_m = 1.0);
void setPolygonShape(const std::string& id, const std::vector<core::Vec2>& shape);
void setPolygonColour(const std::string& id, const Rgba& colour);

/// A point of interest `id` at net point `at`.
void addPoi(const std::string& id, const core::Vec2& at, const Rgba& colour, const std::string& type, int layer);
void setPoiPosition(const std::string& id, const core::Vec2& at);

/// Zooms and pans the view to show at least the net box [x0, x1] x [y0, y1], m.
void showBox(double x0_m, double y0_m, double x1_m, double y1_m);

/// Asks for a `width` x `height` PNG of the view at `path`, written during the next simulation step.
void screenshot(const std::string& path, int width, int height);

}  // namespace gui
}  // namespace shm::traffic::sumo
