# The shipped highway bridge (sumo_scenarios/highway_bridge): 800 m long, 33 m wide, two carriageways
# of three lanes plus shoulders. The paper's 100 m footprint would make the deck a single strip of
# cells, so the UAV flies lower with the same 90 degree field of view: an 11 m footprint gives a grid
# of 73 x 3 cells across the carriageways.
net: sumo_scenarios/highway_bridge/highway_bridge.net.xml

uav:
  altitude_m: 5.5              # m; with scan_range_m 11 this keeps the paper's 90 degree field of view
  scan_range_m: 11             # m; 33 m deck / 3 cells across
  max_speed_mps: 22            # m/s; a move of one 11 m cell takes 0.5 s, one SUMO step

cracks:
  max_length_m: 6              # m; scaled with the footprint so a crack fits a few cells
  max_width_m: 0.1             # m; at 11 m / 512 px a 0.1 m crack is about 5 pixels wide
  min_length_m: 1              # m
  min_separation_m: 2          # m
