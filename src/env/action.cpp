#include "env/action.hpp"

#include "core/error.hpp"

#include <string>

namespace shm::env {

const char* toString(Action a) {
  switch (a) {
    case Action::Up: return "up";
    case Action::Down: return "down";
    case Action::Left: return "left";
    case Action::Right: return "right";
    case Action::Pause: return "pause";
  }
  return "?";
}

Action actionOf(int i) {
  if (i < 0 || i >= kNumActions)
    throw core::Error("env", "action " + std::to_string(i) + " is not in [0, " + std::to_string(kNumActions) + ")");
  return Action(i);
}

deck::Cell target(const deck::Cell& from, Action a) {
  switch (a) {
    case Action::Up: return {from.col, from.row + 1};
    case Action::Down: return {from.col, from.row - 1};
    case Action::Left: return {from.col - 1, from.row};
    case Action::Right: return {from.col + 1, from.row};
    case Action::Pause: break;
  }
  return from;
}

Action moveBetween(const deck::Cell& from, const deck::Cell& to) {
  for (Action a : kMoves)
    if (target(from, a) == to) return a;
  return Action::Pause;
}

}  // namespace shm::env
