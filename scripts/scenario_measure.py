#!/usr/bin/python3
"""Measure vehicles on the bridge edges of a shipped scenario at steady state.

usage: scenario_measure.py SCENARIO_DIR NAME [DENSITY ...]
Runs sumo (libsumo if importable, else traci) on NAME.<density>.rou.xml for each density
(default: low medium high), warms up WARMUP_S, then samples the number of vehicles on the bridge
edges every SAMPLE_S for MEASURE_S; prints one JSON line per density with mean/min/max vehicles on
the deck, the insertion backlog, teleports and collisions.
"""
import json
import os
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
try:
    import libsumo as sumo
except ImportError:  # pragma: no cover
    import traci as sumo
import sumolib  # noqa: E402

WARMUP_S = 300.0
MEASURE_S = 600.0
SAMPLE_S = 5.0
STEP_S = 0.5


def bridge_edges(net_path):
    net = sumolib.net.readNet(net_path, withInternal=False)
    return [e.getID() for e in net.getEdges()
            if e.getType() == "bridge" or e.getParam("bridge", "false").lower() == "true"]


def measure(d, name, density):
    net = os.path.join(d, name + ".net.xml")
    rou = os.path.join(d, "%s.%s.rou.xml" % (name, density))
    edges = bridge_edges(net)
    sumo.start(["sumo", "-n", net, "-r", rou, "--step-length", str(STEP_S), "--seed", "42",
                "--no-step-log", "true", "--no-warnings", "false", "--collision.action", "warn"])
    samples, teleports, collisions = [], 0, 0
    t = 0.0
    end = WARMUP_S + MEASURE_S
    next_sample = WARMUP_S
    while t < end - 1e-9:
        sumo.simulationStep()
        t = sumo.simulation.getTime()
        teleports += sumo.simulation.getStartingTeleportNumber()
        collisions += sumo.simulation.getCollidingVehiclesNumber()
        if t >= next_sample - 1e-9:
            samples.append(sum(sumo.edge.getLastStepVehicleNumber(e) for e in edges))
            next_sample += SAMPLE_S
    waiting = len(sumo.simulation.getPendingVehicles())
    sumo.close()
    return {"scenario": name, "density": density, "bridge_edges": len(edges),
            "mean_vehicles_on_deck": round(sum(samples) / len(samples), 1),
            "min": min(samples), "max": max(samples), "samples": len(samples),
            "window_s": [WARMUP_S, end], "teleports": teleports, "collisions": collisions,
            "insertion_backlog_at_end": waiting}


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: scenario_measure.py SCENARIO_DIR NAME [DENSITY ...]")
    d, name = sys.argv[1], sys.argv[2]
    for density in sys.argv[3:] or ["low", "medium", "high"]:
        print(json.dumps(measure(d, name, density)), flush=True)


if __name__ == "__main__":
    main()
