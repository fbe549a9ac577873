#pragma once
// The UAV's discrete actions (Sec. IV-B): a move of one grid cell in one of four directions, a_d,
// or a pause in place, a_p. Directions are in the deck frame: up is +y (next row), right is +x
// (next column); the deck frame, not the image, fixes them, so frames are never flipped.

#include "deck/deck_model.hpp"

#include <array>

namespace shm::env {

enum class Action : int { Up = 0, Down = 1, Left = 2, Right = 3, Pause = 4 };

inline constexpr int kNumActions = 5;

/// The four moves, in action order.
inline constexpr std::array<Action, 4> kMoves = {Action::Up, Action::Down, Action::Left, Action::Right};

/// "up", "down", "left", "right", "pause".
const char* toString(Action a);

/// The action with index `i` in [0, kNumActions); throws core::Error("env", ...) otherwise.
Action actionOf(int i);

/// The cell a move leads to (the same cell for a pause); may lie outside the grid.
deck::Cell target(const deck::Cell& from, Action a);

/// The move from `from` to the 4-neighbour `to`; Pause when they are equal or not neighbours.
Action moveBetween(const deck::Cell& from, const deck::Cell& to);

}  // namespace shm::env
