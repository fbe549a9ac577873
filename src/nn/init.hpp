#pragma once
// Weight initialisers. Draws come from core::Rng in double precision and are then rounded to the
// layer's scalar type, so a seed gives the same float weights whatever the build, and a double network
// built with the same seed holds the same values up to float rounding.

#include "core/rng.hpp"
#include "nn/tensor.hpp"

namespace shm::nn {

/// He/Kaiming normal: N(0, 2 / fan_in), the standard choice in front of a ReLU.
template <class T>
void heNormal(Mat<T>& w, int fan_in, core::Rng& rng);

/// Orthogonal initialisation scaled by `gain` (Saxe et al.; the PPO implementations' default): a
/// Gaussian matrix's QR factor with the sign of R's diagonal folded in so the result is uniformly
/// distributed. Rows (or columns, whichever are fewer) come out orthonormal times gain.
template <class T>
void orthogonal(Mat<T>& w, double gain, core::Rng& rng);

}  // namespace shm::nn
