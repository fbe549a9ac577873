#pragma once
// Synthetic concrete surfaces for training the crack net, randomised widely (domain randomisation)
// so that what it learns is the crack, not one surface. A patch is kCloseUpPx square, the public
// crack set's size, and shows what real walls, floors and decks show: a base tone with blotches
// and grain, exposed aggregate and pores, trowel swirls or broom streaks, and in any mix
// formwork lines and tie holes, sawn joints, stains with soft or sharp edges, efflorescence, oil,
// tyre marks, shadows of railings and of vehicles, wet patches, uneven light, exposure and colour.
//
// Positives carry one to three cracks drawn by the deck module (straight, forked, curved; jagged
// and tapered), 1-18 px wide, some with spalled lighter lips. Negatives carry the crack-like
// distractors (straight joints and formwork lines, the edges of stains, wet patches and shadows)
// more often than positives do, and both classes show all of them, so none of them alone means
// "crack". Deterministic for a seed and an index.

#include "core/rng.hpp"
#include "deck/image.hpp"

#include <cstdint>
#include <vector>

namespace shm::detect {

/// Adds smooth value noise (a random lattice every `cell` pixels, smoothstep-interpolated, values
/// in [-amp, amp]) to the side x side field `v`, row-major.
void addValueNoise(std::vector<float>& v, int side, double cell, double amp, core::Rng& rng);

/// One concrete patch: image `index` of the class `crack` in the set of `seed`, kCloseUpPx square,
/// RGB. The same (seed, index, crack) always gives the same image.
deck::Image makeConcretePatch(bool crack, std::uint64_t seed, std::uint64_t index);

}  // namespace shm::detect
