#pragma once
// The inspection MDP: rewards (Sec. IV-C), pause/skip (Alg. 1) and episode limits.

namespace shm::config {

struct RewardConfig {
  double move = -1.0;          ///< r_m, every step (Sec. IV-C)
  double pause = 0.0;          ///< r_p, when pausing (Sec. IV-C)
  double revisit = -1.0;       ///< r_v, entering an already surveyed cell (Sec. IV-C)
  double crack = 10.0;         ///< r_c, per newly detected crack (Sec. IV-C)
  double new_location = 5.0;   ///< r_nl, entering an unsurveyed cell (Sec. IV-C)
  double end = 20.0;           ///< r_e, survey complete (Sec. IV-C)
  double scale = 1.0;          ///< > 0, multiplies the reward the learner receives; metrics and reports keep
                               ///< the unscaled Sec. IV-C units (project choice, for training: see
                               ///< configs/ppo_train.yaml)
};

struct EnvConfig {
  RewardConfig reward;
  int pause_limit = 200;             ///< delta: pauses before a cell is skipped (Alg. 1)
  double cell_complete_fraction = 0.98; ///< share of a cell's deck pixels seen unoccluded to complete it
  double max_unseen_patch_m2 = 4.0;  ///< and no connected unseen patch of it larger than this, m^2 (project
                                     ///< choice: under a standing passenger car's 9 m^2, above what passing
                                     ///< traffic leaves after a pause or two)
  double standing_speed_mps = 1.0;   ///< a vehicle slower than this stands (a queue or a stop), m/s: the
                                     ///< observation's way to work goes round cells where one does (project
                                     ///< choice: a queue creeping forward stays under it)
  int max_steps = 5000;              ///< truncation limit per episode, steps
  double oracle_horizon_s = 3600.0;  ///< --policy oracle: the episode's traffic recorded ahead of the survey, s;
                                     ///< past it the oracle's planner takes every cell as free (project
                                     ///< choice: over 3x the longest jam survey of the shipped bridge)
  bool mask_vehicles = true;         ///< vehicles are not cracks: the detector is blind over each vehicle's
                                     ///< drawn extent (body, windows, shadow) grown by vehicle_mask_margin_m, and
                                     ///< detections lying on that extent are dropped; false = vehicles reach the detector
  double vehicle_mask_margin_m = 0.5;///< growth of the vehicle extent for mask_vehicles, m (project choice:
                                     ///< ~2.5 px at the 0.195 m GSD, where the smoothed outline edges still reach)
  double dedupe_radius_m = 2.0;      ///< a detection within this gap of an earlier one is the same crack, m
                                     ///< (project choice: the match tolerance, so one crack earns r_c once)
  int obs_window = 5;                ///< side of the egocentric cell window in the observation, cells, odd
                                     ///< (project choice: the UAV sees two cells each way)
  int obs_coarse = 4;                ///< side of the pooled map of unfinished work, blocks (project choice)
};

}  // namespace shm::config
