#include "traffic/sumo/gui_canvas.hpp"

#include <libsumo/libtraci.h>

namespace shm::traffic::sumo::gui {
namespace {

constexpr const char* kView = "View #0";  // sumo-gui's first view

libsumo::TraCIColor traci(const Rgba& c) { return libsumo::TraCIColor(c.r, c.g, c.b, c.a); }

libsumo::TraCIPositionVector traci(const std::vector<core::Vec2>& points) {
  libsumo::TraCIPositionVector out;
  for (const core::Vec2& p : points) {
    libsumo::TraCIPosition t;
    t.x = p.x();
    t.y = p.y();
    out.value.push_back(t);
  }
  return out;
}

}  // namespace

void addPolygon(const std::string& id, const std::vector<core::Vec2>& shape, const Rgba& colour, bool fill,
                const std::string& type, int layer, double line_width_m) {
  libtraci::Polygon::add(id, traci(shape), traci(colour), fill, type, layer, line_width_m);
}

void setPolygonShape(const std::string& id, const std::vector<core::Vec2>& shape) {
  libtraci::Polygon::setShape(id, traci(shape));
}

void setPolygonColour(const std::string& id, const Rgba& colour) { libtraci::Polygon::setColor(id, traci(colour)); }

void addPoi(const std::string& id, const core::Vec2& at, const Rgba& colour, const std::string& type, int layer) {
  libtraci::POI::add(id, at.x(), at.y(), traci(colour), type, layer);
}

void setPoiPosition(const std::string& id, const core::Vec2& at) { libtraci::POI::setPosition(id, at.x(), at.y()); }

void showBox(double x0_m, double y0_m, double x1_m, double y1_m) {
  libtraci::GUI::setBoundary(kView, x0_m, y0_m, x1_m, y1_m);
}

void screenshot(const std::string& path, int width, int height) { libtraci::GUI::screenshot(kView, path, width, height); }

}  // namespace shm::traffic::sumo::gui
