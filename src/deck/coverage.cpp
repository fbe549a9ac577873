#include "deck/coverage.hpp"

#include <algorithm>
#include <cmath>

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
      col_first_(model.grid.cols, 0),
      row_first_(model.grid.rows, 0),
      col_end_(model.grid.cols, 0),
      row_end_(model.grid.rows, 0),
      deck_total_(core::countSet(model.mask)) {
  // Pixel columns (rows) of one grid column (row) are contiguous: keep each one's span.
  const auto spans = [](std::vector<int>& of_pixel, std::vector<int>& first, std::vector<int>& end, int pixels,
                        int cells, auto gridOf) {
    for (int p = pixels - 1; p >= 0; --p) {
      const int g = gridOf(p);
      of_pixel[size_t(p)] = g >= 0 && g < cells ? g : -1;
      if (of_pixel[size_t(p)] < 0) continue;
      first[size_t(g)] = p;
      if (end[size_t(g)] == 0) end[size_t(g)] = p + 1;
    }
  };
  spans(col_cell_, col_first_, col_end_, seen_.width, model.grid.cols,
        [&](int c) { return model.grid.cellOf(seen_.centre(0, c)).col; });
  spans(row_cell_, row_first_, row_end_, seen_.height, model.grid.rows,
        [&](int r) { return model.grid.cellOf(seen_.centre(r, 0)).row; });
}

void Coverage::clear() {
  std::fill(seen_.data.begin(), seen_.data.end(), 0);
  std::fill(cell_seen_.begin(), cell_seen_.end(), 0);
  total_ = 0;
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

double Coverage::largestUnseenPatch_m2(const Cell& cell) const {
  const int c0 = col_first_[size_t(cell.col)], c1 = col_end_[size_t(cell.col)];
  const int r0 = row_first_[size_t(cell.row)], r1 = row_end_[size_t(cell.row)];
  const int w = c1 - c0;
  if (w <= 0 || r1 <= r0) return 0.0;
  const auto unseen = [&](int r, int c) { return model_.mask.at(r, c) && !seen_.at(r, c); };
  std::vector<char> done(size_t(w) * size_t(r1 - r0), 0);
  std::vector<std::pair<int, int>> stack;
  size_t largest = 0;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) {
      if (done[size_t(r - r0) * size_t(w) + size_t(c - c0)] || !unseen(r, c)) continue;
      size_t size = 0;
      stack.assign(1, {r, c});
      done[size_t(r - r0) * size_t(w) + size_t(c - c0)] = 1;
      while (!stack.empty()) {
        const auto [pr, pc] = stack.back();
        stack.pop_back();
        ++size;
        for (const auto& [dr, dc] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const int nr = pr + dr, nc = pc + dc;
          if (nr < r0 || nr >= r1 || nc < c0 || nc >= c1) continue;
          char& d = done[size_t(nr - r0) * size_t(w) + size_t(nc - c0)];
          if (d || !unseen(nr, nc)) continue;
          d = 1;
          stack.push_back({nr, nc});
        }
      }
      largest = std::max(largest, size);
    }
  return double(largest) * seen_.resolution * seen_.resolution;
}

bool Coverage::cellComplete(const Cell& cell, double fraction, double max_patch_m2) const {
  // The share is a counter; the patch search runs only once the share is met.
  return cellFraction(cell) >= fraction && largestUnseenPatch_m2(cell) <= max_patch_m2;
}

double Coverage::fraction() const { return deck_total_ > 0 ? double(total_) / double(deck_total_) : 1.0; }

}  // namespace shm::deck
