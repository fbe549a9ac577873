#!/usr/bin/python3
"""Turns the runs of scripts/make_results.sh into results/: tables (Markdown), figures (PNG), merged
data and README.md, with the paper's claims checked against what was measured.

Input (--runs): one folder per shm_cosim run (summary.json, episodes.csv, crack maps), one per
shm_train run (learning_curve.csv), detectors.jsonl (shm_detect) and bench_detect.jsonl (shm_bench).
Every figure in the output is computed here from those files; nothing is typed in by hand.
"""
import argparse
import csv
import datetime
import glob
import json
import math
import os
import platform
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DENSITIES = ["none", "low", "medium", "high"]
FALSE_CRACKS = [0, 1, 2, 5]
DETECTORS = ["canny", "cnn"]
COLOURS = {"canny": "tab:blue", "cnn": "tab:orange"}
# Two-sided 95 % Student t quantiles by degrees of freedom (as experiment::meanCi uses).
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
       2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def mean_ci(xs):
    """Mean and the half-width of its 95 % interval; 0 for a single value."""
    n = len(xs)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(xs) / n
    if n < 2:
        return m, 0.0
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    t = T95[n - 2] if n - 2 < len(T95) else 1.960
    return m, t * sd / math.sqrt(n)


class Cell:
    """All episodes of one setting: density, cars, cracks, false cracks, detector, policy."""

    def __init__(self, key, rows):
        self.key = key
        self.rows = rows

    def stat(self, column):
        return mean_ci([float(r[column]) for r in self.rows])

    @property
    def n(self):
        return len(self.rows)

    def detection_rate(self):
        return mean_ci([float(r["cracks_detected"]) / max(1.0, float(r["cracks_total"])) for r in self.rows])


def load_cells(runs):
    cells = {}
    for path in sorted(glob.glob(os.path.join(runs, "*", "episodes.csv"))):
        # The video's episode repeats a table cell's; the congestion runs have a table of their own.
        if os.path.basename(os.path.dirname(path)) == "video" or os.path.basename(os.path.dirname(path)).startswith("congestion"):
            continue
        with open(path) as f:
            for r in csv.DictReader(f):
                cars = int(r["cars"])
                # Fixed-count cells are labelled by their cars; live-traffic cells by density.
                density = "cars" if cars >= 0 else r["density"]
                key = (density, cars, int(r["cracks"]), int(r["false_cracks"]), r["detector"], r["policy"])
                cells.setdefault(key, []).append(r)
    return {k: Cell(k, v) for k, v in cells.items()}


def find(cells, density="cars", cars=-1, cracks=10, false=0, detector="canny", policy="ppo"):
    return cells.get((density, cars, cracks, false, detector, policy))


def fmt(m, h, digits=1):
    if m is None or math.isnan(m):
        return "-"
    return f"{m:.{digits}f} ± {h:.{digits}f}"


def scheme_table(cells, detector, rows_axis, title):
    """Tables IV/V in the paper's format, over cars (rows_axis 'cars') or density."""
    lines = [f"**{title}**", "",
             "| false cracks | " + ("cars" if rows_axis == "cars" else "density") +
             " | episodes | average reward | completion time (% of reference) | completion time s | "
             "cracks detected / total | false detections | pauses | skips |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    ref = find(cells, "cars", 0, 10, 0, detector) if rows_axis == "cars" else find(cells, "none", -1, 10, 0, detector)
    ref_t = ref.stat("completion_time_s")[0] if ref else float("nan")
    for false in FALSE_CRACKS:
        for v in ([0, 2] if rows_axis == "cars" else DENSITIES):
            c = find(cells, "cars", v, 10, false, detector) if rows_axis == "cars" else find(cells, v, -1, 10, false, detector)
            if not c:
                continue
            t, th = c.stat("completion_time_s")
            det, _ = c.stat("cracks_detected")
            tot, _ = c.stat("cracks_total")
            lines.append(f"| {false} | {v} | {c.n} | {fmt(*c.stat('reward'))} | {fmt(100 * t / ref_t, 100 * th / ref_t)} | "
                         f"{fmt(t, th)} | {det:.1f} / {tot:.0f} | {fmt(*c.stat('false_detections'))} | "
                         f"{fmt(*c.stat('pauses'))} | {fmt(*c.stat('skips'))} |")
    lines += ["", "Reference (100 %): false cracks 0, " + ("cars 0" if rows_axis == "cars" else "density none") +
              f", {ref_t:.1f} s. Intervals are 95 % Student t over episodes; the relative time's interval "
              "treats the reference as exact."]
    return "\n".join(lines) + "\n"


def policies_table(cells):
    lines = ["| density | detector | policy | episodes | reward | completion time s | cracks detected / total | "
             "false detections | coverage | pauses | skips | vehicles on deck |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for dens in DENSITIES:
        for det in DETECTORS:
            for pol in ["ppo", "lawnmower", "random"]:
                c = find(cells, dens, -1, 10, 0, det, pol)
                if not c:
                    continue
                d, _ = c.stat("cracks_detected")
                tot, _ = c.stat("cracks_total")
                lines.append(f"| {dens} | {det} | {pol} | {c.n} | {fmt(*c.stat('reward'))} | {fmt(*c.stat('completion_time_s'))} | "
                             f"{d:.1f} / {tot:.0f} | {fmt(*c.stat('false_detections'))} | {c.stat('coverage')[0]:.3f} | "
                             f"{fmt(*c.stat('pauses'))} | {fmt(*c.stat('skips'))} | {c.stat('mean_vehicles_on_deck')[0]:.0f} |")
    return "\n".join(lines) + "\n"


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip().startswith("{")]


def detectors_table(runs):
    evals = {e["detector"]: e for e in read_jsonl(os.path.join(runs, "detectors.jsonl"))}
    bench = {b["name"]: b for b in read_jsonl(os.path.join(runs, "bench_detect.jsonl"))}
    lines = ["| detector | ms per 512 x 512 frame (1 core) | paper ms per image | close-up accuracy | precision | recall | "
             "F1 | paper accuracy | held-out images | crack recall on rendered frames | false detections per frame |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    paper = {"canny": (22, 0.87), "cnn": (60, 0.996)}
    out = {}
    for d in DETECTORS:
        e = evals.get(d, {})
        ms = bench.get(f"{d}_frame_ms", {}).get("value", float("nan"))
        recall = bench.get(f"{d}_frame_crack_recall", {}).get("value", float("nan"))
        falses = bench.get(f"{d}_frame_false_detections", {}).get("value", float("nan"))
        out[d] = {"ms": ms, "accuracy": e.get("accuracy", float("nan"))}
        lines.append(f"| {d} | {ms:.2f} | {paper[d][0]} | {e.get('accuracy', float('nan')):.3f} | {e.get('precision', float('nan')):.3f} | "
                     f"{e.get('recall', float('nan')):.3f} | {e.get('f1', float('nan')):.3f} | {paper[d][1]} | {e.get('images', 0)} | "
                     f"{recall:.3f} | {falses:.2f} |")
    return "\n".join(lines) + "\n", out


def read_curve(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    steps = [int(r["steps"]) for r in rows]
    key = "mean_episode_reward" if rows and "mean_episode_reward" in rows[0] else "mean_reward"
    rewards = [float(r[key]) if r[key] not in ("", "nan", "-nan") else float("nan") for r in rows]
    times = [float(r.get("mean_completion_time_s", "nan") or "nan") for r in rows]
    return steps, rewards, times


def convergence_figures(cells, runs, fig_dir):
    names = []
    for cracks in [5, 10]:
        for cars in [0, 2]:
            fig, ax = plt.subplots(figsize=(6, 4))
            for det in DETECTORS:
                path = os.path.join(runs, f"train_{det}_cracks{cracks}_cars{cars}", "learning_curve.csv")
                if os.path.exists(path):
                    steps, rewards, _ = read_curve(path)
                    ax.plot(steps, rewards, color=COLOURS[det], marker="o", ms=3, label=f"PPO, {det}")
                rnd = find(cells, "cars", cars, cracks, 0, det, "random")
                if rnd:
                    m, h = rnd.stat("reward")
                    ax.axhline(m, color=COLOURS[det], ls="--", lw=1, label=f"random, {det} ({rnd.n} episodes)")
                    ax.axhspan(m - h, m + h, color=COLOURS[det], alpha=0.1)
            ax.set_xlabel("training steps")
            ax.set_ylabel("mean episode reward (last 100 episodes)")
            ax.set_title(f"Reward convergence: {cracks} cracks, {cars} cars")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
            name = f"reward_convergence_cracks{cracks}_cars{cars}.png"
            fig.tight_layout()
            fig.savefig(os.path.join(fig_dir, name), dpi=110)
            plt.close(fig)
            names.append(name)
    return names


def scheme_figure(cells, fig_dir):
    """The paper's Fig. 9: detected against total cracks and completion time per scheme."""
    labels, det, tot, t, th = [], [], [], [], []
    for cars in [0, 2]:
        for pol in ["ppo", "random"]:
            for d in DETECTORS:
                c = find(cells, "cars", cars, 10, 0, d, pol)
                if not c:
                    continue
                labels.append(f"{pol}\n{d}\n{cars} cars")
                det.append(c.stat("cracks_detected")[0])
                tot.append(c.stat("cracks_total")[0])
                m, h = c.stat("completion_time_s")
                t.append(m)
                th.append(h)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    x = range(len(labels))
    a.bar([i - 0.2 for i in x], tot, 0.4, label="total", color="lightgray")
    a.bar([i + 0.2 for i in x], det, 0.4, label="detected", color="tab:green")
    a.set_xticks(list(x), labels, fontsize=7)
    a.set_ylabel("cracks per episode")
    a.set_ylim(0, 1.25 * max(tot + [1]))
    a.legend(loc="upper center", ncol=2, fontsize=8)
    a.set_title("Detected vs total cracks (10 cracks, no false cracks)")
    b.bar(list(x), t, yerr=th, color=[COLOURS[l.split("\n")[1]] for l in labels], capsize=3)
    b.set_xticks(list(x), labels, fontsize=7)
    b.set_ylabel("task completion time, s")
    b.set_yscale("log")
    b.set_title("Task completion time (95 % CI)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "schemes_detection_and_time.png"), dpi=110)
    plt.close(fig)
    return "schemes_detection_and_time.png"


def density_figure(cells, fig_dir):
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for col, (column, label) in enumerate([("completion_time_s", "task completion time, s"), ("pauses", "pauses per episode"),
                                           ("skips", "skips per episode")]):
        ax = axes[col]
        means = []
        for pol, style in [("ppo", "-o"), ("lawnmower", "-s"), ("random", ":^")]:
            for d in DETECTORS:
                pts = [(i, find(cells, dens, -1, 10, 0, d, pol)) for i, dens in enumerate(DENSITIES)]
                pts = [(i, c.stat(column)) for i, c in pts if c]
                means += [p[1][0] for p in pts]
                if pts:
                    ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[p[1][1] for p in pts], fmt=style,
                                color=COLOURS[d], capsize=3, label=f"{pol}, {d}", alpha=0.9 if pol != "random" else 0.5)
        ax.set_xticks(range(len(DENSITIES)), DENSITIES)
        ax.set_xlabel("traffic density")
        ax.set_ylabel(label)
        if means and min(means) > 0 and max(means) / min(means) > 5:  # random flights take ten times the planned ones
            ax.set_yscale("log", nonpositive="clip")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Against traffic density (10 cracks, no false cracks; 95 % CI)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "density_time_pauses_skips.png"), dpi=110)
    plt.close(fig)
    return "density_time_pauses_skips.png"


def ppo_lawnmower_figure(cells, fig_dir):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for col, (column, label) in enumerate([("reward", "episode reward"), ("completion_time_s", "task completion time, s")]):
        ax = axes[col]
        k = 0
        for d in DETECTORS:
            for pol, hatch in [("ppo", ""), ("lawnmower", "//")]:
                xs, ms, hs = [], [], []
                for i, dens in enumerate(DENSITIES):
                    c = find(cells, dens, -1, 10, 0, d, pol)
                    if c:
                        m, h = c.stat(column)
                        xs.append(i + (k - 1.5) * 0.2)
                        ms.append(m)
                        hs.append(h)
                ax.bar(xs, ms, 0.2, yerr=hs, capsize=2, color=COLOURS[d], hatch=hatch, edgecolor="black", lw=0.5,
                       label=f"{pol}, {d}")
                k += 1
        ax.set_xticks(range(len(DENSITIES)), DENSITIES)
        ax.set_xlabel("traffic density")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, axis="y")
    axes[0].legend(fontsize=8)
    fig.suptitle("PPO policy against the lawnmower plan (10 cracks, no false cracks; 95 % CI)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "ppo_vs_lawnmower.png"), dpi=110)
    plt.close(fig)
    return "ppo_vs_lawnmower.png"


def shipped_training_figure(root, fig_dir):
    path = os.path.join(root, "models", "ppo_bridge", "learning_curve.csv")
    if not os.path.exists(path):
        return None
    steps, rewards, times = read_curve(path)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.plot(steps, rewards, color="tab:blue")
    a.set_xlabel("training steps")
    a.set_ylabel("mean episode reward (last 100 episodes)")
    b.plot(steps, times, color="tab:red")
    b.set_xlabel("training steps")
    b.set_ylabel("mean task completion time, s")
    for ax in (a, b):
        ax.grid(alpha=0.3)
    fig.suptitle("Training of the shipped policy (models/ppo_bridge.shmnn, high density, Canny)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "shipped_policy_training.png"), dpi=110)
    plt.close(fig)
    return "shipped_policy_training.png"


def pairs(cells, policy="ppo"):
    """Canny/CNN cell pairs of the same setting, for the detector claims."""
    out = []
    for key, c in cells.items():
        if key[4] == "canny" and key[5] == policy:
            other = cells.get(key[:4] + ("cnn", policy))
            if other:
                out.append((key, c, other))
    return sorted(out)


def separated(a, b):
    """Whether two (mean, half) intervals do not overlap."""
    return abs(a[0] - b[0]) > a[1] + b[1]


def setting(key):
    return (f"{key[1]} cars" if key[0] == "cars" else f"density {key[0]}") + f", {key[2]} cracks, {key[3]} false"


def claims(cells):
    rows = []
    ps = pairs(cells)
    if ps:
        red = [(1 - c.stat("completion_time_s")[0] / o.stat("completion_time_s")[0], k, c, o) for k, c, o in ps]
        sep = [r for r in red if separated(r[2].stat("completion_time_s"), r[3].stat("completion_time_s"))]
        median = sorted(r[0] for r in red)[len(red) // 2]
        best = max(sep, key=lambda r: r[0]) if sep else None
        rows.append(("Canny up to 40 % lower task completion time than CNN",
                     f"median reduction {100 * median:.1f} % over {len(red)} settings; intervals separate in {len(sep)}"
                     + (f", the largest of those {100 * best[0]:.1f} % ({setting(best[1])})" if best else ""),
                     "holds" if best and best[0] >= 0.3 else "does not hold",
                     "Task completion time is simulated flight and pause time: a move takes cell / speed, a pause one SUMO "
                     "step. A detector's compute time does not enter it, so the detectors differ only through what the policy "
                     "does with their reports (the crack channel of the observation)."))
        gain = [(c2.detection_rate()[0] - c1.detection_rate()[0], k, c1, c2) for k, c1, c2 in ps]
        best = max(gain, key=lambda r: r[0])
        rows.append(("CNN up to 12 % better damage detection",
                     f"largest gain {100 * best[0]:+.1f} points of cracks found ({setting(best[1])}: Canny "
                     f"{100 * best[2].detection_rate()[0]:.0f} %, CNN {100 * best[3].detection_rate()[0]:.0f} %)",
                     "holds" if best[0] > 0 else "does not hold",
                     "Detection is counted against the ground truth (a report within the match tolerance of a real crack). "
                     "The columns 'false detections' show the price each detector pays for its recall."))
        ratio = [(o.stat("reward")[0] / c.stat("reward")[0] if c.stat("reward")[0] > 0 else float("nan"), k) for k, c, o in ps]
        ratio = [r for r in ratio if not math.isnan(r[0])]
        if ratio:
            best = max(ratio)
            rows.append(("CNN 1.8x the reward of Canny", f"largest ratio {best[0]:.2f}x ({setting(best[1])})",
                         "holds" if best[0] >= 1.8 else ("in kind (CNN higher)" if best[0] > 1 else "does not hold"),
                         "The reward pays r_c = +10 for every new report, true or false (a UAV cannot know the truth), so a "
                         "detector's reward follows how much it reports."))
    higher, beat, total = 0, 0, 0
    for key, c in cells.items():
        if key[5] != "ppo":
            continue
        r = cells.get(key[:5] + ("random",))
        if r:
            total += 1
            higher += c.stat("reward")[0] > r.stat("reward")[0]
            beat += c.stat("reward")[0] > r.stat("reward")[0] and separated(c.stat("reward"), r.stat("reward"))
    ppo_rows = [r for key, c in cells.items() if key[5] == "ppo" for r in c.rows]
    circled = sum(r["truncated"] == "1" for r in ppo_rows)
    if total:
        rows.append(("PPO beats a random policy",
                     f"PPO's mean reward higher in {higher} of {total} settings, with separated intervals in {beat} "
                     f"(a random cell has few, widely spread episodes); {circled} of {len(ppo_rows)} PPO episodes ran "
                     "into env.max_steps",
                     "holds" if beat == total else ("mostly, in the means" if higher >= 0.75 * total else "does not hold"),
                     "Random flight revisits cells many times (r_v = -1 and r_m = -1 per step) before the deck is complete. "
                     "The greedy policy can circle where its observation repeats, which costs a whole episode of moves; "
                     "it was trained at high density only."))
    worst, n = 0.0, 0
    for dens in DENSITIES:
        for d in DETECTORS:
            p, l = find(cells, dens, -1, 10, 0, d, "ppo"), find(cells, dens, -1, 10, 0, d, "lawnmower")
            if p and l:
                n += 1
                worst = max(worst, p.stat("completion_time_s")[0] / l.stat("completion_time_s")[0])
    if n:
        rows.append(("(this tool's target) PPO completion time at most 1.3x the lawnmower's",
                     f"largest ratio {worst:.2f}x over {n} density/detector settings", "holds" if worst <= 1.3 else "does not hold",
                     "The lawnmower flies the serpentine sweep (n - 1 moves on an n-cell grid, the lower bound) and waits where "
                     "Alg. 1 makes it; the policy must learn a sweep from the egocentric observation."))
    return rows


CONGESTION_POLICIES = ["lawnmower", "greedy", "ppo"]


def congestion(runs, fig_dir):
    """The congestion table (density x incidents x policy) from the congestion runs' summary.json, its figure
    and Alg. 1's claims checked against it. Returns (table, figure or None, claim rows)."""
    runs_ = []
    for path in sorted(glob.glob(os.path.join(runs, "congestion*", "summary.json"))):
        with open(path) as f:
            runs_ += json.load(f)["runs"]
    if not runs_:
        return "", None, []
    by = {(r["density"], r["incidents"], r["policy"]): r for r in runs_}
    settings = sorted({(r["density"], r["incidents"]) for r in runs_}, key=lambda k: (DENSITIES + ["jam"]).index(k[0]) * 100 + k[1])
    md = ["| density | incidents | policy | episodes | completion time s (95 % CI) | x lawnmower | pauses | skips | revisits "
          "| cells revisited | cells given up | cracks found | truncated |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for dens, inc in settings:
        base = by.get((dens, inc, "lawnmower"))
        for pol in CONGESTION_POLICIES:
            r = by.get((dens, inc, pol))
            if not r:
                continue
            ratio = f"{r['mean_completion_time_s'] / base['mean_completion_time_s']:.2f}" if base else "-"
            md.append(f"| {dens} | {inc} | {pol} | {r['episodes']} | {r['mean_completion_time_s']:.1f} ± "
                      f"{r['mean_completion_time_s_ci95']:.1f} | {ratio} | {r['pauses']:.1f} | {r['skips']:.1f} | "
                      f"{r['revisits']:.1f} | {r['cells_revisited']:.1f} | {r['cells_given_up']:.1f} | "
                      f"{r['cracks_detected']:.1f} / {r['cracks_total']:.0f} | {1 - r['completed_fraction']:.2f} |")
    table = "\n".join(md) + "\n"

    fig, ax = plt.subplots(figsize=(9, 4))
    width = 0.8 / len(CONGESTION_POLICIES)
    for j, pol in enumerate(CONGESTION_POLICIES):
        xs, ys, es = [], [], []
        for i, k in enumerate(settings):
            r = by.get(k + (pol,))
            if r:
                xs.append(i + (j - 1) * width)
                ys.append(r["mean_completion_time_s"])
                es.append(r["mean_completion_time_s_ci95"])
        ax.bar(xs, ys, width, yerr=es, capsize=3, label=pol)
    ax.set_xticks(range(len(settings)), [f"{d}, {i} incidents" for d, i in settings])
    ax.set_ylabel("task completion time, s")
    ax.grid(alpha=0.3, axis="y")
    ax.legend()
    fig.suptitle("Standing traffic: completion time by policy (Canny; 95 % CI)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "congestion_time.png"), dpi=110)
    plt.close(fig)

    rows = []
    mower = [by[k + ("lawnmower",)] for k in settings if k + ("lawnmower",) in by]
    if mower:
        skipped = [r for r in mower if r["skips"] > 0]
        rows.append(("Alg. 1: the UAV pauses while traffic covers an unfinished cell and skips it after delta pauses",
                     f"lawnmower: pauses {min(r['pauses'] for r in mower):.0f}-{max(r['pauses'] for r in mower):.0f} and skips "
                     f"{min(r['skips'] for r in mower):.1f}-{max(r['skips'] for r in mower):.1f} per episode over "
                     f"{len(mower)} congested settings", "holds" if len(skipped) == len(mower) else "in part",
                     "Standing queues (density jam: a signal at every deck exit; incidents: a vehicle stopped in its lane) "
                     "hold a cell for longer than delta pauses, which free-flowing traffic never does."))
        back = sum(r["cells_revisited"] for r in mower)
        lost = sum(r["cells_given_up"] for r in mower)
        rows.append(("Alg. 1: a skipped cell is surveyed later",
                     f"lawnmower: {back:.1f} cells per episode completed on a revisit, {lost:.1f} given up (still blocked on "
                     "the revisit), summed over the settings", "holds" if back > 0 else "does not hold",
                     "This tool's rule for a cell still blocked on its revisit: wait delta pauses again, then give it up "
                     "(reported as not inspected because of traffic), so the survey ends."))
    ppo = [(k, by[k + ("ppo",)], by[k + ("lawnmower",)]) for k in settings if k + ("ppo",) in by and k + ("lawnmower",) in by]
    if ppo:
        ratios = [p["mean_completion_time_s"] / m["mean_completion_time_s"] for _, p, m in ppo]
        rows.append(("(this tool's target) under standing traffic PPO takes at most 0.85x the lawnmower's time",
                     ", ".join(f"{k[0]}+{k[1]} incidents {q:.2f}x" for (k, _, _), q in zip(ppo, ratios)),
                     "holds" if max(ratios) <= 0.85 else ("in part" if min(ratios) <= 0.85 else "does not hold"),
                     "A policy can leave a queued cell for later and come back when the queue has moved on; the lawnmower "
                     "waits wherever its sweep meets a queue."))
    return table, "congestion_time.png", rows


def miss_reasons_table(runs):
    """Why real cracks were missed over the Tables IV/V cells: per survey, the mean count per reason of each
    crack map's misses (summary.json's miss_reasons; they add up to the cracks not found)."""
    rows = []
    for path in sorted(glob.glob(os.path.join(runs, "cars_*_ppo_cars*", "summary.json"))):
        with open(path) as f:
            rows += json.load(f)["runs"]
    if not rows:
        return ""
    reasons = sorted(rows[0]["miss_reasons"])
    lines = ["| detector | cars | false cracks | found / real | recall | " + " | ".join(r.replace("_", " ") for r in reasons) + " |",
             "|---|---|---|---|---|" + "---|" * len(reasons)]
    for r in sorted(rows, key=lambda r: (r["detector"], r["cars"], r["false_cracks"])):
        lines.append(f"| {r['detector']} | {r['cars']} | {r['false_cracks']} | {r['cracks_detected']:.1f} / {r['cracks_total']:.0f} | "
                     f"{r['detection_recall']:.2f} ± {r['detection_recall_ci95']:.2f} | " +
                     " | ".join(f"{r['miss_reasons'][k]:.1f}" for k in reasons) + " |")
    return "\n".join(lines) + "\n"


def machine():
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    mem = "?"
    try:
        with open("/proc/meminfo") as f:
            mem = f"{int(f.readline().split()[1]) / 2 ** 20:.0f} GiB"
    except OSError:
        pass
    osname = platform.platform()
    try:
        with open("/etc/os-release") as f:
            osname = next(line.split("=", 1)[1].strip().strip('"') for line in f if line.startswith("PRETTY_NAME"))
    except (OSError, StopIteration):
        pass
    return f"{cpu}, {os.cpu_count()} cores, {mem} RAM, {osname}"


def git_commit(root):
    try:
        return subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--runs", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--root", required=True)
    for k in ["episodes", "random-episodes", "train-steps", "eval-seed", "train-seed", "wall-seconds", "jobs"]:
        p.add_argument("--" + k, type=int, required=True)
    a = p.parse_args()
    for d in ["tables", "figures", "data", "data/learning_curves"]:
        os.makedirs(os.path.join(a.out, d), exist_ok=True)

    cells = load_cells(a.runs)
    if not cells:
        raise SystemExit(f"results_report.py: no episodes.csv under {a.runs}")
    tables = {}
    tables["table3_detectors.md"], det = detectors_table(a.runs)
    tables["table4_canny_false_cracks_x_cars.md"] = scheme_table(cells, "canny", "cars", "Table IV: Canny, 10 cracks, PPO policy")
    tables["table5_cnn_false_cracks_x_cars.md"] = scheme_table(cells, "cnn", "cars", "Table V: CNN, 10 cracks, PPO policy")
    tables["density_canny_false_cracks_x_density.md"] = scheme_table(cells, "canny", "density",
                                                                     "Canny, 10 cracks, PPO policy, live traffic")
    tables["density_cnn_false_cracks_x_density.md"] = scheme_table(cells, "cnn", "density", "CNN, 10 cracks, PPO policy, live traffic")
    tables["policies_by_density.md"] = policies_table(cells)
    tables["miss_reasons.md"] = miss_reasons_table(a.runs)
    for name, text in tables.items():
        with open(os.path.join(a.out, "tables", name), "w") as f:
            f.write(text)

    fig_dir = os.path.join(a.out, "figures")
    figs = {"convergence": convergence_figures(cells, a.runs, fig_dir), "schemes": scheme_figure(cells, fig_dir),
            "density": density_figure(cells, fig_dir), "ppo": ppo_lawnmower_figure(cells, fig_dir),
            "shipped": shipped_training_figure(a.root, fig_dir)}

    # Merged data: every episode, every run summary, every learning curve, the detector figures.
    header, rows = None, []
    for path in sorted(glob.glob(os.path.join(a.runs, "*", "episodes.csv"))):
        if os.path.basename(os.path.dirname(path)) == "video":
            continue
        with open(path) as f:
            r = list(csv.reader(f))
            header = r[0]
            rows += r[1:]
    with open(os.path.join(a.out, "data", "episodes.csv"), "w", newline="") as f:
        csv.writer(f).writerows([header] + rows)
    summaries = []
    for path in sorted(glob.glob(os.path.join(a.runs, "*", "summary.json"))):
        with open(path) as f:
            summaries += json.load(f)["runs"]
    with open(os.path.join(a.out, "data", "runs.json"), "w") as f:
        json.dump({"runs": summaries}, f, indent=1)
    for path in sorted(glob.glob(os.path.join(a.runs, "train_*", "learning_curve.csv"))):
        shutil.copy(path, os.path.join(a.out, "data", "learning_curves", os.path.basename(os.path.dirname(path)) + ".csv"))
    for name in ["detectors.jsonl", "bench_detect.jsonl"]:
        if os.path.exists(os.path.join(a.runs, name)):
            shutil.copy(os.path.join(a.runs, name), os.path.join(a.out, "data", name))
    video = os.path.join(a.runs, "video", "episode.mp4")
    if os.path.exists(video):
        shutil.copy(video, os.path.join(a.out, "episode.mp4"))
    maps = sorted(glob.glob(os.path.join(a.runs, "video", "*", "crack_map", "crack_map.png")))
    if maps:
        shutil.copy(maps[0], os.path.join(a.out, "crack_map.png"))

    claim_rows = claims(cells)
    cong_table, cong_fig, cong_claims = congestion(a.runs, fig_dir)
    claim_rows += cong_claims
    if cong_table:
        with open(os.path.join(a.out, "tables", "congestion.md"), "w") as f:
            f.write(cong_table)
    with open(os.path.join(a.out, "data", "claims.json"), "w") as f:
        json.dump([dict(zip(["claim", "measured", "verdict", "why"], r)) for r in claim_rows], f, indent=1)

    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    md = ["# Results", "",
          "Everything in this folder except `benchmarks.*` (`scripts/bench.sh`) is written by one command, "
          "`scripts/make_results.sh` (about "
          f"{a.wall_seconds // 60} minutes here, {a.jobs} parallel processes). Do not edit it by hand.", "",
          f"- Machine: {machine()}.",
          f"- Made {now} from commit {git_commit(a.root)}.",
          f"- Evaluation: master seed {a.eval_seed}; episode i has the same seed (the same deck, cracks and traffic start) "
          f"in every cell. {a.episodes} episodes per PPO and lawnmower cell, {a.random_episodes} per random cell (random "
          "episodes are about ten times longer).",
          f"- Training: the shipped policy `models/ppo_bridge.shmnn` (`scripts/train_ppo.sh`, seed 1) flies every PPO cell; "
          f"the reward-convergence runs train {a.train_steps} steps each from seed {a.train_seed} "
          "(`shm_train --config configs/ppo_train.yaml`). Training and evaluation seeds differ.",
          "- Every interval is a 95 % Student t interval over episodes. 'Completion time' is simulated seconds until every "
          "surveyable cell is complete (or the episode's end at env.max_steps).",
          "- The shipped bridge: 800 m x 600 m, 8 x 6 cells of 100 m, six two-way roads; cars = a fixed count of vehicles "
          "kept on the deck; densities are SUMO flows of 0 / 300 / 900 / 1800 veh/h per lane.", ""]
    if os.path.exists(os.path.join(a.root, "results", "benchmarks.md")):
        md += ["Performance figures (`scripts/bench.sh`): [benchmarks.md](benchmarks.md).", ""]
    md += ["## The paper's claims against this tool", "", "| claim | measured here | verdict | why |", "|---|---|---|---|"]
    md += [f"| {c} | {m} | **{v}** | {w} |" for c, m, v, w in claim_rows]
    md += ["", "## Table III: detectors", "",
           "Accuracy on held-out synthetic close-ups (`shm_train_cnn --make-dataset ... --seed 90001`, a seed never trained "
           "on; false cracks among the negatives) by `shm_detect`; time per frame and the frame figures by `shm_bench`.", "",
           tables["table3_detectors.md"], "## Tables IV and V: false cracks x cars", "",
           tables["table4_canny_false_cracks_x_cars.md"], tables["table5_cnn_false_cracks_x_cars.md"],
           "Why the cracks were missed in those cells (`misses.csv` of each crack map; per survey, the mean count per "
           "reason, which add up to the cracks not found):", "", tables["miss_reasons.md"],
           "## The same tables over traffic density", "",
           tables["density_canny_false_cracks_x_density.md"], tables["density_cnn_false_cracks_x_density.md"],
           "## Policies by density (10 cracks, no false cracks)", "", tables["policies_by_density.md"], "## Figures", "",
           "Reward convergence (the paper's Figs. 5-8): PPO trained with each detector in the loop, against the random "
           "policy's mean reward (dashed, with its interval).", ""]
    md += [f"![{n}](figures/{n})" for n in figs["convergence"]]
    if cong_table:
        md += ["", "## Congestion: standing queues and incidents", "",
               "`shm_cosim --policy lawnmower,greedy,ppo --density high,jam --incidents 0,2` (5 cracks, Canny): density jam "
               "puts a signal at every deck exit, an incident stops a vehicle in a deck lane for 60-300 s.", "",
               cong_table, f"![congestion](figures/{cong_fig})", ""]
    md += ["", "Detected against total cracks and task completion time per scheme (the paper's Fig. 9):", "",
           f"![schemes](figures/{figs['schemes']})", "", "Completion time, pauses and skips against traffic density:", "",
           f"![density](figures/{figs['density']})", "", "The PPO policy against the lawnmower plan:", "",
           f"![ppo](figures/{figs['ppo']})", ""]
    if figs["shipped"]:
        md += ["Training of the shipped policy (`models/ppo_bridge/learning_curve.csv`):", "", f"![shipped](figures/{figs['shipped']})", ""]
    jobs = os.path.join(a.runs, "jobs.tsv")
    if os.path.exists(jobs):
        work = os.path.dirname(os.path.abspath(a.runs))
        md += ["## Commands", "", "Every run `scripts/make_results.sh` started (`$WORK` is its scratch folder, paths relative to "
               "the repository):", "", "```"]
        with open(jobs) as f:
            for line in f:
                name, _, cmd = line.rstrip("\n").split("\t", 2)
                cmd = " ".join(cmd.replace(work, "$WORK").replace(a.root + "/", "").split())
                md += [f"# {name}", cmd]
        md += ["```", ""]
    md += ["## Video and crack map", "",
           "`episode.mp4`: the first episode of `shm_cosim --policy ppo --detector canny --cracks 10 --density high --record`; "
           "`crack_map.png`: its crack map as the UAV reports it (detections on the deck, true and false).", "",
           "![crack map](crack_map.png)", "",
           "## Data", "", "`data/episodes.csv` (every episode), `data/runs.json` (every cell's summary), "
           "`data/learning_curves/` (the convergence runs), `data/detectors.jsonl` and `data/bench_detect.jsonl` "
           "(Table III), `data/claims.json`.", ""]
    with open(os.path.join(a.out, "README.md"), "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
