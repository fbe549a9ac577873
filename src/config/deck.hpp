#pragma once
// The inspected world: deck grid, UAV, camera, cracks and false cracks (paper Table I).

#include <string>

namespace shm::config {

struct UavConfig {
  double altitude_m = 50.0;     ///< flight height above the deck, m (Table I)
  double scan_range_m = 100.0;  ///< side of the square camera footprint on the deck, m (Table I)
  double max_speed_mps = 25.0;  ///< cruise speed between cells, m/s (Table I)
  int count = 1;                ///< UAVs, starting at the base (Sec. V-A: 1)
};

struct CameraConfig {
  int frame_px = 512;           ///< square frame side, pixels
  double noise_sigma = 2.0;     ///< sensor noise, grey levels (0-255)
  double motion_blur_px = 0.0;  ///< blur length along the flight direction, pixels; 0 = off
  double fov_deg = 0.0;         ///< full field of view, deg; 0 = derived from uav.scan_range_m at uav.altitude_m
                                ///< (Table I: 100 m at 50 m -> 90 deg); > 0 makes the footprint follow the altitude
};

/// How the UAV takes a close-up of a spot its frame is in doubt about (the second look).
enum class CloseUpMethod { Zoom, Descend };

struct CloseUpConfig {
  CloseUpMethod method = CloseUpMethod::Zoom;  ///< zoom: the camera zooms in from the survey altitude, its gimbal aimed
                                               ///< at the spot; descend: the UAV flies over the spot and down
  double zoom = 3.0;            ///< the close-up's ground sample distance is the frame's divided by this (> 1):
                                ///< zoom, the lens's factor; descend, the altitude divided by it
  double margin_m = 1.0;        ///< deck shown round the doubtful region in a close-up, m
  double zoom_rate_per_s = 4.0; ///< zoom: change of the zoom factor per second (in and out)
  double vertical_speed_mps = 3.0;  ///< descend: climb and descent speed, m/s
  double settle_s = 0.5;        ///< hover until the close-up is sharp, s
  int max_per_frame = 1;        ///< close-ups at most per frame, the most doubtful spots first
};

struct CrackConfig {
  int count = 5;                ///< real cracks per episode (Sec. V-A default 5; Tables IV/V use 10)
  double max_length_m = 20.0;   ///< Table I ("maximum crack height")
  double min_length_m = 2.0;    ///< shortest crack drawn, m (paper: "random within range")
  double max_width_m = 1.0;     ///< Table I
  double min_width_m = 0.1;     ///< narrowest crack drawn, m (a wide hairline; below one GSD it renders fainter)
  double fork_min_deg = 20.0;   ///< forked cracks: smallest branch angle to the stem, deg (project choice)
  double fork_max_deg = 70.0;   ///< forked cracks: largest branch angle to the stem, deg (project choice)
  double min_separation_m = 5.0;///< clearance between any two features, m
  int false_count = 0;          ///< false cracks per episode (Tables IV/V: 0, 1, 2, 5)
  int count_max = -1;           ///< > count: each episode draws its real cracks from [count, count_max]
                                ///< (variety for training); else exactly count
  int false_count_max = -1;     ///< > false_count: each episode draws its false cracks from
                                ///< [false_count, false_count_max]; else exactly false_count
};

struct DeckConfig {
  double cell_size_m = 0.0;     ///< grid cell side, m; 0 = the camera footprint (scan range)
  double resolution_m = 0.0;    ///< deck texture pixel size, m; 0 = the camera GSD (100 m / 512 px = 0.195 m), so a
                                ///< frame is a 1:1 crop; the paper deck at 0.05 m would be 192 Mpx
  double coverage_resolution_m = 0.5; ///< coverage raster pixel, m (1600 x 1200 on the paper deck; project choice)
  double paper_length_m = 800.0;///< paper deck length, m (Table I); the shipped bridge is built to it
  double paper_breadth_m = 600.0;///< paper deck breadth, m (Table I)
};

}  // namespace shm::config
