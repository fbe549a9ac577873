#include "env/observation.hpp"

#include <algorithm>

namespace shm::env {

Eigen::VectorXf encodeObservation(const ObservationLayout& layout, const GridState& s) {
  const deck::Grid& g = *s.grid;
  Eigen::VectorXf out = Eigen::VectorXf::Zero(layout.size());
  const int w = layout.window, half = w / 2, plane = w * w;

  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx) {
      const deck::Cell c{s.uav.col + dx, s.uav.row + dy};
      if (!g.inside(c)) continue;
      const int i = g.index(c);
      const int k = (dy + half) * w + (dx + half);
      out[0 * plane + k] = (*s.surveyable)[i] ? 1.f : 0.f;
      out[1 * plane + k] = (*s.complete)[i] || (*s.given_up)[i] ? 1.f : 0.f;
      out[2 * plane + k] = (*s.crack)[i] ? 1.f : 0.f;
      out[3 * plane + k] = (*s.traffic)[i] ? 1.f : 0.f;
      out[4 * plane + k] = (*s.queued)[i] ? 1.f : 0.f;
    }

  int o = kWindowChannels * plane;
  out[o++] = g.cols > 1 ? float(s.uav.col) / float(g.cols - 1) : 0.f;
  out[o++] = g.rows > 1 ? float(s.uav.row) / float(g.rows - 1) : 0.f;
  out[o++] = (*s.traffic)[g.index(s.uav)] ? 1.f : 0.f;
  out[o++] = std::min(1.f, float(s.pauses) / float(std::max(1, s.pause_limit)));
  out[o++] = float(std::clamp(s.coverage, 0.0, 1.0));
  if (s.way >= 0 && s.way < kWayFeatures) out[o + s.way] = 1.f;
  o += kWayFeatures;

  // Blocks split the grid as evenly as integers allow; a grid smaller than the map leaves some empty.
  const int k = layout.coarse;
  std::vector<int> todo(size_t(k) * k, 0), cells(size_t(k) * k, 0);
  for (int i = 0; i < g.count(); ++i) {
    if (!(*s.surveyable)[i]) continue;
    const deck::Cell c = g.cell(i);
    const int b = (c.row * k / g.rows) * k + c.col * k / g.cols;
    ++cells[b];
    if (!(*s.complete)[i] && !(*s.given_up)[i]) ++todo[b];
  }
  for (int b = 0; b < k * k; ++b) out[o + b] = cells[b] ? float(todo[b]) / float(cells[b]) : 0.f;
  return out;
}

}  // namespace shm::env
