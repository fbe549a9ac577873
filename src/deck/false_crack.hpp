#pragma once
// Crack-like features that are not damage (the paper's "false cracks", Tables IV/V): they give
// a detector edges, dark lines and blobs to be fooled by. Each is labelled in the ground truth.
// Geometry is made in a local frame around the origin; ground_truth places it.

#include "config/deck.hpp"
#include "core/rng.hpp"
#include "deck/paint.hpp"

#include <string>
#include <vector>

namespace shm::deck {

enum class FalseKind {
  SealedCrack,     ///< a crack filled with dark sealant: smooth, uniform band, no jags
  ExpansionJoint,  ///< steel joint across the deck: two dark lines either side of a bright strip
  SkidMark,        ///< two parallel soft dark tyre bands along the traffic direction
  Stain,           ///< oil or water: an irregular soft dark blob
  Shadow,          ///< of a railing or lamp post: a long straight soft dark band
  PatchEdge,       ///< a repaired patch: a lighter rectangle with dark joint lines round it
  WornMarking,     ///< a worn paint line: broken bright fragments
};

inline constexpr int kFalseKindCount = 7;

/// Label written to the ground truth and crack map: "sealed_crack", "expansion_joint", ...
std::string toString(FalseKind kind);

/// Kinds drawn uniformly at random.
FalseKind drawFalseKind(core::Rng& rng);

struct FalseCrack {
  FalseKind kind = FalseKind::SealedCrack;
  std::vector<core::Polyline> lines;  ///< labelled geometry (centre lines, or a blob's outline), m
  Marking marking;                    ///< as painted
  bool along_deck = false;            ///< oriented by the deck (joints across it, skid marks along it)
};

/// A false crack of `kind` in a local frame; its size follows the crack limits in `cfg`.
FalseCrack makeFalseCrack(FalseKind kind, const config::CrackConfig& cfg, core::Rng& rng);

/// An expansion joint `length` m long across the deck (along local y), centred on the origin.
FalseCrack makeExpansionJoint(double length);

/// The feature rotated by `angle` about the local origin, then moved by `offset`.
FalseCrack placed(const FalseCrack& f, const core::Vec2& offset, double angle);

}  // namespace shm::deck
