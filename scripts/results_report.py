#!/usr/bin/python3
"""Lays out results/ from the runs of scripts/make_results.sh: the figures (PNG), README.md around the tables,
claims and facts shm_report wrote (scripts/results_readme.md.in), and README.md's headline tables (shm_report's).
Every number and setting shown comes from report.json, the runs' folders or the flags; none is computed or typed here.

  results_report.py --report DIR --runs DIR --out DIR --root DIR --train-steps N ...   # all of results/
  results_report.py --report results/data --readme README.md    # only README.md's headline table
"""
import argparse
import csv
import datetime
import glob
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from marked_block import replace_block  # noqa: E402

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def load(path, parse=json.load, default=None):
    """parse(the open file at `path`), or `default` when there is no such file."""
    if not os.path.exists(path):
        return default
    with open(path) as f:
        return parse(f)


def stat(run, key):
    return run[key], run.get(key + "_ci95", 0.0)


def pm(run, key, digits=1):
    """'mean ± half' of a summary key and its _ci95 partner, as shm_report prints them."""
    return "{:.{d}f} ± {:.{d}f}".format(*stat(run, key), d=digits)


def listed(values, sep=", "):
    return sep.join(str(v) for v in values)


def settings_of(runs, keys):
    """'key a, b; key c' over the runs' values of each key."""
    return "; ".join(f"{k.replace('_', ' ')} " + listed(dict.fromkeys(r[k] for r in runs)) for k in keys)


class Report:
    """report.json: cells (the table cells, summary.json runs[]), congestion (its cells), claims and facts."""

    def __init__(self, folder):
        self.__dict__.update(load(os.path.join(folder, "report.json")))
        self.colours = dict(zip(self.facts["detectors"], plt.rcParams["axes.prop_cycle"].by_key()["color"]))

    def find(self, density=None, cars=-1, cracks=None, false=0, detector="canny", policy="ppo"):
        """The table cell of a setting, or None; a fixed-count cell (cars >= 0) whatever its density."""
        want = (cars, self.facts["table_cracks"] if cracks is None else cracks, false, detector, policy)
        return next((r for r in self.cells if (r["cars"], r["cracks"], r["false_cracks"], r["detector"], r["policy"]) == want
                     and (cars >= 0 or r["density"] == density)), None)

    def by_density(self, key, detector, policy, offset=0.0):
        """[x], [mean], [half] of a figure over the table's densities, where the cell exists."""
        found = [(i + offset, self.find(d, detector=detector, policy=policy)) for i, d in enumerate(self.facts["densities"])]
        return [list(v) for v in zip(*[(x,) + stat(c, key) for x, c in found if c])] or [[], [], []]


def save(fig, fig_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, name), dpi=110)
    plt.close(fig)
    return name


def read_curve(path):
    rows = load(path, lambda f: list(csv.DictReader(f)))
    return ([int(r["steps"]) for r in rows], [float(r["mean_episode_reward"] or "nan") for r in rows],
            [float(r.get("mean_completion_time_s") or "nan") for r in rows])


def convergence_figures(rep, runs, fig_dir):
    """The paper's Figs. 5-8: one per (cracks, cars) of the random fixed-count cells."""
    names = []
    for cracks, cars in sorted({(r["cracks"], r["cars"]) for r in rep.cells if r["policy"] == "random" and r["cars"] >= 0}):
        fig, ax = plt.subplots(figsize=(6, 4))
        for det in rep.facts["detectors"]:
            path = os.path.join(runs, f"train_{det}_cracks{cracks}_cars{cars}", "learning_curve.csv")
            if os.path.exists(path):
                ax.plot(*read_curve(path)[:2], color=rep.colours[det], marker="o", ms=3, label=f"PPO, {det}")
            rnd = rep.find(cars=cars, cracks=cracks, detector=det, policy="random")
            if rnd:
                m, h = stat(rnd, "mean_reward")
                ax.axhline(m, color=rep.colours[det], ls="--", lw=1, label=f"random, {det} ({rnd['episodes']} episodes)")
                ax.axhspan(m - h, m + h, color=rep.colours[det], alpha=0.1)
        ax.set(xlabel="training steps", ylabel="mean episode reward (last 100 episodes)",
               title=f"Reward convergence: {cracks} cracks, {cars} cars")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        names.append(save(fig, fig_dir, f"reward_convergence_cracks{cracks}_cars{cars}.png"))
    return names


def scheme_figure(rep, fig_dir):
    """The paper's Fig. 9: detected against total cracks and completion time per scheme."""
    found = [(f"{pol}\n{d}\n{cars} cars", d, rep.find(cars=cars, detector=d, policy=pol))
             for cars in rep.facts["fixed_cars"] for pol in ["ppo", "random"] for d in rep.facts["detectors"]]
    labels, dets, cells = zip(*[c for c in found if c[2]]) if any(c[2] for c in found) else ((), (), ())
    x, tot = list(range(len(labels))), [c["cracks_total"] for c in cells]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.bar([i - 0.2 for i in x], tot, 0.4, label="total", color="lightgray")
    a.bar([i + 0.2 for i in x], [c["cracks_detected"] for c in cells], 0.4, label="detected", color="tab:green")
    a.set(ylabel="cracks per episode", ylim=(0, 1.25 * max(tot + [1])),
          title=f"Detected vs total cracks ({rep.facts['table_cracks']} cracks, no false cracks)")
    a.legend(loc="upper center", ncol=2, fontsize=8)
    b.bar(x, [c["mean_completion_time_s"] for c in cells], yerr=[c["mean_completion_time_s_ci95"] for c in cells],
          color=[rep.colours[d] for d in dets], capsize=3)
    b.set(ylabel="task completion time, s", yscale="log", title="Task completion time (95 % CI)")
    for ax in (a, b):
        ax.set_xticks(x, labels, fontsize=7)
    return save(fig, fig_dir, "schemes_detection_and_time.png")


def density_figures(rep, fig_dir):
    """Time, pauses and skips, and PPO against the lawnmower plan, over the table's densities."""
    names = []
    for name, title, panels in [
            ("density_time_pauses_skips.png", "Against traffic density", [("mean_completion_time_s", "task completion time, s"),
                                                                          ("pauses", "pauses per episode"), ("skips", "skips per episode")]),
            ("ppo_vs_lawnmower.png", "PPO policy against the lawnmower plan", [("mean_reward", "episode reward"),
                                                                               ("mean_completion_time_s", "task completion time, s")])]:
        fig, axes = plt.subplots(1, len(panels), figsize=(13 if len(panels) == 3 else 11, 4))
        for ax, (key, label) in zip(axes, panels):
            if len(panels) == 3:  # a line per policy and detector
                means = []
                for pol, style in [("ppo", "-o"), ("lawnmower", "-s"), ("random", ":^")]:
                    for d in rep.facts["detectors"]:
                        x, m, h = rep.by_density(key, d, pol)
                        means += m
                        if x:
                            ax.errorbar(x, m, yerr=h, fmt=style, color=rep.colours[d], capsize=3, label=f"{pol}, {d}",
                                        alpha=0.9 if pol != "random" else 0.5)
                if means and min(means) > 0 and max(means) / min(means) > 5:  # random flights take ten times the planned ones
                    ax.set_yscale("log", nonpositive="clip")
            else:  # a bar per detector and policy
                bars = [(d, pol, hatch) for d in rep.facts["detectors"] for pol, hatch in [("ppo", ""), ("lawnmower", "//")]]
                for k, (d, pol, hatch) in enumerate(bars):
                    x, m, h = rep.by_density(key, d, pol, (k - (len(bars) - 1) / 2) * 0.2)
                    ax.bar(x, m, 0.2, yerr=h, capsize=2, color=rep.colours[d], hatch=hatch, edgecolor="black", lw=0.5,
                           label=f"{pol}, {d}")
            ax.set_xticks(range(len(rep.facts["densities"])), rep.facts["densities"])
            ax.set(xlabel="traffic density", ylabel=label)
            ax.grid(alpha=0.3, axis="both" if len(panels) == 3 else "y")
        axes[0].legend(fontsize=7 if len(panels) == 3 else 8)
        fig.suptitle(f"{title} ({rep.facts['table_cracks']} cracks, no false cracks; 95 % CI)")
        names.append(save(fig, fig_dir, name))
    return names


def shipped_training_figure(root, fig_dir):
    path = os.path.join(root, "models", "ppo_bridge", "learning_curve.csv")
    if not os.path.exists(path):
        return None
    steps, rewards, times = read_curve(path)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, ys, colour, label in zip(axes, [rewards, times], ["tab:blue", "tab:red"],
                                     ["mean episode reward (last 100 episodes)", "mean task completion time, s"]):
        ax.plot(steps, ys, color=colour)
        ax.set(xlabel="training steps", ylabel=label)
        ax.grid(alpha=0.3)
    fig.suptitle("Training of the shipped policy (models/ppo_bridge.shmnn)")
    return save(fig, fig_dir, "shipped_policy_training.png")


def congestion_figure(rep, fig_dir):
    """Completion time by policy over the congestion settings, settings and policies in shm_report's order."""
    by = {(r["density"], r["incidents"], r["policy"]): r for r in rep.congestion}
    settings, policies = list(dict.fromkeys(k[:2] for k in by)), list(dict.fromkeys(k[2] for k in by))
    fig, ax = plt.subplots(figsize=(9, 4))
    width = 0.8 / len(policies)
    for j, pol in enumerate(policies):
        cells = [(i + (j - (len(policies) - 1) / 2) * width, by[s + (pol,)]) for i, s in enumerate(settings) if s + (pol,) in by]
        ax.bar([x for x, _ in cells], [c["mean_completion_time_s"] for _, c in cells], width,
               yerr=[c["mean_completion_time_s_ci95"] for _, c in cells], capsize=3, label=pol)
    ax.set_xticks(range(len(settings)), [f"{d}, {i} incidents" for d, i in settings])
    ax.set_ylabel("task completion time, s")
    ax.grid(alpha=0.3, axis="y")
    ax.legend()
    fig.suptitle(f"Standing traffic: completion time by policy ({listed(sorted({r['detector'] for r in rep.congestion}))}; 95 % CI)")
    return save(fig, fig_dir, "congestion_time.png")


def fill(template, fields):
    """scripts/TEMPLATE filled with `fields`, its {?name} ... {/name} parts kept where field `name` is not empty."""
    text = load(os.path.join(os.path.dirname(os.path.abspath(__file__)), template), lambda f: f.read())
    return re.sub(r"\{\?(\w+)\}(.*?)\{/\1\}", lambda m: m.group(2) if fields[m.group(1)] else "", text, flags=re.S).format(**fields)


def results_readme(a, rep, tables, figs):
    """results/README.md (scripts/results_readme.md.in)."""
    f, episodes = rep.facts, {}
    for pol, counts in f["episodes"].items():
        episodes.setdefault(listed(counts, "/"), []).append(pol)
    video = load(os.path.join(a.runs, "video", "summary.json"), lambda v: json.load(v)["runs"], [])
    return fill("results_readme.md.in", dict(
        tables, **figs, **f.get("deck", {}), deck=f.get("deck"), minutes=a.wall_seconds // 60, jobs=a.jobs,
        machine=a.machine, made=f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC}", commit=a.commit,
        seeds=listed(f["seeds"]), episodes=", ".join(f"{n} episodes per {' and '.join(p)} cell" for n, p in episodes.items()),
        train_steps=a.train_steps, train_seed=a.train_seed, table_cracks=f["table_cracks"],
        net=os.path.relpath(f["net"], a.root) if f["net"].startswith(a.root + "/") else os.path.basename(f["net"]),
        densities=listed(f["densities"], " / "), flows=listed((f"{f['flow_per_lane_vph'][d]:g}" for d in f["densities"]), " / "),
        claims="\n".join(f"| {c['claim']} | {c['measured']} | **{c['verdict']}** | {c['why']} |" for c in rep.claims),
        convergence_figures="\n".join(f"![{n}](figures/{n})" for n in figs["convergence"]),
        jam_settings=settings_of(rep.congestion, ["policy", "density", "incidents", "cracks", "detector"]),
        incident_min=f["incident_duration_s"]["min"], incident_max=f["incident_duration_s"]["max"],
        benchmarks=os.path.exists(os.path.join(a.root, "results", "benchmarks.md")),
        commands=load(os.path.join(a.runs, "commands.txt"), lambda c: c.read().rstrip("\n"), ""),
        video=settings_of(video, ["policy", "detector", "density", "cracks"]) if video else ""))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--report", required=True, help="folder holding report.json (and tables/ for all of results/)")
    p.add_argument("--readme", help="a README.md whose headline table (between the results markers) to write")
    for k in ["runs", "out", "root", "machine", "commit"]:
        p.add_argument("--" + k)
    for k in ["train-steps", "train-seed", "wall-seconds", "jobs"]:
        p.add_argument("--" + k, type=int)
    a = p.parse_args()
    rep = Report(a.report)
    if a.runs is not None or not a.readme:
        if missing := [k for k, v in vars(a).items() if v is None and k != "readme"]:
            p.error("all of results/ needs --" + ", --".join(m.replace("_", "-") for m in missing))
        tables = {os.path.basename(t)[:-3]: load(t, lambda f: f.read()) for t in glob.glob(os.path.join(a.report, "tables", "*.md"))}
        fig_dir = os.path.join(a.out, "figures")
        os.makedirs(fig_dir, exist_ok=True)
        density, ppo = density_figures(rep, fig_dir)
        figs = {"convergence": convergence_figures(rep, a.runs, fig_dir), "schemes": scheme_figure(rep, fig_dir),
                "density": density, "ppo": ppo, "shipped": shipped_training_figure(a.root, fig_dir),
                "jam_figure": congestion_figure(rep, fig_dir) if rep.congestion else None}
        with open(os.path.join(a.out, "README.md"), "w") as f:
            f.write(results_readme(a, rep, tables, figs))
    if a.readme:
        replace_block(a.readme, BEGIN, END, rep.headline.rstrip("\n"), "results_report.py")


if __name__ == "__main__":
    main()
