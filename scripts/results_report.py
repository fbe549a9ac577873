#!/usr/bin/python3
"""Lays out results/ from the runs of scripts/make_results.sh: figures (PNG), merged data and README.md
around the tables and claims shm_report wrote.

Input: --report, shm_report's folder (tables/*.md; report.json with the table cells, the congestion
cells and the claims with their verdicts, every statistic a summary.json mean with its 95 % interval);
--runs, one folder per shm_cosim run (episodes.csv, crack maps) and per shm_train run
(learning_curve.csv), detectors.jsonl and bench_detect.jsonl, merged into data/. No statistic is
computed here and nothing is typed in by hand.
"""
import argparse
import csv
import datetime
import glob
import json
import os
import platform
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DENSITIES = ["none", "low", "medium", "high"]
DETECTORS = ["canny", "cnn"]
COLOURS = {"canny": "tab:blue", "cnn": "tab:orange"}


class Cell:
    """One sweep cell's summary (summary.json runs[]): per-episode means, each with its 95 % interval."""
    KEYS = {"reward": "mean_reward", "completion_time_s": "mean_completion_time_s"}

    def __init__(self, run):
        self.run = run

    def stat(self, column):
        key = self.KEYS.get(column, column)
        return self.run[key], self.run.get(key + "_ci95", 0.0)

    @property
    def n(self):
        return self.run["episodes"]


def load_cells(report):
    """The table cells shm_report used, by setting: fixed-count cells labelled by their cars."""
    cells = {}
    for r in report["cells"]:
        density = "cars" if r["cars"] >= 0 else r["density"]
        cells[(density, r["cars"], r["cracks"], r["false_cracks"], r["detector"], r["policy"])] = Cell(r)
    return cells


def find(cells, density="cars", cars=-1, cracks=10, false=0, detector="canny", policy="ppo"):
    return cells.get((density, cars, cracks, false, detector, policy))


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


CONGESTION_POLICIES = ["lawnmower", "greedy", "ppo"]


def congestion_figure(report, fig_dir):
    """Completion time by policy over the congestion settings; None without congestion cells."""
    runs_ = report["congestion"]
    if not runs_:
        return None
    by = {(r["density"], r["incidents"], r["policy"]): r for r in runs_}
    settings = list(dict.fromkeys((r["density"], r["incidents"]) for r in runs_))  # shm_report's table order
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
    return "congestion_time.png"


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
    p.add_argument("--report", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--root", required=True)
    for k in ["episodes", "random-episodes", "train-steps", "eval-seed", "train-seed", "wall-seconds", "jobs"]:
        p.add_argument("--" + k, type=int, required=True)
    a = p.parse_args()
    for d in ["tables", "figures", "data", "data/learning_curves"]:
        os.makedirs(os.path.join(a.out, d), exist_ok=True)

    with open(os.path.join(a.report, "report.json")) as f:
        report = json.load(f)
    cells = load_cells(report)
    if not cells:
        raise SystemExit(f"results_report.py: no table cells in {a.report}/report.json")
    tables = {}
    for path in sorted(glob.glob(os.path.join(a.report, "tables", "*.md"))):
        with open(path) as f:
            tables[os.path.basename(path)] = f.read()
        shutil.copy(path, os.path.join(a.out, "tables"))
    cong_table = tables.get("congestion.md", "")
    claim_rows = [(c["claim"], c["measured"], c["verdict"], c["why"]) for c in report["claims"]]
    with open(os.path.join(a.out, "data", "claims.json"), "w") as f:
        json.dump(report["claims"], f, indent=1)

    fig_dir = os.path.join(a.out, "figures")
    figs = {"convergence": convergence_figures(cells, a.runs, fig_dir), "schemes": scheme_figure(cells, fig_dir),
            "density": density_figure(cells, fig_dir), "ppo": ppo_lawnmower_figure(cells, fig_dir),
            "shipped": shipped_training_figure(a.root, fig_dir)}
    cong_fig = congestion_figure(report, fig_dir)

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
