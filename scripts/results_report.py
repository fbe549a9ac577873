#!/usr/bin/python3
"""Lays out results/ from the runs of scripts/make_results.sh: figures (PNG), merged data, README.md
around the tables and claims shm_report wrote, and the headline table of the top-level README.md.

Input: --report, shm_report's folder (tables/*.md; report.json with the table cells, the congestion
cells and the claims with their verdicts, every statistic a summary.json mean with its 95 % interval);
--runs, one folder per shm_cosim run (episodes.csv, crack maps) and per shm_train run
(learning_curve.csv), detectors.jsonl and bench_detect.jsonl, merged into data/. No statistic is
computed here, and every setting named comes from the cells.

  results_report.py --report DIR --runs DIR --out DIR --root DIR --episodes N ...   # all of results/
  results_report.py --report results/data --readme README.md    # only README.md's headline table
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
from marked_block import replace_block  # noqa: E402

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def pm(run, key, digits=1):
    """'mean ± half' of a summary key and its _ci95 partner, as shm_report prints them."""
    return f"{run[key]:.{digits}f} ± {run.get(key + '_ci95', 0.0):.{digits}f}"


class Cells:
    """The table cells of report.json (summary.json runs[]) and the settings they span."""

    def __init__(self, report):
        self.runs = report["cells"]
        if not self.runs:
            raise SystemExit("results_report.py: no table cells in report.json")
        live = [r for r in self.runs if r["cars"] < 0]
        vehicles = {}
        for r in live:
            vehicles.setdefault(r["density"], []).append(r["mean_vehicles_on_deck"])
        # Densities by the traffic they put on the deck, lightest first.
        self.densities = sorted(vehicles, key=lambda d: sum(vehicles[d]) / len(vehicles[d]))
        self.detectors = sorted({r["detector"] for r in self.runs})
        self.colours = dict(zip(self.detectors, plt.rcParams["axes.prop_cycle"].by_key()["color"]))
        self.fixed_cars = sorted({r["cars"] for r in self.runs if r["cars"] >= 0})
        cracks = {r["cracks"] for r in self.runs if r["policy"] == "ppo"}
        if len(cracks) != 1:
            raise SystemExit(f"results_report.py: the PPO cells have cracks {sorted(cracks)}, the tables one value")
        self.cracks = cracks.pop()  # real cracks in the tables' cells

    def find(self, density=None, cars=-1, cracks=None, false=0, detector="canny", policy="ppo"):
        """The cell of a setting, or None; a fixed-count cell (cars >= 0) whatever its density."""
        cracks = self.cracks if cracks is None else cracks
        for r in self.runs:
            if (r["cars"], r["cracks"], r["false_cracks"], r["detector"], r["policy"]) == (cars, cracks, false, detector, policy) \
                    and (cars >= 0 or r["density"] == density):
                return r
        return None


def stat(run, key):
    return run[key], run.get(key + "_ci95", 0.0)


def save(fig, fig_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, name), dpi=110)
    plt.close(fig)
    return name


def read_curve(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    steps = [int(r["steps"]) for r in rows]
    rewards = [float(r["mean_episode_reward"]) if r["mean_episode_reward"] not in ("", "nan", "-nan") else float("nan")
               for r in rows]
    times = [float(r.get("mean_completion_time_s", "nan") or "nan") for r in rows]
    return steps, rewards, times


def convergence_figures(cells, runs, fig_dir):
    """The paper's Figs. 5-8: one per (cracks, cars) of the random fixed-count cells."""
    names = []
    for cracks, cars in sorted({(r["cracks"], r["cars"]) for r in cells.runs if r["policy"] == "random" and r["cars"] >= 0}):
        fig, ax = plt.subplots(figsize=(6, 4))
        for det in cells.detectors:
            path = os.path.join(runs, f"train_{det}_cracks{cracks}_cars{cars}", "learning_curve.csv")
            if os.path.exists(path):
                steps, rewards, _ = read_curve(path)
                ax.plot(steps, rewards, color=cells.colours[det], marker="o", ms=3, label=f"PPO, {det}")
            rnd = cells.find(cars=cars, cracks=cracks, detector=det, policy="random")
            if rnd:
                m, h = stat(rnd, "mean_reward")
                ax.axhline(m, color=cells.colours[det], ls="--", lw=1, label=f"random, {det} ({rnd['episodes']} episodes)")
                ax.axhspan(m - h, m + h, color=cells.colours[det], alpha=0.1)
        ax.set_xlabel("training steps")
        ax.set_ylabel("mean episode reward (last 100 episodes)")
        ax.set_title(f"Reward convergence: {cracks} cracks, {cars} cars")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        names.append(save(fig, fig_dir, f"reward_convergence_cracks{cracks}_cars{cars}.png"))
    return names


def scheme_figure(cells, fig_dir):
    """The paper's Fig. 9: detected against total cracks and completion time per scheme."""
    labels, det, tot, t, th, colours = [], [], [], [], [], []
    for cars in cells.fixed_cars:
        for pol in ["ppo", "random"]:
            for d in cells.detectors:
                c = cells.find(cars=cars, detector=d, policy=pol)
                if c:
                    labels.append(f"{pol}\n{d}\n{cars} cars")
                    det.append(c["cracks_detected"])
                    tot.append(c["cracks_total"])
                    t.append(c["mean_completion_time_s"])
                    th.append(c["mean_completion_time_s_ci95"])
                    colours.append(cells.colours[d])
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    x = range(len(labels))
    a.bar([i - 0.2 for i in x], tot, 0.4, label="total", color="lightgray")
    a.bar([i + 0.2 for i in x], det, 0.4, label="detected", color="tab:green")
    a.set_xticks(list(x), labels, fontsize=7)
    a.set_ylabel("cracks per episode")
    a.set_ylim(0, 1.25 * max(tot + [1]))
    a.legend(loc="upper center", ncol=2, fontsize=8)
    a.set_title(f"Detected vs total cracks ({cells.cracks} cracks, no false cracks)")
    b.bar(list(x), t, yerr=th, color=colours, capsize=3)
    b.set_xticks(list(x), labels, fontsize=7)
    b.set_ylabel("task completion time, s")
    b.set_yscale("log")
    b.set_title("Task completion time (95 % CI)")
    return save(fig, fig_dir, "schemes_detection_and_time.png")


def density_figure(cells, fig_dir):
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, (key, label) in zip(axes, [("mean_completion_time_s", "task completion time, s"), ("pauses", "pauses per episode"),
                                       ("skips", "skips per episode")]):
        means = []
        for pol, style in [("ppo", "-o"), ("lawnmower", "-s"), ("random", ":^")]:
            for d in cells.detectors:
                pts = [(i, cells.find(dens, detector=d, policy=pol)) for i, dens in enumerate(cells.densities)]
                pts = [(i, stat(c, key)) for i, c in pts if c]
                means += [p[1][0] for p in pts]
                if pts:
                    ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[p[1][1] for p in pts], fmt=style,
                                color=cells.colours[d], capsize=3, label=f"{pol}, {d}", alpha=0.9 if pol != "random" else 0.5)
        ax.set_xticks(range(len(cells.densities)), cells.densities)
        ax.set_xlabel("traffic density")
        ax.set_ylabel(label)
        if means and min(means) > 0 and max(means) / min(means) > 5:  # random flights take ten times the planned ones
            ax.set_yscale("log", nonpositive="clip")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Against traffic density ({cells.cracks} cracks, no false cracks; 95 % CI)")
    return save(fig, fig_dir, "density_time_pauses_skips.png")


def ppo_lawnmower_figure(cells, fig_dir):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, (key, label) in zip(axes, [("mean_reward", "episode reward"), ("mean_completion_time_s", "task completion time, s")]):
        bars = [(d, pol, hatch) for d in cells.detectors for pol, hatch in [("ppo", ""), ("lawnmower", "//")]]
        for k, (d, pol, hatch) in enumerate(bars):
            pts = [(i, cells.find(dens, detector=d, policy=pol)) for i, dens in enumerate(cells.densities)]
            pts = [(i + (k - (len(bars) - 1) / 2) * 0.2, stat(c, key)) for i, c in pts if c]
            ax.bar([p[0] for p in pts], [p[1][0] for p in pts], 0.2, yerr=[p[1][1] for p in pts], capsize=2,
                   color=cells.colours[d], hatch=hatch, edgecolor="black", lw=0.5, label=f"{pol}, {d}")
        ax.set_xticks(range(len(cells.densities)), cells.densities)
        ax.set_xlabel("traffic density")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, axis="y")
    axes[0].legend(fontsize=8)
    fig.suptitle(f"PPO policy against the lawnmower plan ({cells.cracks} cracks, no false cracks; 95 % CI)")
    return save(fig, fig_dir, "ppo_vs_lawnmower.png")


def shipped_training_figure(root, fig_dir):
    path = os.path.join(root, "models", "ppo_bridge", "learning_curve.csv")
    if not os.path.exists(path):
        return None
    steps, rewards, times = read_curve(path)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.plot(steps, rewards, color="tab:blue")
    a.set_ylabel("mean episode reward (last 100 episodes)")
    b.plot(steps, times, color="tab:red")
    b.set_ylabel("mean task completion time, s")
    for ax in (a, b):
        ax.set_xlabel("training steps")
        ax.grid(alpha=0.3)
    fig.suptitle("Training of the shipped policy (models/ppo_bridge.shmnn)")
    return save(fig, fig_dir, "shipped_policy_training.png")


def congestion_figure(report, fig_dir):
    """Completion time by policy over the congestion settings, in shm_report's order."""
    runs = report["congestion"]
    by = {(r["density"], r["incidents"], r["policy"]): r for r in runs}
    settings = list(dict.fromkeys((r["density"], r["incidents"]) for r in runs))
    policies = list(dict.fromkeys(r["policy"] for r in runs))
    fig, ax = plt.subplots(figsize=(9, 4))
    width = 0.8 / len(policies)
    for j, pol in enumerate(policies):
        pts = [(i + (j - (len(policies) - 1) / 2) * width, by[k + (pol,)]) for i, k in enumerate(settings) if k + (pol,) in by]
        ax.bar([p[0] for p in pts], [p[1]["mean_completion_time_s"] for p in pts], width,
               yerr=[p[1]["mean_completion_time_s_ci95"] for p in pts], capsize=3, label=pol)
    ax.set_xticks(range(len(settings)), [f"{d}, {i} incidents" for d, i in settings])
    ax.set_ylabel("task completion time, s")
    ax.grid(alpha=0.3, axis="y")
    ax.legend()
    fig.suptitle(f"Standing traffic: completion time by policy ({', '.join(sorted({r['detector'] for r in runs}))}; 95 % CI)")
    return save(fig, fig_dir, "congestion_time.png")


def headline(report):
    """README.md's table: every policy and detector at the densest live traffic, no false cracks."""
    cells = Cells(report)
    dens = cells.densities[-1]
    rows = [cells.find(dens, detector=d, policy=p) for d in cells.detectors for p in sorted({r["policy"] for r in cells.runs})]
    rows = [r for r in rows if r]
    vehicles = sorted(r["mean_vehicles_on_deck"] for r in rows)
    md = [f"Surveys of `{os.path.basename(rows[0]['net'])}` at {dens} traffic density ({vehicles[0]:.0f}-{vehicles[-1]:.0f} vehicles on the "
          f"deck), {cells.cracks} real cracks, no false cracks, master seed {rows[0]['seed']}; per-episode means ± the "
          "half-width of their 95 % interval:", "",
          "| detector | policy | episodes | completion time s | reward | cracks found / real | false detections | pauses | skips |",
          "|---|---|---|---|---|---|---|---|---|"]
    md += [f"| {r['detector']} | {r['policy']} | {r['episodes']} | {pm(r, 'mean_completion_time_s')} | {pm(r, 'mean_reward')} | "
           f"{r['cracks_detected']:.1f} / {r['cracks_total']:.0f} | {pm(r, 'false_detections')} | {pm(r, 'pauses')} | "
           f"{pm(r, 'skips')} |" for r in rows]
    cong = report["congestion"]
    if cong:
        policies = list(dict.fromkeys(r["policy"] for r in cong))
        by = {(r["density"], r["incidents"], r["policy"]): r for r in cong}
        md += ["", f"Standing traffic, completion time s by policy ({settings_of(cong, ['cracks', 'detector', 'episodes'])}):",
               "", "| density | incidents | " + " | ".join(policies) + " |", "|---|---|" + "---|" * len(policies)]
        md += [f"| {d} | {i} | " + " | ".join(pm(by[(d, i, p)], "mean_completion_time_s") if (d, i, p) in by else "-"
                                          for p in policies) + " |"
               for d, i in dict.fromkeys((r["density"], r["incidents"]) for r in cong)]
    return "\n".join(md)


def write_readme_table(path, report):
    """Replaces what stands between README.md's results markers by the headline table."""
    replace_block(path, BEGIN, END, headline(report), "results_report.py")


def machine():
    def first(path, prefix, sep):
        try:
            with open(path) as f:
                return next(line.split(sep, 1)[1].strip().strip('"') for line in f if line.startswith(prefix))
        except (OSError, StopIteration):
            return "?"
    mem = first("/proc/meminfo", "MemTotal", ":")
    mem = f"{int(mem.split()[0]) / 2 ** 20:.0f} GiB" if mem != "?" else mem
    osname = first("/etc/os-release", "PRETTY_NAME", "=")
    return f"{first('/proc/cpuinfo', 'model name', ':')}, {os.cpu_count()} cores, {mem} RAM, " \
           f"{platform.platform() if osname == '?' else osname}"


def git_commit(root):
    try:
        return subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def merge_data(a):
    """data/: every episode, every run summary, every learning curve, the detector figures, report.json."""
    # Columns by name: runs without close-ups have no closeups / closeup_time_s (left empty).
    header, rows = [], []
    for path in sorted(glob.glob(os.path.join(a.runs, "*", "episodes.csv"))):
        if os.path.basename(os.path.dirname(path)) != "video":
            with open(path) as f:
                r = csv.DictReader(f)
                header += [k for k in r.fieldnames if k not in header]
                rows += list(r)
    with open(os.path.join(a.out, "data", "episodes.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header, restval="")
        w.writeheader()
        w.writerows(rows)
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
    shutil.copy(os.path.join(a.report, "report.json"), os.path.join(a.out, "data", "report.json"))
    video = os.path.join(a.runs, "video", "episode.mp4")
    if os.path.exists(video):
        shutil.copy(video, os.path.join(a.out, "episode.mp4"))
    maps = sorted(glob.glob(os.path.join(a.runs, "video", "*", "crack_map", "crack_map.png")))
    if maps:
        shutil.copy(maps[0], os.path.join(a.out, "crack_map.png"))


def commands(a):
    """Every run make_results.sh started, from its jobs.tsv, with $WORK for its scratch folder."""
    jobs = os.path.join(a.runs, "jobs.tsv")
    if not os.path.exists(jobs):
        return []
    work = os.path.dirname(os.path.abspath(a.runs))
    md = ["## Commands", "", "Every run `scripts/make_results.sh` started (`$WORK` is its scratch folder, paths relative to "
          "the repository):", "", "```"]
    with open(jobs) as f:
        for line in f:
            name, _, cmd = line.rstrip("\n").split("\t", 2)
            md += [f"# {name}", " ".join(cmd.replace(work, "$WORK").replace(a.root + "/", "").split())]
    return md + ["```", ""]


def settings_of(runs, keys):
    """'key a, b; key c' over the runs' values of each key."""
    return "; ".join(f"{k.replace('_', ' ')} " + ", ".join(str(v) for v in dict.fromkeys(r[k] for r in runs)) for k in keys)


def results_readme(a, report, cells, tables, figs):
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    net = cells.runs[0]["net"]
    net = os.path.relpath(net, a.root) if net.startswith(a.root + "/") else os.path.basename(net)
    md = ["# Results", "",
          "Everything in this folder except `benchmarks.*` (`scripts/bench.sh`) is written by one command, "
          f"`scripts/make_results.sh` (about {a.wall_seconds // 60} minutes here, {a.jobs} parallel processes). "
          "Do not edit it by hand.", "",
          f"- Machine: {machine()}.", f"- Made {now} from commit {git_commit(a.root)}.",
          f"- Evaluation: master seed {a.eval_seed}; episode i has the same seed (the same deck, cracks and traffic start) "
          f"in every cell. {a.episodes} episodes per PPO and lawnmower cell, {a.random_episodes} per random cell.",
          "- Training: the shipped policy `models/ppo_bridge.shmnn` (`scripts/train_ppo.sh`) flies every PPO cell; the "
          f"reward-convergence runs train {a.train_steps} steps each from seed {a.train_seed}. Training and evaluation "
          "seeds differ.",
          "- Every interval is a 95 % Student t interval over episodes. 'Completion time' is simulated seconds until every "
          "surveyable cell is complete (or the episode's end at env.max_steps).",
          f"- Net: `{net}`. cars = a fixed count of vehicles kept on the deck (`traffic.fixed_count`); densities are SUMO "
          "flows per lane and direction (`traffic.flow_per_lane_vph` in `configs/default.yaml`).", ""]
    if os.path.exists(os.path.join(a.root, "results", "benchmarks.md")):
        md += ["Performance figures (`scripts/bench.sh`): [benchmarks.md](benchmarks.md).", ""]
    md += ["## The paper's claims against this tool", "", "| claim | measured here | verdict | why |", "|---|---|---|---|"]
    md += [f"| {c['claim']} | {c['measured']} | **{c['verdict']}** | {c['why']} |" for c in report["claims"]]
    md += ["", "## Table III: detectors", "",
           "Accuracy on held-out synthetic close-ups (`shm_train_cnn --make-dataset`, with a seed no training used: the "
           "`detectors` command below; false cracks among the negatives) by `shm_detect`; time per frame and the frame "
           "figures by `shm_bench`.", "",
           tables["table3_detectors.md"], "## Tables IV and V: false cracks x cars", "",
           tables["table4_canny_false_cracks_x_cars.md"], tables["table5_cnn_false_cracks_x_cars.md"],
           "Why the cracks were missed in those cells (`misses.csv` of each crack map; per survey, the mean count per "
           "reason, which add up to the cracks not found):", "", tables["miss_reasons.md"],
           "## The same tables over traffic density", "",
           tables["density_canny_false_cracks_x_density.md"], tables["density_cnn_false_cracks_x_density.md"],
           f"## Policies by density ({cells.cracks} cracks, no false cracks)", "", tables["policies_by_density.md"],
           "## Figures", "",
           "Reward convergence (the paper's Figs. 5-8): PPO trained with each detector in the loop, against the random "
           "policy's mean reward (dashed, with its interval).", ""]
    md += [f"![{n}](figures/{n})" for n in figs["convergence"]]
    if report["congestion"]:
        md += ["", "## Congestion: standing queues and incidents", "",
               f"The congestion sweeps ({settings_of(report['congestion'], ['policy', 'density', 'incidents', 'cracks', 'detector'])}):"
               " density jam puts a signal at every deck exit, an incident stops a vehicle in a deck lane for "
               "`traffic.incident_duration_s`.", "",
               tables["congestion.md"], f"![congestion](figures/{figs['congestion']})", ""]
    md += ["", "Detected against total cracks and task completion time per scheme (the paper's Fig. 9):", "",
           f"![schemes](figures/{figs['schemes']})", "", "Completion time, pauses and skips against traffic density:", "",
           f"![density](figures/{figs['density']})", "", "The PPO policy against the lawnmower plan:", "",
           f"![ppo](figures/{figs['ppo']})", ""]
    if figs["shipped"]:
        md += ["Training of the shipped policy (`models/ppo_bridge/learning_curve.csv`):", "", f"![shipped](figures/{figs['shipped']})", ""]
    md += commands(a)
    video = os.path.join(a.runs, "video", "summary.json")
    if os.path.exists(video):
        with open(video) as f:
            shown = settings_of(json.load(f)["runs"], ["policy", "detector", "density", "cracks"])
        md += ["## Video and crack map", "",
               f"`episode.mp4`: the first episode of the `video` run ({shown}); `crack_map.png`: its crack map as the UAV "
               "reports it (detections on the deck, true and false).", "", "![crack map](crack_map.png)", ""]
    md += ["## Data", "", "`data/episodes.csv` (every episode), `data/runs.json` (every cell's summary), "
           "`data/learning_curves/` (the convergence runs), `data/detectors.jsonl` and `data/bench_detect.jsonl` "
           "(Table III), `data/report.json` (shm_report's cells and claims), `data/claims.json`.", ""]
    return "\n".join(md)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--report", required=True, help="folder holding report.json (and tables/ for all of results/)")
    p.add_argument("--readme", help="a README.md whose headline table (between the results markers) to write")
    for k in ["runs", "out", "root"]:
        p.add_argument("--" + k)
    for k in ["episodes", "random-episodes", "train-steps", "eval-seed", "train-seed", "wall-seconds", "jobs"]:
        p.add_argument("--" + k, type=int)
    a = p.parse_args()
    with open(os.path.join(a.report, "report.json")) as f:
        report = json.load(f)
    if a.runs is None and a.readme:
        write_readme_table(a.readme, report)
        return
    missing = [k for k, v in vars(a).items() if v is None and k != "readme"]
    if missing:
        p.error("all of results/ needs --" + ", --".join(m.replace("_", "-") for m in missing))
    for d in ["tables", "figures", "data", "data/learning_curves"]:
        os.makedirs(os.path.join(a.out, d), exist_ok=True)
    cells = Cells(report)
    tables = {}
    for path in sorted(glob.glob(os.path.join(a.report, "tables", "*.md"))):
        with open(path) as f:
            tables[os.path.basename(path)] = f.read()
        shutil.copy(path, os.path.join(a.out, "tables"))
    with open(os.path.join(a.out, "data", "claims.json"), "w") as f:
        json.dump(report["claims"], f, indent=1)
    fig_dir = os.path.join(a.out, "figures")
    figs = {"convergence": convergence_figures(cells, a.runs, fig_dir), "schemes": scheme_figure(cells, fig_dir),
            "density": density_figure(cells, fig_dir), "ppo": ppo_lawnmower_figure(cells, fig_dir),
            "shipped": shipped_training_figure(a.root, fig_dir),
            "congestion": congestion_figure(report, fig_dir) if report["congestion"] else None}
    merge_data(a)
    with open(os.path.join(a.out, "README.md"), "w") as f:
        f.write(results_readme(a, report, cells, tables, figs))
    if a.readme:
        write_readme_table(a.readme, report)


if __name__ == "__main__":
    main()
