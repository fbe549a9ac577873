#pragma once
// How the deck's cracks change between surveys (the simulator's side of the digital twin): every
// crack grows in length and width at its own rate, new cracks appear at random, a repaired crack is
// gone. The ground truth of every crack at every survey is a DeckState, kept by the campaign and
// never shown to the tracker.
//
// Growth law: Paris' law (Paris & Erdogan 1963), da/dN = C (dK)^m with dK = dS sqrt(pi a), read
// over calendar time with a steady number of load cycles per day (the deck's traffic), gives
// da/dt = c a^(m/2). With the exponent m = 2 this is exponential growth, a(t) = a0 exp(k t), the
// form used for both the length and the opening (width) of a crack: in linear elastic fracture
// mechanics a crack's opening under a steady load is proportional to its length. Each crack draws
// its own rates k (per year) from a log-normal around the law's medians, so some cracks are active
// and others near dormant. The medians are project choices: the simulator's cracks are drawn at the
// paper's scale (0.1-1 m wide, Table I), and the rates are set so that a year's growth is a few
// pixels at the survey's GSD, the least a drone survey can see.
// New cracks: a Poisson process over the deck, each drawn like an episode's crack (kind at random,
// sizes from the crack config) at a free place on the deck.

#include "config/deck.hpp"
#include "core/rng.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"

#include <string>
#include <vector>

namespace shm::twin {

/// The law's parameters: config section `twin` (configs/default.yaml).
struct GrowthLaw {
  double width_rate_per_year = 0.5;   ///< median relative width growth k_w, 1/year
  double length_rate_per_year = 0.15; ///< median relative length growth k_l, 1/year
  double rate_spread = 0.35;          ///< sigma of ln(k) over cracks (log-normal), -
  double new_cracks_per_year = 2.0;   ///< rate of new cracks on the whole deck, 1/year
};

/// Every field of `law` with its key and allowed range, through `r` (config's reader or
/// core::Checker, as rl/ppo_config.hpp's rules are written).
template <typename Reader>
void visitFields(Reader& r, GrowthLaw& law) {
  r.number("width_rate_per_year", law.width_rate_per_year, 0.0, 100.0);
  r.number("length_rate_per_year", law.length_rate_per_year, 0.0, 100.0);
  r.number("rate_spread", law.rate_spread, 0.0, 10.0);
  r.number("new_cracks_per_year", law.new_cracks_per_year, 0.0, 1000.0);
}

/// One real crack over the deck's life.
struct TrueCrack {
  int id = 0;                         ///< stable over the campaign
  deck::Crack crack;                  ///< as it is now, deck coordinates
  double width_rate_per_year = 0.0;   ///< its own k_w, 1/year
  double length_rate_per_year = 0.0;  ///< its own k_l, 1/year
  double born_day = 0.0;              ///< day it appeared; 0 = there at the first survey
};

/// The truth of the deck on one day.
struct DeckState {
  double day = 0.0;                         ///< days since the first survey
  std::vector<TrueCrack> cracks;
  std::vector<deck::FalseCrack> false_cracks;  ///< do not change
  int next_id = 0;                          ///< id of the next new crack
};

/// visitFields' rules on a law built in code; throws core::Error naming `origin` and twin.<key>.
void validate(const GrowthLaw& law, const std::string& origin = "settings");

/// The deck at day 0: `placed`'s cracks with ids 0.. and rates drawn from `law`.
DeckState initialState(const deck::GroundTruth& placed, const GrowthLaw& law, core::Rng& rng);

/// `crack` with its length scaled by `length_factor` and its width by `width_factor`, about the
/// centre of its main line's bounds (both tips move; the shape and the jags keep their form).
deck::Crack scaled(const deck::Crack& crack, double length_factor, double width_factor);

/// The deck `days` later: every crack grown by its rates (exp(k t); a crack whose longer self would
/// leave the deck keeps its length), then new cracks from a Poisson draw of
/// law.new_cracks_per_year * days / 365.25, each placed like placeFeatures' cracks (on the deck,
/// cfg.min_separation_m from every other feature; one that finds no room is not added).
DeckState grown(const DeckState& state, double days, const deck::DeckModel& model, const config::CrackConfig& cfg,
                const GrowthLaw& law, core::Rng& rng);

/// The deck with crack `id` repaired (removed); throws core::Error("twin", ...) for an unknown id.
DeckState repaired(const DeckState& state, int id);

/// What a survey flies over: the cracks and false cracks as the env takes them.
deck::GroundTruth truthOf(const DeckState& state);

}  // namespace shm::twin
