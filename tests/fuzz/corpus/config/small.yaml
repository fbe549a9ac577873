seed: 7
traffic:
  density: [low, high]
  warmup_s: 30
deck:
  cell_size_m: 2.0
