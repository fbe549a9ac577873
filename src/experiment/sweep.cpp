#include "experiment/sweep.hpp"

#include <sstream>

namespace shm::experiment {

std::vector<Cell> expand(const std::vector<Axis>& axes) {
  std::vector<Cell> cells{Cell{}};
  for (const Axis& axis : axes) {
    std::vector<Cell> next;
    for (const Cell& cell : cells)
      for (const std::string& v : axis.values) {
        Cell c = cell;
        c.push_back({axis.key, v, axis.flag});
        next.push_back(std::move(c));
      }
    cells = std::move(next);
  }
  return cells;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace shm::experiment
