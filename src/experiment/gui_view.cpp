#include "experiment/gui_view.hpp"

#include "core/error.hpp"
#include "deck/camera.hpp"
#include "traffic/sumo/gui_canvas.hpp"

#include <algorithm>
#include <array>
#include <memory>

namespace shm::experiment {
namespace {

namespace gui = traffic::sumo::gui;

// Layers above the roads (0), the cells under the footprint under the detections.
constexpr int kCellLayer = 10;
constexpr int kFootprintLayer = 20;
constexpr int kDetectionLayer = 30;
constexpr const char* kUav = "shm.uav";
constexpr const char* kFootprint = "shm.footprint";

// Deck-coordinate points in net coordinates.
template <typename Points>
std::vector<core::Vec2> netShape(const deck::DeckModel& deck, const Points& points) {
  std::vector<core::Vec2> out;
  for (const core::Vec2& p : points) out.push_back(deck.geometry.frame.toParent(p));
  return out;
}

// The square of a cell, inset so neighbouring cells stay apart on screen.
std::array<core::Vec2, 4> cellSquare(const deck::Grid& grid, const deck::Cell& c) {
  const double inset = 0.03 * grid.cell_m;
  const double x0 = c.col * grid.cell_m + inset, y0 = c.row * grid.cell_m + inset;
  const double x1 = (c.col + 1) * grid.cell_m - inset, y1 = (c.row + 1) * grid.cell_m - inset;
  return {core::Vec2(x0, y0), core::Vec2(x1, y0), core::Vec2(x1, y1), core::Vec2(x0, y1)};
}

// A diamond around `centre`, deck coordinates.
std::array<core::Vec2, 4> diamond(const core::Vec2& centre, double half_m) {
  return {centre + core::Vec2(half_m, 0), centre + core::Vec2(0, half_m), centre - core::Vec2(half_m, 0),
          centre - core::Vec2(0, half_m)};
}

std::string cellId(int index) { return "shm.cell." + std::to_string(index); }

// The net-coordinate bounding box of deck points.
void setBoundary(const deck::DeckModel& deck, const std::array<core::Vec2, 4>& corners) {
  const std::vector<core::Vec2> net = netShape(deck, corners);
  double x0 = net[0].x(), x1 = x0, y0 = net[0].y(), y1 = y0;
  for (const core::Vec2& p : net) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  gui::showBox(x0, y0, x1, y1);
}

}  // namespace

CellLook cellLook(const env::EpisodeState& s, int index) {
  const size_t i = size_t(index);
  if (s.complete[i]) return CellLook::Complete;
  if (s.traffic[i]) return CellLook::Occupied;
  if (s.queued[i]) return CellLook::Queued;
  if (s.visited[i]) return CellLook::Visited;
  return CellLook::Pending;
}

Rgba lookColour(CellLook look) {
  switch (look) {
    case CellLook::Complete: return {0, 190, 0, 140};
    case CellLook::Occupied: return {230, 0, 0, 140};
    case CellLook::Queued: return {255, 150, 0, 140};
    case CellLook::Visited: return {240, 230, 0, 140};
    case CellLook::Pending: return {150, 150, 150, 90};
  }
  return {};
}

void GuiView::draw(const env::InspectionEnv& env) {
  const deck::DeckModel& deck = env.deck();
  const deck::Grid& grid = deck.grid;
  const env::EpisodeState& s = env.state();
  const core::Vec2 uav = grid.centre(s.uav);
  try {
    const bool fresh = s.steps == 0;
    if (fresh) {
      drawn_.assign(size_t(grid.count()), -1);
      detections_ = 0;
    }
    for (int i = 0; i < grid.count(); ++i) {
      if (!deck.surveyable[size_t(i)]) continue;
      const int look = int(cellLook(s, i));
      if (drawn_[size_t(i)] == look) continue;
      const Rgba colour = lookColour(CellLook(look));
      if (drawn_[size_t(i)] < 0) gui::addPolygon(cellId(i), netShape(deck, cellSquare(grid, grid.cell(i))), colour, true, "shm.cell", kCellLayer);
      else gui::setPolygonColour(cellId(i), colour);
      drawn_[size_t(i)] = look;
    }

    const std::vector<core::Vec2> footprint = netShape(deck, deck::footprintAt(env.camera(), uav).corners());
    const std::vector<core::Vec2> marker = netShape(deck, diamond(uav, 0.08 * grid.cell_m));
    const core::Vec2 uavNet = deck.geometry.frame.toParent(uav);
    if (fresh) {
      gui::addPolygon(kFootprint, footprint, kFootprintColour, false, "shm.footprint", kFootprintLayer, 0.05 * grid.cell_m);
      gui::addPolygon(std::string(kUav) + ".marker", marker, kFootprintColour, true, "shm.uav", kFootprintLayer);
      gui::addPoi(kUav, uavNet, kFootprintColour, "shm.uav", kFootprintLayer);
    } else {
      gui::setPolygonShape(kFootprint, footprint);
      gui::setPolygonShape(std::string(kUav) + ".marker", marker);
      gui::setPoiPosition(kUav, uavNet);
    }

    const std::vector<env::LoggedDetection>& logged = s.detections.all();
    for (; detections_ < logged.size(); ++detections_) {
      const detect::Detection& d = logged[detections_].detection;
      const std::string id = "shm.detection." + std::to_string(detections_);
      // The region is as small as the crack; a marker of a tenth of a cell keeps it findable.
      core::OrientedBox shown = d.region;
      shown.length = std::max(shown.length, 0.1 * grid.cell_m);
      shown.width = std::max(shown.width, 0.1 * grid.cell_m);
      gui::addPolygon(id, netShape(deck, shown.corners()), kDetectionColour, true, "shm.detection", kDetectionLayer);
      gui::addPoi(id, deck.geometry.frame.toParent(d.region.center), kDetectionColour, "shm.detection", kDetectionLayer);
    }

    const double reach = (margin_ + 0.5) * grid.cell_m;
    setBoundary(deck, {uav + core::Vec2(-reach, -reach), uav + core::Vec2(reach, -reach), uav + core::Vec2(reach, reach),
                       uav + core::Vec2(-reach, reach)});
  } catch (const core::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw core::Error("gui", std::string("drawing into sumo-gui at step ") + std::to_string(s.steps) + ": " + e.what());
  }
}

env::FrameCallback withGuiView(bool gui, env::FrameCallback inner) {
  if (!gui) return inner;
  auto view = std::make_shared<GuiView>();
  return [view, inner = std::move(inner)](const env::InspectionEnv& e) {
    view->draw(e);
    if (inner) inner(e);
  };
}

void guiScreenshot(const std::string& path, int width, int height) {
  try {
    gui::screenshot(path, width, height);
  } catch (const std::exception& e) {
    throw core::Error("gui", "screenshot " + path + ": " + e.what());
  }
}

}  // namespace shm::experiment
