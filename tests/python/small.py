"""The small, SUMO-free env the Python tests share: no traffic, a 64 px camera, a short step limit."""
SMALL = dict(traffic__backend="none", camera__frame_px=64, env__max_steps=40)
