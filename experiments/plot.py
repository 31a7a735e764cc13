#!/usr/bin/env python3
"""Plots of a run, a sweep or a training, by what the folder holds:

  bazel run //experiments:plot -- --run=results/aio            # //experiments:run
  bazel run //experiments:plot -- --run=results/pedestrian_speed  # //experiments:sweep
  bazel run //experiments:plot -- --run=results/train_aio      # //learning:train

writes PNG and PDF into DIR/plots/. An evaluation run (summary.csv):
  trajectories_<planner>.{png,pdf}  the recorded episodes (--trajectories=N)
      of every cell on its map, the path coloured by the planner that drove
      each step (the paper's figure), pedestrians' tracks in grey;
  metrics_over_agents.{png,pdf}  success rate (95% Wilson interval),
      collisions per episode, path length and time per control iteration
      over the pedestrian count, per map, with the original's published
      numbers dashed (the paper's quantitative figure); when every map has
      one pedestrian count (the stress suite) also metrics_by_map.{png,pdf}:
      clean success, success, collisions and time as bars per map;
  usage.{png,pdf}  pies of the planner-usage shares of every switching
      planner per cell (the paper's pie chart).
A sweep (sweep.csv):
  sweep_<axis>.{png,pdf}  success rate (95% interval), collisions per
      episode and travel time over each axis, a line per planner (and per
      value of the other axes; replicates averaged), a column per cell;
  training sweeps: training_curves.{png,pdf} of every point, overlaid.
A training run (metrics.csv, eval.csv):
  training_curves.{png,pdf}  success and collision rate of the training
      episodes (rolling mean) and of the deterministic evaluations, mean
      return, curriculum stage and policy entropy over environment steps.
"""
import argparse
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.lines  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

COLOURS = {"teb": "#1f77b4", "drl": "#d62728", "mpc": "#2ca02c",
           "dwa": "#9467bd", "rlca": "#ff7f0e", "cadrl": "#8c564b",
           "straight_line": "#7f7f7f", "aio_rule": "#e7298a",
           "aio_oracle": "#e6ab02", "aio_random": "#999999",
           "aio_rule_wide": "#17becf", "aio_rule_mpc": "#1b9e77",
           "aio_learned": "#6a3d9a", "aio_learned_wide": "#b15928"}
FALLBACK = ["#bcbd22", "#393b79", "#e377c2", "#637939", "#8dd3c7", "#fb8072",
            "#80b1d3", "#fdb462", "#b3de69", "#bc80bd", "#ccebc5", "#ffed6f"]


_TAKEN = {}  # name -> colour, for the names of this plotting run


def claim_colours(names):
    """Fixes the colours of a run's rows up front: known names keep theirs,
    the others take the colour of the longest known name they extend if no
    row has it, else a fallback colour — so teb_safe_dodge is blue unless
    the run also has a `teb` row."""
    for n in names:
        if n in COLOURS:
            _TAKEN[n] = COLOURS[n]
    for n in names:
        colour(n)


def colour(name, _cache=_TAKEN):
    """A planner's colour: its own, else that of the longest known name it
    extends (teb_safe_dodge: teb's) unless another row took that one first,
    else the next fallback colour."""
    if name in COLOURS:
        return COLOURS[name]
    if name not in _cache:
        base = max((k for k in COLOURS if name.startswith(k + "_")), key=len, default=None)
        taken = set(_cache.values())
        if base is not None and COLOURS[base] not in taken:
            _cache[name] = COLOURS[base]
        else:
            free = [c for c in FALLBACK if c not in taken]
            _cache[name] = free[0] if free else FALLBACK[len(_cache) % len(FALLBACK)]
    return _cache[name]


def workspace_path(path):
    base = os.environ.get("BUILD_WORKING_DIRECTORY", os.getcwd())
    return path if os.path.isabs(path) else os.path.join(base, path)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def map_yaml(root, run, name):
    """The ROS map YAML of world `name`: its scenario's map_path when the
    run's spec gives the world an arena-tools scenario, else
    data/arena_eval/maps/<name>/map.yaml; None when neither exists."""
    spec = os.path.join(run, "spec.textproto")
    if os.path.exists(spec):
        text = open(spec).read()
        m = re.search(r'name:\s*"%s"\s*arena_scenario\s*\{[^}]*json_path:\s*"([^"]+)"'
                      % re.escape(name), text)
        if m and os.path.exists(os.path.join(root, m.group(1))):
            with open(os.path.join(root, m.group(1))) as f:
                yaml = os.path.join(root, json.load(f).get("map_path", ""))
            if os.path.isfile(yaml):
                return yaml
    yaml = os.path.join(root, "data/arena_eval/maps", name, "map.yaml")
    return yaml if os.path.exists(yaml) else None


def load_map(root, run, name):
    """(image, extent) of world `name`'s map (map_yaml), or None."""
    yaml = map_yaml(root, run, name)
    if yaml is None:
        return None
    fields = dict(re.findall(r"^(\w+):\s*(.+)$", open(yaml).read(), re.M))
    try:
        image = mpimg.imread(os.path.join(os.path.dirname(yaml), fields["image"].strip()))
    except (OSError, ValueError):
        return None  # an image format this matplotlib cannot read: no background
    res = float(fields["resolution"])
    ox, oy = [float(v) for v in fields["origin"].strip("[] ").split(",")[:2]]
    h, w = image.shape[:2]
    return image, (ox, ox + w * res, oy, oy + h * res)


def save(fig, out_dir, stem):
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out_dir, f"{stem}.{ext}"), dpi=150,
                    bbox_inches="tight")
    plt.close(fig)
    print(f"  {stem}.png / .pdf")


def episode_goals(run):
    path = os.path.join(run, "episodes.csv")
    goals = {}
    if os.path.exists(path):
        for r in read_csv(path):
            if r.get("goal_x_m"):
                goals[(r["planner"], int(r["world_index"]), int(r["episode"]))] = (
                    float(r["goal_x_m"]), float(r["goal_y_m"]))
    return goals


def plot_trajectories(run, root, out_dir):
    goals = episode_goals(run)
    files = sorted(f for f in glob.glob(os.path.join(run, "trajectories", "*.csv"))
                   if not f.endswith("_agents.csv"))
    pattern = re.compile(r"(.+)_w(\d+)_(.+)_(\d+)_e(\d+)\.csv$")
    by_planner = {}
    for f in files:
        m = pattern.match(os.path.basename(f))
        if m:
            by_planner.setdefault(m.group(1), []).append(
                (int(m.group(2)), m.group(3), int(m.group(4)), int(m.group(5)), f))
    for planner, entries in by_planner.items():
        cells = sorted({(w, name, agents) for w, name, agents, _, _ in entries})
        cols = min(3, len(cells))
        rows = (len(cells) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.2 * rows),
                                 squeeze=False)
        drivers = set()
        for ax, cell in zip(axes.flat, cells):
            background = load_map(root, run, cell[1])
            if background:
                ax.imshow(background[0], extent=background[1], cmap="gray",
                          origin="upper")
            for w, name, agents, episode, f in entries:
                if (w, name, agents) != cell:
                    continue
                drivers |= draw_episode(ax, f, goals.get((planner, w, episode)))
            ax.set_title(f"{cell[1]}, {cell[2]} pedestrians", fontsize=9)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
        for ax in list(axes.flat)[len(cells):]:
            ax.axis("off")
        handles = [plt.Line2D([], [], color=colour(d), lw=2, label=d)
                   for d in sorted(drivers)]
        handles += [plt.Line2D([], [], color="0.6", lw=0.8, label="pedestrians"),
                    plt.Line2D([], [], color="k", marker="o", ls="", label="start"),
                    plt.Line2D([], [], color="k", marker="x", ls="", label="end"),
                    plt.Line2D([], [], color="k", marker="*", ms=10, ls="", label="goal")]
        fig.legend(handles=handles, loc="lower center", ncol=len(handles),
                   fontsize=8, frameon=False)
        fig.suptitle(f"{planner}: path coloured by the planner driving", fontsize=11)
        save(fig, out_dir, f"trajectories_{planner}")


def draw_episode(ax, path, goal):
    rows = read_csv(path)
    if not rows:
        return set()
    agents = path[:-4] + "_agents.csv"
    if os.path.exists(agents):
        tracks = {}
        for r in read_csv(agents):
            tracks.setdefault(r["agent"], []).append((float(r["x_m"]), float(r["y_m"])))
        for t in tracks.values():
            ax.plot([p[0] for p in t], [p[1] for p in t], color="0.6", lw=0.6)
    xy = [(float(r["x_m"]), float(r["y_m"])) for r in rows]
    segments = [[xy[k - 1], xy[k]] for k in range(1, len(xy))]
    colours = [colour(rows[k]["planner"]) for k in range(1, len(xy))]
    ax.add_collection(LineCollection(segments, colors=colours, linewidths=1.8))
    ax.plot(*xy[0], "ko", ms=4)
    ax.plot(*xy[-1], "kx", ms=6)
    if goal:
        ax.plot(*goal, "k*", ms=9)
    return {r["planner"] for r in rows}


def reference_line(ax, reference, m, planner, metric, **kw):
    """Draws the original's numbers for `planner`; whether there were any."""
    rows = sorted((r for r in reference if r["map"] == m and r["planner"] == planner
                   and r["agents"] and r.get(metric)), key=lambda r: int(r["agents"]))
    if rows:
        ax.plot([int(r["agents"]) for r in rows], [float(r[metric]) for r in rows], **kw)
    level = [r for r in reference if r["map"] == m and r["planner"] == planner
             and not r["agents"] and r.get(metric)]
    if level:
        ax.axhline(float(level[0][metric]), **kw)
    return bool(rows or level)


def plot_metrics(run, root, out_dir):
    summary = read_csv(os.path.join(run, "summary.csv"))
    ref_path = os.path.join(root, "data/arena_eval/reference_results.csv")
    reference = read_csv(ref_path) if os.path.exists(ref_path) else []
    maps = list(dict.fromkeys(r["map"] for r in summary))
    planners = list(dict.fromkeys(r["planner"] for r in summary))
    metrics = (("success_rate", "success rate"),
               ("collisions_per_episode", "collisions / episode"),
               ("path_length_m", "path length of successful episodes (m)"),
               ("iteration_ms_p50", "time per control iteration, median (ms; original: per call)"))
    fig, axes = plt.subplots(len(metrics), len(maps), figsize=(6 * len(maps), 3.6 * len(metrics)),
                             squeeze=False)
    drew_planner_reference = False
    for j, m in enumerate(maps):
        for i, (metric, label) in enumerate(metrics):
            ax = axes[i][j]
            for p in planners:
                rows = sorted((r for r in summary if r["map"] == m and r["planner"] == p),
                              key=lambda r: int(r["agents"]))
                if not rows:
                    continue
                x = [int(r["agents"]) for r in rows]
                y = [float(r[metric]) for r in rows]
                switch = p.startswith("aio")
                kw = dict(color=colour(p), marker="o" if switch else ".", ms=5,
                          lw=2.2 if switch else 1.0, label=p)
                if metric == "success_rate":
                    lo = [v - float(r["success_rate_lo"]) for v, r in zip(y, rows)]
                    hi = [float(r["success_rate_hi"]) - v for v, r in zip(y, rows)]
                    ax.errorbar(x, y, yerr=[lo, hi], capsize=2, **kw)
                else:
                    ax.plot(x, y, **kw)
                ref_metric = {"path_length_m": "distance_m",
                              "iteration_ms_p50": "local_planner_ms_per_call"}.get(metric, metric)
                drew_planner_reference |= reference_line(
                    ax, reference, m, p, ref_metric, color=colour(p), ls="--", lw=0.8, alpha=0.6)
            if metric == "iteration_ms_p50":
                ax.set_yscale("log")
            if metric == "path_length_m":
                reference_line(ax, reference, m, "aio_learned", "distance_m", color="k",
                               ls="--", lw=1.4)
            reference_line(ax, reference, m, "aio_learned", metric, color="k", ls="--",
                           lw=1.4, label="original learned switch")
            reference_line(ax, reference, m, "aio_rule", metric, color="k", ls=":",
                           lw=1.4, label="original rule switch (map-level)")
            ax.set_title(f"{m}: {label}", fontsize=10)
            ax.set_xlabel("pedestrians")
            ax.set_xticks(sorted({int(r["agents"]) for r in summary}))
            ax.grid(alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    if drew_planner_reference:
        handles.append(matplotlib.lines.Line2D([], [], color="grey", ls="--", lw=0.8))
        labels.append("original's same planner (thin dashed, its colour)")
    fig.legend(handles, labels, fontsize=8, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.suptitle("ours (solid; switches thick, 95% Wilson intervals on success) and the "
                 "original's published numbers (dashed)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    save(fig, out_dir, "metrics_over_agents")


def plot_metrics_by_map(run, out_dir):
    """Runs whose maps have one pedestrian count each (the stress suite):
    grouped bars per map instead of curves over the pedestrian count."""
    summary = read_csv(os.path.join(run, "summary.csv"))
    maps = list(dict.fromkeys(r["map"] for r in summary))
    planners = list(dict.fromkeys(r["planner"] for r in summary))
    cell = {(r["planner"], r["map"]): r for r in summary}
    metrics = (("clean_success_rate", "clean success (no collision; 95% interval)"),
               ("success_rate", "success rate"),
               ("collisions_per_episode", "collisions / episode"),
               ("travel_time_s", "time of successful episodes (s)"))
    width = 0.8 / max(1, len(planners))
    fig, axes = plt.subplots(len(metrics), 1, figsize=(max(10, 0.9 * len(maps) * len(planners) / 4), 3.2 * len(metrics)),
                             squeeze=False)
    for i, (metric, label) in enumerate(metrics):
        ax = axes[i][0]
        for k, p in enumerate(planners):
            xs, ys, lo, hi = [], [], [], []
            for j, m in enumerate(maps):
                r = cell.get((p, m))
                if r is None or metric not in r or r[metric] == "":
                    continue
                xs.append(j + (k - (len(planners) - 1) / 2) * width)
                ys.append(float(r[metric]))
                if metric + "_lo" in r:
                    lo.append(ys[-1] - float(r[metric + "_lo"]))
                    hi.append(float(r[metric + "_hi"]) - ys[-1])
            kw = dict(width=width, color=colour(p), label=p)
            if lo:
                ax.bar(xs, ys, yerr=[lo, hi], error_kw=dict(lw=0.6, capsize=1.5), **kw)
            else:
                ax.bar(xs, ys, **kw)
        ax.set_title(label, fontsize=10)
        ax.set_xticks(range(len(maps)))
        ax.set_xticklabels(maps, rotation=35, ha="right", fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    save(fig, out_dir, "metrics_by_map")


def usage_shares(text):
    return dict((kv.split(":")[0], float(kv.split(":")[1]))
                for kv in text.split(";") if ":" in kv)


def plot_usage(run, out_dir):
    """Pies of the planner-usage shares: a row per switching planner, a
    column per cell (the paper's pie chart)."""
    summary = [r for r in read_csv(os.path.join(run, "summary.csv"))
               if r["planner"].startswith("aio") and r.get("planner_usage")]
    if not summary:
        return
    planners = list(dict.fromkeys(r["planner"] for r in summary))
    cells = sorted({(r["map"], int(r["agents"])) for r in summary})
    fig, axes = plt.subplots(len(planners), len(cells),
                             figsize=(1.9 * len(cells) + 1.5, 1.9 * len(planners) + 0.6),
                             squeeze=False)
    names = []
    for i, p in enumerate(planners):
        for j, (m, a) in enumerate(cells):
            ax = axes[i][j]
            ax.axis("off")
            row = [r for r in summary if r["planner"] == p and r["map"] == m
                   and int(r["agents"]) == a]
            if not row:
                continue
            shares = usage_shares(row[0]["planner_usage"])
            names += [n for n in shares if n not in names]
            ax.pie(list(shares.values()), colors=[colour(n) for n in shares],
                   startangle=90, counterclock=False,
                   wedgeprops=dict(linewidth=0.5, edgecolor="white"))
            if i == 0:
                ax.set_title(f"{m.replace('eval_', '')} {a}", fontsize=8)
            if j == 0:
                ax.text(-1.6, 0, p, ha="right", va="center", fontsize=8)
    handles = [plt.Rectangle((0, 0), 1, 1, color=colour(n)) for n in names]
    fig.legend(handles, names, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8)
    fig.suptitle("share of control steps each candidate drove", fontsize=10)
    save(fig, out_dir, "usage")


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def rolling(values, window):
    out, acc = [], []
    for v in values:
        acc.append(v)
        if len(acc) > window:
            acc.pop(0)
        out.append(sum(acc) / len(acc))
    return out


def training_series(folder):
    """(metrics rows, eval rows) of a training folder, numbers as floats."""
    def rows(name):
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            return []
        return [{k: number(v) for k, v in r.items()} for r in read_csv(path)]
    return rows("metrics.csv"), rows("eval.csv")


def plot_training(runs, out_dir, title):
    """Training curves of one run, or of several (a training sweep) overlaid.
    runs: list of (label, folder)."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), squeeze=False)
    (ax_rate, ax_ret), (ax_stage, ax_ent) = axes
    single = len(runs) == 1
    imitation_only = False
    for k, (label, folder) in enumerate(runs):
        metrics, evals = training_series(folder)
        imitation_path = os.path.join(folder, "imitation.csv")
        rounds = ([{key: number(v) for key, v in r.items()} for r in read_csv(imitation_path)]
                  if os.path.exists(imitation_path) else [])
        if rounds and single:  # DAgger rounds: the teacher's agreement, the mixed policy's episodes
            rx = [r["env_steps"] for r in rounds]
            ax_rate.plot(rx, [r["agreement"] for r in rounds], marker="s", ms=4, color="#6a3d9a",
                         lw=1.4, label="imitation round: agent agrees with the teacher")
            ax_rate.plot(rx, [r["success_rate"] for r in rounds], marker="s", ms=4, ls=":",
                         color="#2ca02c", lw=1.2, label="imitation round: success")
            ax_rate.plot(rx, [r["collision_rate"] for r in rounds], marker="s", ms=4, ls=":",
                         color="#d62728", lw=1.2, label="imitation round: collision")
            ax_stage.step(rx, [r["stage"] for r in rounds], where="post", color="#6a3d9a",
                          label="imitation")
        if evals and not metrics:
            ex = [r["env_steps"] for r in evals]
            ax_rate.plot(ex, [r["success_rate"] for r in evals], marker="o", ms=3,
                         color="#006d2c", lw=1.6, label="evaluation: success")
            ax_rate.plot(ex, [r["collision_rate"] for r in evals], marker="o", ms=3,
                         color="#a50f15", lw=1.6, label="evaluation: collision")
        if rounds and not metrics and single:  # imitation only: the cloning in the free panels
            ax_ret.plot(rx, [r["bc_loss"] for r in rounds], marker="s", color="#6a3d9a")
            ax_ret.set_title("imitation: cross-entropy after each round's cloning", fontsize=9)
            ax_ent.plot(rx, [r["bc_accuracy"] for r in rounds], marker="s", color="#6a3d9a")
            ax_ent.set_title("imitation: accuracy on all pairs so far", fontsize=9)
            imitation_only = True
            last = rounds[-1]
            title = (f"{title}: {len(rounds)} imitation rounds, {int(last['env_steps']):,} "
                     f"decisions, {last['wall_s'] / 60:.1f} min")
        if not metrics:
            continue
        c = FALLBACK[k % len(FALLBACK)] if not single else None
        x = [r["env_steps"] for r in metrics]
        window = max(1, len(metrics) // 40)
        if single:
            ax_rate.plot(x, rolling([r["success_rate"] for r in metrics], window),
                         color="#2ca02c", lw=1, alpha=0.7, label="training episodes: success")
            ax_rate.plot(x, rolling([r["collision_rate"] for r in metrics], window),
                         color="#d62728", lw=1, alpha=0.7, label="training episodes: ended by a collision")
        if evals:
            ex = [r["env_steps"] for r in evals]
            ax_rate.plot(ex, [r["success_rate"] for r in evals], marker="o", ms=3,
                         color=c or "#006d2c", lw=1.6,
                         label=f"{label}: evaluation success" if not single
                         else "evaluation: success")
            if single:
                ax_rate.plot(ex, [r["collision_rate"] for r in evals], marker="o", ms=3,
                             color="#a50f15", lw=1.6, label="evaluation: collision")
        ax_ret.plot(x, rolling([r["mean_return"] for r in metrics], window),
                    color=c or "#1f77b4", lw=1.2, label=label)
        ax_stage.step(x, [r["stage"] for r in metrics], where="post",
                      color=c or "#7f7f7f", label=label)
        if metrics[0].get("entropy") is not None:
            ax_ent.plot(x, [r["entropy"] for r in metrics], color=c or "#9467bd", lw=1,
                        label=label)
        if single:
            last = metrics[-1]
            title = (f"{title}: {int(last['env_steps']):,} environment steps, "
                     f"{int(last['update'])} updates, {last['wall_s'] / 60:.1f} min")
    ax_rate.set_ylim(-0.02, 1.02)
    ax_rate.set_ylabel("rate per episode")
    ax_ret.set_ylabel("cloning loss" if imitation_only
                      else "mean return of training episodes (rolling)")
    ax_stage.set_ylabel("curriculum stage")
    ax_ent.set_ylabel("cloning accuracy" if imitation_only else "policy entropy")
    for ax in (ax_rate, ax_ret, ax_stage, ax_ent):
        ax.set_xlabel("environment steps (a switch: decisions)")
        ax.grid(alpha=0.3)
    ax_rate.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2,
                   frameon=False)
    ax_stage.yaxis.set_major_locator(MaxNLocator(integer=True))
    lo, hi = ax_stage.get_ylim()
    if hi - lo < 1.0:  # one stage all along: whole-number ticks round it
        mid = round((lo + hi) / 2)
        ax_stage.set_ylim(mid - 0.5, mid + 0.5)
        ax_stage.set_yticks([mid])
        if mid == 0:
            ax_stage.text(0.5, 0.6, "one stage (no curriculum)", transform=ax_stage.transAxes,
                          ha="center", fontsize=8, color="#555555")
    if not single:
        ax_ret.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    save(fig, out_dir, "training_curves")


def sweep_columns(sweep_dir):
    """The axis columns of a sweep folder (points.csv's header after 'point')."""
    with open(os.path.join(sweep_dir, "points.csv"), newline="") as f:
        return next(csv.reader(f))[1:]


def plot_sweep(sweep_dir, out_dir):
    rows = read_csv(os.path.join(sweep_dir, "sweep.csv"))
    axes_cols = [c for c in sweep_columns(sweep_dir) if c != "replicate"]
    if not rows:
        return
    if "planner" not in rows[0]:  # a training sweep: every point's curves
        points = list(dict.fromkeys(r["point"] for r in rows))
        plot_training([(p, os.path.join(sweep_dir, p)) for p in points], out_dir,
                      f"training sweep {os.path.basename(sweep_dir.rstrip('/'))}")
        return
    # A cell is (map, agents); where the sweep itself changes the agent count
    # of a map (an axis over obstacles), the map alone.
    per_point = {}
    for r in rows:
        per_point.setdefault(r["map"], {}).setdefault(r["point"], set()).add(r["agents"])
    varies = {m: len({frozenset(a) for a in pts.values()}) > 1 for m, pts in per_point.items()}
    for r in rows:
        r["cell_agents"] = "any" if varies[r["map"]] else r["agents"]
    cells = list(dict.fromkeys((r["map"], r["cell_agents"]) for r in rows))
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    metrics = (("success_rate", "success rate"),
               ("collisions_per_episode", "collisions / episode"),
               ("travel_time_s", "travel time of successful episodes (s)"))
    for axis in axes_cols:
        others = [c for c in axes_cols if c != axis]
        values = list(dict.fromkeys(r[axis] for r in rows))
        numeric = all(number(v) is not None for v in values)
        xpos = {v: (number(v) if numeric else i) for i, v in enumerate(values)}
        fig, grid = plt.subplots(len(metrics), len(cells),
                                 figsize=(3.2 * len(cells) + 1.5, 2.8 * len(metrics)),
                                 squeeze=False, sharex=True)
        for j, (m, a) in enumerate(cells):
            for i, (metric, label) in enumerate(metrics):
                ax = grid[i][j]
                for p in planners:
                    groups = {}
                    for r in rows:
                        if r["planner"] != p or r["map"] != m or r["cell_agents"] != a:
                            continue
                        key = tuple(r[o] for o in others)
                        groups.setdefault(key, {}).setdefault(r[axis], []).append(r)
                    for key, by_value in groups.items():
                        xs = sorted(by_value, key=lambda v: xpos[v])
                        def mean(col, v):
                            vals = [number(r[col]) for r in by_value[v]]
                            vals = [x for x in vals if x is not None]
                            return sum(vals) / len(vals) if vals else float("nan")
                        y = [mean(metric, v) for v in xs]
                        name = p + ("" if not others else
                                    " (" + ", ".join(f"{o}={k}" for o, k in zip(others, key)) + ")")
                        switch = p.startswith("aio")
                        kw = dict(color=colour(p), marker="o" if switch else ".", ms=5,
                                  lw=2.2 if switch else 1.0, label=name)
                        if metric == "success_rate":
                            lo = [y[n] - mean("success_rate_lo", v) for n, v in enumerate(xs)]
                            hi = [mean("success_rate_hi", v) - y[n] for n, v in enumerate(xs)]
                            ax.errorbar([xpos[v] for v in xs], y, yerr=[lo, hi], capsize=2, **kw)
                        else:
                            ax.plot([xpos[v] for v in xs], y, **kw)
                if i == 0:
                    ax.set_title(f"{m}, {a} agents" if a != "any" else m, fontsize=9)
                if j == 0:
                    ax.set_ylabel(label, fontsize=8)
                if i == len(metrics) - 1:
                    ax.set_xlabel(axis)
                if metric == "success_rate":
                    ax.set_ylim(-0.02, 1.02)
                if not numeric:
                    ax.set_xticks(range(len(values)))
                    ax.set_xticklabels(values, rotation=30, fontsize=7)
                ax.grid(alpha=0.3)
        handles, labels = grid[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=8, loc="center left", bbox_to_anchor=(1.0, 0.5))
        fig.suptitle(f"sweep {os.path.basename(sweep_dir.rstrip('/'))} over {axis} "
                     "(95% Wilson intervals on success)", fontsize=10)
        fig.tight_layout(rect=(0, 0, 1, 0.97))
        save(fig, out_dir, f"sweep_{re.sub(r'[^A-Za-z0-9_.-]', '_', axis)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--run", required=True,
                        help="a run's, a sweep's or a training's results folder")
    args = parser.parse_args()
    run = workspace_path(args.run)
    kinds = {"summary.csv": "run", "sweep.csv": "sweep", "metrics.csv": "training"}
    kind = next((k for f, k in kinds.items() if os.path.exists(os.path.join(run, f))), None)
    if kind is None:
        sys.exit(f"error: {run}: no summary.csv (a finished run, or //experiments:summarize "
                 "--out=DIR of a partial one), sweep.csv (a sweep) or metrics.csv (a training)")
    root = os.environ.get("BUILD_WORKSPACE_DIRECTORY", os.getcwd())
    out_dir = os.path.join(run, "plots")
    os.makedirs(out_dir, exist_ok=True)
    print(f"plots of the {kind} -> {out_dir}")
    if kind == "run":
        summary = read_csv(os.path.join(run, "summary.csv"))
        claim_colours(list(dict.fromkeys(r["planner"] for r in summary)))
        plot_trajectories(run, root, out_dir)
        counts = {}
        for r in summary:
            counts.setdefault(r["map"], set()).add(r["agents"])
        plot_metrics(run, root, out_dir)
        if all(len(c) == 1 for c in counts.values()) and len(counts) > 1:
            plot_metrics_by_map(run, out_dir)  # e.g. the stress suite
        plot_usage(run, out_dir)
    elif kind == "sweep":
        plot_sweep(run, out_dir)
    else:
        plot_training([(os.path.basename(run.rstrip("/")), run)], out_dir,
                      f"training {os.path.basename(run.rstrip('/'))}")


if __name__ == "__main__":
    main()
