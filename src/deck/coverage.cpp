#include "deck/coverage.hpp"

#include <algorithm>

namespace shm::deck {

namespace {

core::Polygon polygonOf(const core::OrientedBox& b) {
  const auto c = b.corners();
  return core::Polygon(c.begin(), c.end());
}

}  // namespace

Coverage::Coverage(const DeckModel& model)
    : model_(model),
      seen_(model.mask.width, model.mask.height, model.mask.resolution),
      scratch_(model.mask.width, model.mask.height, model.mask.resolution),
      cell_seen_(model.grid.count(), 0),
      col_cell_(model.mask.width),
      row_cell_(model.mask.height),
      deck_total_(core::countSet(model.mask)) {
  for (int c = 0; c < seen_.width; ++c) {
    const int g = model.grid.cellOf(seen_.centre(0, c)).col;
    col_cell_[c] = g < model.grid.cols ? g : -1;
  }
  for (int r = 0; r < seen_.height; ++r) {
    const int g = model.grid.cellOf(seen_.centre(r, 0)).row;
    row_cell_[r] = g < model.grid.rows ? g : -1;
  }
}

size_t Coverage::observe(const core::OrientedBox& view, const std::vector<core::OrientedBox>& occluders) {
  const int w = seen_.width, h = seen_.height;
  const double res = seen_.resolution;
  for (const core::OrientedBox& o : occluders)
    core::forEachPixelIn(polygonOf(o), w, h, res, [&](int r, int c) { scratch_.at(r, c) = 1; });
  size_t fresh = 0;
  core::forEachPixelIn(polygonOf(view), w, h, res, [&](int r, int c) {
    if (!model_.mask.at(r, c) || seen_.at(r, c) || scratch_.at(r, c)) return;
    seen_.at(r, c) = 1;
    ++fresh;
    if (col_cell_[c] >= 0 && row_cell_[r] >= 0) ++cell_seen_[row_cell_[r] * model_.grid.cols + col_cell_[c]];
  });
  for (const core::OrientedBox& o : occluders)
    core::forEachPixelIn(polygonOf(o), w, h, res, [&](int r, int c) { scratch_.at(r, c) = 0; });
  total_ += fresh;
  return fresh;
}

double Coverage::cellFraction(const Cell& cell) const {
  const int i = model_.grid.index(cell);
  const int deck = model_.deck_pixels[i];
  return deck > 0 ? double(cell_seen_[i]) / deck : 1.0;
}

bool Coverage::cellComplete(const Cell& cell, double fraction) const { return cellFraction(cell) >= fraction; }

double Coverage::fraction() const { return deck_total_ > 0 ? double(total_) / double(deck_total_) : 1.0; }

}  // namespace shm::deck
