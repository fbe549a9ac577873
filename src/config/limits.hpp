#pragma once
// Size limits: the largest grid, raster or image a setting may produce. Every such size is an
// extent divided by a user's step, so a typo (1e-6 for 1e-2) would otherwise ask for terabytes;
// each is checked where it is derived, and the error names the keys that produced it.

namespace shm::config {

struct LimitsConfig {
  double max_raster_mb = 64.0;   ///< one deck raster (texture, coverage, occupancy), MB = 10^6 bytes; the paper
                                 ///< deck's largest is the 12.6 MB texture, so 64 MB leaves a 5x finer texture
  double max_grid_cells = 1e6;   ///< survey grid cells (paper: 8 x 6 = 48); every step pools all of them
  double max_image_mb = 64.0;    ///< one decoded image read from disk (dataset, shm_detect), MB of RGB; a
                                 ///< 4096 x 4096 photo is 50 MB, the public crack set's 227 x 227 tiles 0.15 MB
};

}  // namespace shm::config
