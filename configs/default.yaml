# SHM-Traffic default run. Every key is optional: a missing key keeps the value shown here.
# Units are in each comment; "Table I/II/III", "Sec." and "Alg." refer to the SHM-Traffic paper.
seed: 1                        # master seed; every random stream derives from it
net: ""                        # SUMO net; empty = sumo_scenarios/bridge/bridge.net.xml

traffic:
  density: high                # none | low | medium | high | jam (flows per lane and direction below)
  flow_per_lane_vph:           # veh/h per lane and direction. 1,800 is near a freeway lane's capacity
    none: 0                    # (HCM 2010: about 2,000-2,400 pc/h/ln); 900 busy daytime; 300 light night traffic
    low: 300
    medium: 900
    high: 1800
    jam: 1000                  # with a signal at every deck exit (below): just above its ~900 capacity
  vehicle_mix:                 # share of each SUMO vehicle class (SUMO 1.15 default sizes)
    passenger: 0.80            # 5.0 m x 1.8 m
    van: 0.10                  # vClass delivery, 6.5 m x 2.16 m
    truck: 0.07                # 7.1 m x 2.4 m
    bus: 0.03                  # 12.0 m x 2.5 m
  fixed_count: -1              # vehicles kept on the deck at every step; -1 = use density (paper Sec. V-A: 2 cars)
  step_length_s: 0.5           # SUMO step, s
  warmup_s: 300                # simulated s before the survey starts, so the deck is at steady state
  max_speed_mps: 27.78         # vehicles' maximum speed, m/s (100 km/h)
  backend: libsumo             # libsumo (embedded) | traci (separate sumo process) | fcd (replay) | none
  gui: false                   # with backend traci: show the run in sumo-gui
  fcd_input: ""                # SUMO FCD XML to replay when backend is fcd
  fcd_output: ""               # if set, SUMO writes its FCD output here
  bridge_edges: []             # bridge edge ids; empty = edges typed or tagged bridge, else all edges
  shoulder_m: 1.0              # deck margin around the lane polygons, m
  occupancy_resolution_m: 0.5  # deck raster pixel for occupancy, m
  port: 0                      # TraCI port; 0 = a free loopback port
  step_timeout_s: 60           # s SUMO may take per step (start, route loading: 10 steps) before the run ends as
                               # hung, one line and exit 2; 0 = no limit. A step of a large city net takes well
                               # under 1 s, loading it tens of seconds; 60 s is a SUMO that stopped answering
  jam_cycle_s: 300             # density jam: signal cycle at every deck exit, s (offsets seeded per exit)
  jam_red_s: 150               # density jam: red per cycle, s; longer than delta pauses, so queues outlast Alg. 1's wait
  incidents: 0                 # vehicles stopped in a deck lane per episode (breakdowns), at seeded places
  incident_duration_s:         # each incident lasts a seeded time in [min, max], s
    min: 60
    max: 300
  incident_window_s: 300       # incidents start at seeded times within this many s after warm-up
  run_ahead: auto              # auto | on | off: SUMO steps ahead of the env in a thread of its own, so the
                               # env's render and detect overlap SUMO's step; outputs are the same either way.
                               # auto = on when the machine has more cores than this job's MPI ranks on it
                               # (OMPI_COMM_WORLD_LOCAL_SIZE / MPI_LOCALNRANKS, else 1). Never with gui or
                               # fcd_output: sumo-gui shows SUMO in the loop, and FCD output must end where the
                               # survey ends (on is then an error, auto runs sequentially)
  run_ahead_steps: 32          # SUMO steps that may wait, each a snapshot of the deck's vehicles (~112 B a
                               # vehicle: ~48 KB at 428 vehicles); 32 = 4 moves of 8 steps, enough to keep SUMO busy

deck:
  cell_size_m: 0               # survey grid cell side, m; 0 = the camera footprint (uav.scan_range_m)
  resolution_m: 0              # deck texture pixel, m; 0 = the camera's ground sample distance (100 m / 512 px)
  coverage_resolution_m: 0.5   # coverage raster pixel, m
  paper_length_m: 800          # Table I: bridge length, m (the shipped bridge is built to it)
  paper_breadth_m: 600         # Table I: bridge breadth, m

uav:
  altitude_m: 50               # Table I: height of the UAV, m
  scan_range_m: 100            # Table I: scanning range, the camera footprint's side on the deck, m
  max_speed_mps: 25            # Table I: maximum speed, m/s
  count: 1                     # Sec. V-A: 1 UAV starting at the base

camera:
  frame_px: 512                # frame side, pixels
  noise_sigma: 2.0             # sensor noise, grey levels of 255
  motion_blur_px: 0            # blur along the flight direction, pixels; 0 = off
  fov_deg: 0                   # full field of view, deg; 0 = from scan range and altitude (Table I: 90 deg)

closeup:                       # the second look: a close-up of each spot a frame is in doubt about (the band is
                               # detect.canny.doubt_band / detect.cnn.doubt_band); only what it confirms is reported
  method: zoom                 # zoom (the camera zooms in from the survey altitude, its gimbal aimed at the
                               # spot) | descend (the UAV flies over the spot and down, then back)
  zoom: 3                      # close-up GSD = the frame's / zoom (0.065 m at the paper camera, a 0.1 m crack
                               # 1.5 px wide); descend: the altitude / zoom (50 m -> 16.7 m), same lens
  margin_m: 1.0                # deck shown round the doubtful region, m
  zoom_rate_per_s: 4           # zoom factor change per second, each way (a motorised zoom lens; project choice)
  vertical_speed_mps: 3        # descend: climb and descent, m/s (a typical inspection UAV's 3-5 m/s)
  settle_s: 0.5                # hover until the close-up is sharp, s
  max_per_frame: 1             # close-ups at most per frame, the most doubtful first; time counts in the survey:
                               # with zoom, one takes 1.5 s (1 s in, 0.5 s out, whole 0.5 s traffic steps)

cracks:
  count: 5                     # Sec. V-A: 5 real cracks by default (Tables IV/V use 10)
  max_length_m: 20             # Table I: maximum crack length ("height"), m
  min_length_m: 2              # shortest crack, m
  max_width_m: 1               # Table I: maximum crack width, m
  min_width_m: 0.1             # narrowest crack, m
  fork_min_deg: 20             # forked cracks: branch angle to the stem, deg (project choice)
  fork_max_deg: 70
  min_separation_m: 5          # clearance between any two features, m
  false_count: 0               # Tables IV/V: false cracks 0, 1, 2 or 5
  count_max: -1                # > count: each episode draws its real cracks from [count, count_max]; -1 = exactly count
  false_count_max: -1          # > false_count: each episode draws its false cracks from [false_count, false_count_max]

env:
  reward:                      # Sec. IV-C
    move: -1                   # r_m, every step
    pause: 0                   # r_p, when pausing
    revisit: -1                # r_v, entering an already surveyed cell
    crack: 10                  # r_c, per newly detected crack
    new_location: 5            # r_nl, entering a new cell
    end: 20                    # r_e, survey complete
    scale: 1                   # > 0, multiplies the reward the learner receives; metrics stay unscaled
  pause_limit: 200             # Alg. 1 delta: pauses before a cell is skipped and queued for a revisit
  cell_complete_fraction: 0.98 # share of a cell's deck pixels seen unoccluded to complete it
  max_unseen_patch_m2: 4       # and no connected unseen patch of it larger than this, m^2: a standing car (9 m^2) holds the cell
  standing_speed_mps: 1.0      # a vehicle slower than this stands (a queue or a stop), m/s: the way to work goes round it
  max_steps: 5000              # episode truncation, steps
  oracle_horizon_s: 3600       # --policy oracle: traffic recorded ahead of the survey, s; past it the planner takes cells as free
  mask_vehicles: true          # drop detections on vehicles (body and shadow)
  vehicle_mask_margin_m: 0.5   # margin around a vehicle's drawn body and shadow when masking, m
  dedupe_radius_m: 2.0         # a detection this close to an earlier one is the same crack, m
  obs_window: 5                # egocentric window of the observation, cells (odd)
  obs_coarse: 4                # side of the pooled map of unfinished work, blocks

detect:
  detector: canny              # canny | cnn (Table III)
  match_tolerance_m: 2.0       # detection-to-ground-truth match distance, m
  canny:                       # Sec. III-B-1
    gaussian_sigma_px: 1.4     # smoothing, pixels
    low_threshold: 40          # hysteresis thresholds on the gradient, 0-255 scale
    high_threshold: 100
    close_px: 3                # morphological closing kernel, pixels
    min_area_px: 30            # smallest component kept, pixels
    score_threshold: 0.6       # Sec. III-B-1: edge evaluation threshold >= 0.6
    doubt_band: 0.1            # a candidate scoring in [score_threshold - doubt_band, score_threshold) gets a
                               # close-up (section closeup); 0 = no second look. In [0, score_threshold]
    doubt_edge_scale: 0.8      # the doubt pass's hysteresis thresholds: these times low/high_threshold, so a faint
                               # crack the report pass finds no edge of still gets a score. Chosen on validation
                               # surveys (seed 1000): 0.5 took ~30 close-ups a survey (19 % of its time), 0.7 ~10
    # Edge evaluation (project choices; the paper names only the threshold): a weighted geometric
    # mean of elongation, length, contrast and continuity, each in [0, 1].
    blackhat_px: 15            # black-hat window, pixels: dark structures narrower than this are contrast
    reference_contrast: 20     # mean black-hat grey level (0-255) where the contrast factor saturates
    reference_length_px: 40    # major-axis extent, pixels, where the length factor saturates
    continuity_bins: 8         # pieces along the major axis checked for darkness
    weight_elongation: 0.3     # exponents of the four factors
    weight_length: 0.2
    weight_contrast: 0.3
    weight_continuity: 0.2
  cnn:                         # Sec. III-B-2
    model: ""                  # weights file; empty = the shipped model
    tile_px: 64                # input tile side, pixels
    threshold: 0.5             # crack probability to call a whole image (a close-up, a photo) a crack
    frame_threshold: 0.9       # crack probability to report a tile of a flight frame: chosen by
                               # scripts/calibrate_cnn.sh on validation surveys (seed 3077, 2 episodes
                               # per cell; models/crack_cnn_threshold.md) as the best F2 of the thresholds
                               # within the false-report budget at every cell: 0.9 (F2 0.902; 0.7 and 0.8
                               # gave 1.5 and 2.5 false reports a survey at high density). On seed 1000,
                               # 5 episodes: recall 0.92-0.94, false reports 0.6-0.8 (0 false cracks) and 1.8 (5)
    backend: opencv_dnn        # opencv_dnn (measured 1.5x faster) | eigen: same probabilities
    doubt_band: 0.3            # a frame tile scoring in [frame_threshold - doubt_band, frame_threshold) gets a
                               # close-up (section closeup), whose tiles confirm a crack at threshold; 0 = no
                               # second look. In [0, frame_threshold]

ppo:                           # Table II; unnamed pieces follow Stable-Baselines3 / CleanRL
  hidden: [256, 256]           # two hidden layers, ReLU
  buffer: 3072                 # rollout steps per update ("relay memory size")
  minibatch: 768
  learning_rate: 1.0e-4
  anneal_lr: false             # linear decay to 0
  gamma: 0.99
  clip: 0.2
  epochs: 20
  gae_lambda: 0.95             # SB3 default
  entropy_coef: 0.0            # SB3 default
  value_coef: 0.5              # SB3 default
  value_clip: 0.0              # 0 = no value clipping
  max_grad_norm: 0.5           # global gradient-norm clip (SB3)
  adam_eps: 1.0e-5             # CleanRL
  target_kl: 0.0               # early stop of an update; 0 = off
  total_episodes: 5.0e5        # Table II
  # Learning from a teacher first (project choice; kickstarting, Schmitt et al. 2018): behaviour cloning
  # on the teacher's own surveys, then PPO with a cross-entropy to the teacher's action whose weight
  # falls linearly to 0. Off by default: the paper trains PPO from a random start.
  teacher: ""                  # the rule policy to learn from: "" (none), lawnmower, greedy or queue-aware
  bc_steps: 0                  # env steps of the teacher's surveys cloned before PPO, all ranks; 0 = no cloning
  bc_epochs: 10                # passes over them, in minibatches of `minibatch`
  kickstart_coef: 0.0          # weight of the teacher cross-entropy at PPO's first step; 0 = none
  kickstart_steps: 0           # PPO steps (all ranks) over which that weight falls to 0

limits:                        # largest size a setting may produce; each is an extent divided by a step, so a
                               # typo (1e-6 for 1e-2) would otherwise ask for terabytes. Checked where derived.
  max_raster_mb: 64            # one deck raster (texture, coverage, occupancy), MB; the paper deck's largest is
                               # the 12.6 MB texture at the camera GSD
  max_grid_cells: 1.0e6        # survey grid cells (paper: 8 x 6 = 48); every step pools all of them
  max_image_mb: 64             # one decoded image read from disk (dataset, shm_detect), MB of RGB; checked from
                               # the PNG/JPEG header before decoding (a 4096 x 4096 photo is 50 MB)

geo:                           # where a net without a projection lies, for the crack maps' WGS84 GeoJSON; a net
                               # with <location projParameter=...> (every OSM import) uses its own projection
  origin_lon_deg: 0            # deg, longitude of net point (0, 0); the shipped bridges lie nowhere, and (0, 0)
  origin_lat_deg: 0            # deg, latitude;  is GIS's usual sign of "not geo-referenced"
  heading_deg: 0               # deg clockwise from north of the net's +y axis; 0 keeps x east, y north

twin:                          # the bridge's digital twin (shm_twin, docs/twin.md)
  # Crack growth between a campaign's surveys: Paris' law with exponent 2 (exponential growth) for
  # length and width, per-crack rates log-normal about these medians (project choices, set so a
  # year's growth is a few pixels at the survey's GSD)
  width_rate_per_year: 0.5     # median width growth rate, 1/year
  length_rate_per_year: 0.15   # median length growth rate, 1/year
  rate_spread: 0.35            # sigma of ln(rate) over cracks
  new_cracks_per_year: 2       # new cracks on the whole deck, 1/year (Poisson)
  # Tracking across surveys
  gate_m: 3                    # largest gap between a detection's axis and a crack's, m
  max_angle_deg: 50            # largest heading difference of a match (pieces longer than short_m), deg
  short_m: 3                   # a piece this short has no reliable heading, m
  growing_rate_per_year: 0.1   # width rate that makes a crack "growing", 1/year
  growing_step: 0.15           # width increase since the last sighting that does, share
  partial_share: 0.6           # a sighting shorter than this share of the crack's longest is a piece
  resolvable_width_m: 0.49     # narrowest width the growth fit uses: 2.5 px at the paper's GSD, m
