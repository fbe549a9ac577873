#pragma once
// A synthetic crack image set in the layout of the public "Concrete Crack Images for
// Classification" set (DIR/Positive/*.png, DIR/Negative/*.png, 227 x 227 RGB close-ups), so the
// CNN can be pre-trained without the real photos and Canny measured on the same footing.
//
// A close-up covers kCloseUpMetres of concrete at 2 cm per pixel. The surface is tinted concrete
// with blotches, trowel marks, pores, aggregate, uneven light and sensor noise. Positives carry
// one or two real cracks drawn by the deck module (straight, forked, curved; jagged and tapered).
// Negatives are plain concrete for one half, and for the other half carry the deck module's
// false cracks (sealed cracks, joints, skid marks, stains, shadows, patch edges, worn paint),
// which both classes may also show as background distractors. Deterministic for a seed.

#include "deck/image.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace shm::detect {

inline constexpr int kCloseUpPx = 227;          ///< side of a close-up, pixels (the public set's size)
inline constexpr double kCloseUpMetres = 4.54;  ///< side of a close-up on the concrete, m (2 cm per pixel)

/// One close-up: image `index` of the class `crack` in the set of `seed`, 227 x 227 RGB. The
/// same (seed, index, crack) always gives the same image.
deck::Image makeCloseUp(bool crack, std::uint64_t seed, std::uint64_t index);

/// A generator of labelled images: (crack, seed, index) -> image.
using PatchMaker = std::function<deck::Image(bool crack, std::uint64_t seed, std::uint64_t index)>;

/// Writes `images` images of `make` (close-ups by default; half Positive, half Negative, the odd
/// one Positive) as DIR/Positive/NNNNN.png and DIR/Negative/NNNNN.png, creating the folders.
/// Throws core::Error("dataset", ...) naming the path when a folder or file cannot be written.
void writeSyntheticDataset(const std::string& dir, int images, std::uint64_t seed, bool quiet = true,
                           const PatchMaker& make = makeCloseUp);

}  // namespace shm::detect
