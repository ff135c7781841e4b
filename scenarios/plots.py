"""Figures of a run in the manner of the paper's Figures 26–36 (matplotlib, Agg).

trajectory.png: the cell with equipment walls, the protection boundary, the fault,
the obstacles and their paths, the robot's path coloured by mode and its footprint
every few seconds. A moving obstacle is drawn where it starts (dashed outline), where
it is at the end (filled) and, with the robot's footprint at that moment, where it came
closest to the robot (hatched); both paths carry the same time marks, so a reader can
tell whether robot and obstacle met. speed.png and steering.png: over time, with
avoidance intervals shaded. summary.png: the three side by side. Every panel names
its scenario.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from fuzzyspec.output_files import OutputFolder  # noqa: E402

from .controller import AVOID_DYNAMIC, AVOID_STATIC, NAVIGATION  # noqa: E402
from .geometry import rectangle_circle_clearance  # noqa: E402
from .robot import footprint_of, RobotState  # noqa: E402

MODE_COLOURS = {NAVIGATION: "tab:blue", AVOID_STATIC: "tab:red", AVOID_DYNAMIC: "tab:orange", "mpc": "tab:gray"}
MODE_LABELS = {NAVIGATION: "navigation", AVOID_STATIC: "static avoidance", AVOID_DYNAMIC: "dynamic avoidance",
               "mpc": "MPC baseline"}  # "mpc": scenarios/mpc.py (controller kind mpc)
OBSTACLE_COLOURS = ["tab:purple", "tab:green", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"]
FOOTPRINT_EVERY_S = 3.0
TIME_MARK_CHOICES_S = (1, 2, 5, 10, 15, 20, 30, 60, 120, 300)
MOST_TIME_MARKS = 8


def _footprint(result, sample):
    profile = result.world.profile
    off = profile.centre_ahead_of_rear_axle_m
    rear = RobotState(sample.x - off * math.cos(sample.heading), sample.y - off * math.sin(sample.heading),
                      sample.heading, sample.speed, sample.steering)
    return footprint_of(profile, rear)


def _footprint_polygon(result, sample, **style) -> Polygon:
    return Polygon(_footprint(result, sample).corners(), closed=True, **style)


def time_mark_spacing(duration_s: float) -> float:
    """The first of 1, 2, 5, 10, … s that puts at most MOST_TIME_MARKS marks on a path."""
    return next((c for c in TIME_MARK_CHOICES_S if duration_s / c <= MOST_TIME_MARKS), TIME_MARK_CHOICES_S[-1])


def closest_approach(result, obstacle) -> tuple[int, float]:
    """The sample at which the robot's footprint came closest to ``obstacle``, and that clearance."""
    gaps = [rectangle_circle_clearance(_footprint(result, s), *obstacle.position(s.t), obstacle.radius)
            for s in result.samples]
    i = min(range(len(gaps)), key=gaps.__getitem__)
    return i, gaps[i]


def _time_marks(ax, points: list[tuple[float, float]], times: list[float], colour: str) -> None:
    for (x, y), t in zip(points, times):
        ax.plot(x, y, marker="o", markersize=3.5, color=colour, markeredgecolor="white", markeredgewidth=0.5,
                zorder=6)
        ax.annotate(f"{t:g}", (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6.5, color=colour,
                    zorder=6)


def draw_obstacle(ax, result, k: int, obstacle, marks: list[float]) -> None:
    colour = OBSTACLE_COLOURS[k % len(OBSTACLE_COLOURS)]
    path = result.obstacle_paths[obstacle.name]  # positions at t = 0, step, 2 step, ...
    if len(set(path)) == 1:
        ax.add_patch(Circle(path[0], obstacle.radius, facecolor=colour, alpha=0.35, edgecolor=colour,
                            label=f"obstacle {obstacle.name}"))
        return
    step, name = result.world.step, obstacle.name
    ax.plot(*zip(*path), color=colour, linestyle=":", linewidth=1.2, label=f"{name}: path")
    ax.add_patch(Circle(path[0], obstacle.radius, fill=False, edgecolor=colour, linestyle="--", linewidth=1,
                        label=f"{name} at t = 0"))
    ax.add_patch(Circle(path[-1], obstacle.radius, facecolor=colour, alpha=0.35, edgecolor=colour,
                        label=f"{name} at the end ({(len(path) - 1) * step:.0f} s)"))
    i, gap = closest_approach(result, obstacle)
    sample = result.samples[i]
    ax.add_patch(Circle(obstacle.position(sample.t), obstacle.radius, fill=False, edgecolor=colour, hatch="////",
                        linewidth=1.2, label=f"{name} closest ({sample.t:.1f} s, {100 * gap:.1f} cm)"))
    ax.add_patch(_footprint_polygon(result, sample, fill=False, edgecolor=colour, linewidth=1.8, zorder=5))
    kept = [t for t in marks if round(t / step) < len(path)]
    _time_marks(ax, [path[int(round(t / step))] for t in kept], kept, colour)


def draw_cell(ax, result) -> None:
    w = result.world
    ax.add_patch(Polygon([(0, 0), (w.width, 0), (w.width, w.height), (0, w.height)], closed=True,
                         fill=False, edgecolor="0.75", linewidth=0.8))
    m = w.protection_margin
    for i, wall in enumerate(w.equipment):
        (ax0, ay0), (bx, by) = wall.a, wall.b
        ax.plot([ax0, bx], [ay0, by], color="0.25", linewidth=5, solid_capstyle="butt",
                label="equipment" if i == 0 else None)
        # protection boundary: the wall moved m into the cell
        nx, ny = _inward_normal(wall, w)
        ax.plot([ax0 + m * nx, bx + m * nx], [ay0 + m * ny, by + m * ny], color="0.35", linestyle="--",
                linewidth=1, label="protection boundary" if i == 0 else None)
    ax.plot(*w.fault, marker="*", markersize=16, color="gold", markeredgecolor="black", linestyle="none",
            label="fault point", zorder=5)
    ax.set_xlim(-0.2, w.width + 0.2)
    ax.set_ylim(-0.35, w.height + 0.2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _inward_normal(wall, w) -> tuple[float, float]:
    return {"left": (1.0, 0.0), "right": (-1.0, 0.0), "bottom": (0.0, 1.0), "top": (0.0, -1.0)}[wall.name]


def draw_trajectory(ax, result) -> None:
    draw_cell(ax, result)
    samples = result.samples
    every = time_mark_spacing(result.duration)
    marks = [every * j for j in range(1, int(result.duration // every) + 1)]
    for k, o in enumerate(result.world.obstacles):
        draw_obstacle(ax, result, k, o, marks)
    # the robot's path, coloured by mode: one line per stretch in one mode (not per step)
    seen = set()
    for first, last in mode_stretches(samples):
        mode = samples[first].decision.mode
        label = MODE_LABELS[mode] if mode not in seen else None
        seen.add(mode)
        stretch = samples[first:last + 2]  # up to the next stretch's first point, so the path is unbroken
        ax.plot([s.x for s in stretch], [s.y for s in stretch], color=MODE_COLOURS[mode], linewidth=2, label=label)
    step = max(1, int(round(FOOTPRINT_EVERY_S / result.world.step)))
    for s in samples[::step]:
        ax.add_patch(_footprint_polygon(result, s, fill=False, edgecolor="0.55", linewidth=0.6))
    final = result.robot
    ax.add_patch(Polygon(final.footprint().corners(), closed=True, facecolor="tab:blue", alpha=0.3,
                         edgecolor="tab:blue", label="robot (final)"))
    fx, fy = final.front_centre()
    ax.plot(fx, fy, marker="o", markersize=3, color="black")
    by_time = [samples[min(int(round(t / result.world.step)), len(samples) - 1)] for t in marks]
    _time_marks(ax, [(s.x, s.y) for s in by_time], marks, "0.15")
    ax.plot([], [], marker="o", markersize=3.5, color="0.15", linestyle="none", label=f"time marks every {every:g} s")
    ax.set_title(f"{result.world.name}: {result.outcome}, front centre to fault "
                 f"{100 * result.final_fault_distance:.1f} cm")
    ax.legend(loc="lower left", bbox_to_anchor=(1.01, 0.0), fontsize=8, frameon=False)


def mode_stretches(samples) -> list[tuple[int, int]]:
    """(first, last) indices of the maximal runs of steps in one mode, among all but the last sample
    (a step's colour is the mode it was decided in, drawn to the next sample)."""
    stretches, first = [], 0
    for i in range(1, len(samples) - 1):
        if samples[i].decision.mode != samples[first].decision.mode:
            stretches.append((first, i - 1))
            first = i
    if len(samples) > 1:
        stretches.append((first, len(samples) - 2))
    return stretches


def _shade_avoidance(ax, result) -> None:
    samples, dt = result.samples, result.world.step
    start = None
    for i, s in enumerate(samples + [None]):
        avoiding = s is not None and s.decision.mode != NAVIGATION
        if avoiding and start is None:
            start = (i, s.decision.mode)
        elif not avoiding and start is not None:
            i0, mode = start
            ax.axvspan(samples[i0].t, samples[i - 1].t + dt, color=MODE_COLOURS[mode], alpha=0.12, linewidth=0)
            start = None


def draw_speed(ax, result) -> None:
    t = [s.t for s in result.samples]
    ax.plot(t, [s.speed for s in result.samples], color="tab:blue", label="speed v")
    ax.axhline(0.1, color="0.5", linestyle=":", linewidth=1, label="desired 0.1 m/s")
    _shade_avoidance(ax, result)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (m/s)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{result.world.name}: speed", fontsize=10)


def draw_steering(ax, result) -> None:
    t = [s.t for s in result.samples]
    lim = math.degrees(result.world.profile.max_steering_rad)
    ax.plot(t, [math.degrees(s.steering_cmd) for s in result.samples], color="tab:gray", linewidth=1,
            label="commanded δ_cmd")
    ax.plot(t, [math.degrees(s.steering) for s in result.samples], color="tab:red", label="wheel angle δ")
    for y in (lim, -lim):
        ax.axhline(y, color="0.5", linestyle=":", linewidth=1)
    _shade_avoidance(ax, result)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("wheel angle (deg, + left)")  # short: the summary's half-height panel must not clip it
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{result.world.name}: front-wheel steering angle", fontsize=10)


PANELS = {"trajectory": (draw_trajectory, (7.5, 5.5)), "speed": (draw_speed, (6, 3.5)),
          "steering": (draw_steering, (6, 3.5))}


def panel_figure(name: str, result) -> plt.Figure:
    """One panel alone (trajectory, speed or steering), as written to NAME.png."""
    draw, size = PANELS[name]
    fig, ax = plt.subplots(figsize=size, layout="constrained")
    draw(ax, result)
    return fig


def summary_figure(result) -> plt.Figure:
    fig = plt.figure(figsize=(15, 6.0), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[1.3, 1])
    draw_trajectory(fig.add_subplot(grid[:, 0]), result)
    draw_speed(fig.add_subplot(grid[0, 1]), result)
    draw_steering(fig.add_subplot(grid[1, 1]), result)
    return fig


def write_panels(result, folder: OutputFolder) -> dict[str, Path]:
    """NAME.png for every panel and summary.png, into ``folder`` (fuzzyspec/output_files.py)."""
    files = {}
    for name in PANELS:
        files[name + "_png"] = _save(folder, f"{name}.png", panel_figure(name, result), dpi=130)
    files["summary_png"] = _save(folder, "summary.png", summary_figure(result), dpi=110)
    return files


def _save(folder: OutputFolder, name: str, fig: plt.Figure, **savefig) -> Path:
    try:
        return folder.save_figure(name, fig, **savefig)
    finally:
        plt.close(fig)


def write_animation(result, folder: OutputFolder, name: str, *, frames: int = 120, fps: int = 15) -> Path:
    from matplotlib.animation import FuncAnimation, PillowWriter

    fig, ax = plt.subplots(figsize=(5.5, 5.5), layout="constrained")
    draw_cell(ax, result)
    samples = result.samples
    stride = max(1, len(samples) // frames)
    picks = samples[::stride] + [samples[-1]]
    (trail,) = ax.plot([], [], color="tab:blue", linewidth=1.5)
    body = ax.add_patch(_footprint_polygon(result, picks[0], facecolor="tab:blue", alpha=0.4))
    discs = []
    for k, o in enumerate(result.world.obstacles):
        colour = OBSTACLE_COLOURS[k % len(OBSTACLE_COLOURS)]
        discs.append((o, ax.add_patch(Circle(o.position(0.0), o.radius, color=colour, alpha=0.4))))
    label = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=9)

    def update(i: int):
        s = picks[i]
        upto = [p for p in samples if p.t <= s.t]
        trail.set_data([p.x for p in upto], [p.y for p in upto])
        body.set_xy(_footprint_polygon(result, s).get_xy())
        body.set_facecolor(MODE_COLOURS[s.decision.mode])
        for o, disc in discs:
            disc.center = o.position(s.t)
        label.set_text(f"t = {s.t:5.1f} s  {MODE_LABELS[s.decision.mode]}")
        return [trail, body, label] + [d for _, d in discs]

    anim = FuncAnimation(fig, update, frames=len(picks), blit=False)
    try:
        return folder.write_with(name, lambda temporary: anim.save(temporary, writer=PillowWriter(fps=fps)))
    finally:
        plt.close(fig)
