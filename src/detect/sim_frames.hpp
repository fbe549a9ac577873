#pragma once
// Camera frames as the simulator renders them (deck module: texture, camera, vehicles, noise),
// with their ground truth, for fine-tuning the CNN on what it will see in flight, for comparing
// the detectors on frames, and for the benchmarks. A frame shows a 100 m x 100 m deck (one
// camera footprint at the paper's 50 m altitude): half the frames a deck filling the view with
// four lanes, half one or two carriageways across bare ground (the shipped bridge's look), each
// lane with its markings.

#include "core/bridge.hpp"
#include "core/raster.hpp"
#include "core/rng.hpp"
#include "deck/ground_truth.hpp"
#include "deck/renderer.hpp"
#include "deck/vehicle.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::detect {

struct SimFrame {
  deck::Frame frame;                      ///< 512 x 512 grey at the paper's GSD, with the occlusion mask
  deck::GroundTruth truth;                ///< deck coordinates
  std::vector<deck::VehicleView> vehicles;
  core::Mask labels;                      ///< frame-sized: deck::kMaskCrack / kMaskFalse where painted, else 0
};

/// A random 100 m x 100 m deck layout. Half of them fill the footprint with four lanes about the
/// middle; the other half lay one or two carriageways of two or four lanes (a 1 m shoulder either
/// side) across bare ground, as the shipped bridge looks from 50 m, where carriageway and ground
/// edges, edge lines and dashes fill whole rows of tiles. Half of all carriageways are two-way: the
/// upper lanes run -x on their own edge ("-" + edge, lane 0 the highest), so the middle carries
/// both edges' edge lines side by side, the double centre line of the shipped bridge's roads.
core::BridgeGeometry simDeckLayout(core::Rng& rng);

/// A fresh random deck (either layout) of `cracks` real and `falses` false cracks (deck module
/// placement) with `vehicles` cars, vans, trucks or buses on its lanes, seen from above its
/// centre. Same seed, same frame.
SimFrame renderSimFrame(std::uint64_t seed, int cracks, int falses, int vehicles);

/// Writes tiles of side `tile_px` cut from `frames` simulator frames (1-4 cracks, 0-5 false
/// cracks, 0-4 vehicles each) in the Positive/Negative layout: a tile is Positive when at least
/// `min_crack_px` of its pixels are real crack, Negative when none is; tiles in between, and
/// tiles mostly hidden by vehicles, are left out. Negatives are thinned to at most as many as
/// positives, keeping every tile with a false crack, a vehicle or a lane marking first. Returns
/// {positives, negatives}. Throws core::Error("dataset", ...) naming a path it cannot write.
std::pair<int, int> writeTileDataset(const std::string& dir, int frames, std::uint64_t seed, int tile_px = 64,
                                     int min_crack_px = 12, bool quiet = true);

}  // namespace shm::detect
