"""The paper's boundary test (Section 6.1): fault points drawn at random along the
equipment walls, one run each from the same start, success rate and final distances.

A point is *reached* when the run ends ``arrived`` with the front centre within 30 cm
of the fault and the footprint never came closer than 5 cm to the equipment (the goal of
scenarios/reproduce.py). Points are drawn uniformly by length along the equipment walls
with ``numpy.random.default_rng(seed)``; each point also has an ``arc`` coordinate along
the chain left wall (upwards), top wall (rightwards), right wall (downwards), bottom
(leftwards), used to find contiguous stretches of unreached points.

Goal (issue 5): at least 95 % reached, mean final distance of the reached points at most
18.7 cm (the paper's mean), any unreachable stretch located.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from fuzzyspec.output_files import OutputFolder, csv_text

from .batch import run_worlds
from .prepare import prepare
from .reproduce import GOAL_CLEARANCE_M, GOAL_FAULT_DISTANCE_M, NOT_THE_PAPERS
from .runner import RunResult
from .world import World

GOAL_SUCCESS_RATE = 0.95
GOAL_MEAN_DISTANCE_M = 0.187   # the paper's mean over its boundary test
CHAIN = ("left", "top", "right", "bottom")


@dataclass(frozen=True)
class WallPoint:
    wall: str
    along: float   # the wall's own coordinate: y on left/right, x on top/bottom (m)
    x: float
    y: float
    arc: float     # position along the chain of equipment walls (m)


@dataclass(frozen=True)
class PointResult:
    point: WallPoint
    outcome: str
    final_fault_distance_m: float
    min_equipment_clearance_m: float
    final_front: tuple[float, float]

    @property
    def reached(self) -> bool:
        return (self.outcome == "arrived" and self.final_fault_distance_m <= GOAL_FAULT_DISTANCE_M
                and self.min_equipment_clearance_m >= GOAL_CLEARANCE_M)


# -- sampling ---------------------------------------------------------------------------
def wall_chain(width: float, height: float, equipment: list[str]) -> list[tuple[str, float]]:
    """Equipment walls in chain order with their lengths."""
    lengths = {"left": height, "top": width, "right": height, "bottom": width}
    return [(w, lengths[w]) for w in CHAIN if w in equipment]


def point_on_chain(width: float, height: float, wall: str, t: float, arc: float) -> WallPoint:
    """The point ``t`` metres along ``wall`` in chain direction."""
    if wall == "left":
        return WallPoint(wall, t, 0.0, t, arc)
    if wall == "top":
        return WallPoint(wall, t, t, height, arc)
    if wall == "right":
        return WallPoint(wall, height - t, width, height - t, arc)
    return WallPoint(wall, width - t, width - t, 0.0, arc)


def sample_wall_points(width: float, height: float, equipment: list[str], n: int, seed: int) -> list[WallPoint]:
    """``n`` points uniform by length along the equipment walls, sorted along the chain."""
    chain = wall_chain(width, height, equipment)
    total = sum(length for _, length in chain)
    arcs = np.sort(np.random.default_rng(seed).uniform(0.0, total, n))
    points = []
    for arc in arcs:
        start = 0.0
        for wall, length in chain:
            if arc < start + length or wall == chain[-1][0]:
                points.append(point_on_chain(width, height, wall, float(min(arc - start, length)), float(arc)))
                break
            start += length
    return points


# -- running ------------------------------------------------------------------------------
def sweep_worlds(base: str | Path, points: list[WallPoint], overrides: tuple[str, ...] = ()):
    """The base scenario once per fault point (each checked as a world file is), with its
    controller (compiled once: every point shares it)."""
    return [prepare(base, tuple(overrides) + (f"fault.position.x={p.x!r}", f"fault.position.y={p.y!r}")) for p in points]


def point_result(point: WallPoint, result: RunResult) -> PointResult:
    m = result.metrics
    return PointResult(point, m["outcome"], m["final_fault_distance_m"], m["min_equipment_clearance_m"],
                       tuple(result.robot.front_centre()))


def run_point(base: str | Path, point: WallPoint, overrides: tuple[str, ...] = ()) -> PointResult:
    return run_sweep(base, [point], overrides=overrides)[0]


def run_sweep(base: str | Path, points: list[WallPoint], *, jobs: int = 1, overrides: tuple[str, ...] = (),
              on_progress: Callable[[int], None] | None = None, scheduler: str | None = None) -> list[PointResult]:
    """Every point's run, together (:func:`.batch.run_worlds`: the rule files load once);
    ``on_progress(n)`` after each chunk of n points."""
    prepared = sweep_worlds(base, points, overrides)
    results = run_worlds([p.world for p in prepared], controllers=[p.hierarchy for p in prepared], jobs=jobs,
                         scheduler=scheduler, on_chunk=on_progress)
    return [point_result(p, r) for p, r in zip(points, results)]


# -- summary ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Stretch:
    """A run of consecutive unreached points along the chain, bracketed by reached ones."""

    walls: tuple[str, ...]
    first: WallPoint
    last: WallPoint
    count: int
    reached_before: WallPoint | None   # the reached point just before it along the chain
    reached_after: WallPoint | None    # the reached point just after it

    def describe(self) -> str:
        def at(p: WallPoint) -> str:
            return f"{p.wall} wall ({p.x:.2f}, {p.y:.2f})"

        span = at(self.first) if self.count == 1 else f"{at(self.first)} to {at(self.last)}"
        bounds = [f"after {at(self.reached_before)}" if self.reached_before else "",
                  f"before {at(self.reached_after)}" if self.reached_after else ""]
        bounds = ", ".join(b for b in bounds if b)
        return f"{self.count} point{'s' if self.count > 1 else ''}: {span}" + (f" (reached {bounds})" if bounds else "")


def unreachable_stretches(results: list[PointResult]) -> list[Stretch]:
    ordered = sorted(results, key=lambda r: r.point.arc)
    stretches, run_ = [], []
    for i, r in enumerate(ordered + [None]):
        if r is not None and not r.reached:
            run_.append(i)
            continue
        if run_:
            before = ordered[run_[0] - 1].point if run_[0] > 0 else None
            after = ordered[run_[-1] + 1].point if run_[-1] + 1 < len(ordered) else None
            pts = [ordered[k].point for k in run_]
            walls = tuple(dict.fromkeys(p.wall for p in pts))
            stretches.append(Stretch(walls, pts[0], pts[-1], len(pts), before, after))
            run_ = []
    return stretches


def summarise(results: list[PointResult]) -> dict:
    reached = [r for r in results if r.reached]
    finals = [r.final_fault_distance_m for r in results]
    summary = {
        "points": len(results),
        "reached": len(reached),
        "success_rate": len(reached) / len(results) if results else 0.0,
        "mean_final_distance_reached_m": float(np.mean([r.final_fault_distance_m for r in reached])) if reached else None,
        "mean_final_distance_all_m": float(np.mean(finals)) if finals else None,
        "worst_final_distance_m": max(finals) if finals else None,
        "min_equipment_clearance_m": min(r.min_equipment_clearance_m for r in results) if results else None,
        "outcomes": {o: sum(r.outcome == o for r in results) for o in sorted({r.outcome for r in results})},
        "unreachable": [s.describe() for s in unreachable_stretches(results)],
    }
    summary["goal"] = goal_of(summary)
    return summary


def goal_of(summary: dict) -> dict:
    mean = summary["mean_final_distance_reached_m"]
    return {
        "success_rate": {"goal": f">= {GOAL_SUCCESS_RATE:.0%}", "met": summary["success_rate"] >= GOAL_SUCCESS_RATE},
        "mean_final_distance": {"goal": f"<= {100 * GOAL_MEAN_DISTANCE_M:.1f} cm",
                                "met": mean is not None and mean <= GOAL_MEAN_DISTANCE_M + 1e-12},
    }


def goal_met(summary: dict) -> bool:
    return all(g["met"] for g in summary["goal"].values())


def summary_markdown(summary: dict, base: str, seed: int, paper_applies: bool = True) -> str:
    """The sweep's table; ``paper_applies=False`` (``--set`` changed the world) leaves the paper's figures out."""
    def cm(v):
        return "—" if v is None else f"{100 * v:.1f} cm"

    def paper(text: str) -> str:
        return text if paper_applies else NOT_THE_PAPERS

    g = summary["goal"]
    lines = [
        f"Boundary sweep from `{base}`: {summary['points']} fault points on the equipment walls (seed {seed})."
        + ("" if paper_applies else " --set changed the world, so it differs from the paper's: its figures are not shown."), "",
        "| figure | paper | ours | goal | met |", "|---|---|---|---|---|",
        f"| reached (≤ 30 cm, clearance ≥ 5 cm) | {paper('all but the right wall below (0, 0.668)')} | "
        f"{summary['reached']}/{summary['points']} ({summary['success_rate']:.0%}) | {g['success_rate']['goal']} | "
        f"{'yes' if g['success_rate']['met'] else '**no**'} |",
        f"| mean front centre to fault, reached points | {paper('18.7 cm')} | {cm(summary['mean_final_distance_reached_m'])} | "
        f"{g['mean_final_distance']['goal']} | {'yes' if g['mean_final_distance']['met'] else '**no**'} |",
        f"| worst front centre to fault | — | {cm(summary['worst_final_distance_m'])} | | |",
        f"| min clearance to equipment | {paper('kept safe')} | {cm(summary['min_equipment_clearance_m'])} | | |",
        "",
        "Unreached: " + ("; ".join(summary["unreachable"]) if summary["unreachable"] else "none"),
    ]
    return "\n".join(lines)


# -- output ---------------------------------------------------------------------------------
def results_csv(results: list[PointResult]) -> str:
    head = ["wall", "along_m", "x_m", "y_m", "arc_m", "outcome", "final_fault_distance_m",
            "min_equipment_clearance_m", "final_front_x_m", "final_front_y_m", "reached"]
    return csv_text([head] + [[r.point.wall, f"{r.point.along:.4f}", f"{r.point.x:.4f}", f"{r.point.y:.4f}",
                               f"{r.point.arc:.4f}", r.outcome, f"{r.final_fault_distance_m:.4f}",
                               f"{r.min_equipment_clearance_m:.4f}", f"{r.final_front[0]:.4f}",
                               f"{r.final_front[1]:.4f}", "yes" if r.reached else "no"] for r in results])


def outcome_class(r: PointResult) -> str:
    if r.reached:
        return "reached"
    if r.outcome == "collision":
        return "collision"
    if r.outcome == "arrived":
        return "arrived, too close to equipment"
    return r.outcome


CLASS_STYLE = {
    "reached": dict(color="tab:green", marker="o"),
    "arrived, too close to equipment": dict(color="tab:purple", marker="s"),
    "stalled": dict(color="tab:red", marker="v"),
    "timeout": dict(color="tab:orange", marker="D"),
    "collision": dict(color="black", marker="x"),
}


def draw_sweep(world: World, results: list[PointResult], summary: dict, folder: OutputFolder, name: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from .robot import Robot, footprint_of

    fig, ax = plt.subplots(figsize=(6.8, 5.6), layout="constrained")
    ax.add_patch(Polygon([(0, 0), (world.width, 0), (world.width, world.height), (0, world.height)], closed=True,
                         fill=False, edgecolor="0.75", linewidth=0.8))
    for wall in world.equipment:
        ax.plot([wall.a[0], wall.b[0]], [wall.a[1], wall.b[1]], color="0.3", linewidth=4, solid_capstyle="butt")
    m = world.protection_margin
    ax.add_patch(Polygon([(m, 0), (m, world.height - m), (world.width - m, world.height - m), (world.width - m, 0)],
                         closed=False, fill=False, edgecolor="0.5", linestyle="--", linewidth=0.8))
    robot = Robot.at_centre(world.profile, *world.start)
    ax.add_patch(Polygon(footprint_of(world.profile, robot.state).corners(), closed=True, facecolor="tab:blue",
                         alpha=0.35, label="start"))
    for r in results:  # each final front centre, joined to its fault point
        ax.plot([r.point.x, r.final_front[0]], [r.point.y, r.final_front[1]], color="0.6", linewidth=0.6)
    for cls, style in CLASS_STYLE.items():
        chosen = [r for r in results if outcome_class(r) == cls]
        if chosen:
            ax.scatter([r.point.x for r in chosen], [r.point.y for r in chosen], s=28, zorder=5,
                       label=f"{cls} ({len(chosen)})", clip_on=False, **style)
    mean = summary["mean_final_distance_reached_m"]
    ax.set_title(f"boundary sweep: {summary['reached']}/{summary['points']} reached, mean "
                 f"{'—' if mean is None else f'{100 * mean:.1f}'} cm, worst {100 * summary['worst_final_distance_m']:.1f} cm",
                 fontsize=10)
    ax.set_xlim(-0.25, world.width + 0.25)
    ax.set_ylim(-0.35, world.height + 0.25)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower left", bbox_to_anchor=(1.01, 0.0), fontsize=8, frameon=False)
    try:
        return folder.save_figure(name, fig, dpi=100)
    finally:
        plt.close(fig)


OUTPUTS = {"csv": "sweep.csv", "json": "sweep.json", "markdown": "sweep.md", "png": "sweep.png"}


def write_outputs(base: str, world: World, results: list[PointResult], summary: dict, seed: int,
                  out: OutputFolder, paper_applies: bool = True) -> dict[str, Path]:
    """sweep.csv, sweep.json, sweep.md and sweep.png, under the output-file rule."""
    out.check(OUTPUTS.values())
    runs = [dict(asdict(r.point), outcome=r.outcome, reached=r.reached, final_fault_distance_m=r.final_fault_distance_m,
                 min_equipment_clearance_m=r.min_equipment_clearance_m) for r in results]
    return {"csv": out.write_text(OUTPUTS["csv"], results_csv(results)),
            "json": out.write_text(OUTPUTS["json"], json.dumps({"base": base, "seed": seed, **summary, "runs": runs},
                                                               indent=2) + "\n"),
            "markdown": out.write_text(OUTPUTS["markdown"], summary_markdown(summary, base, seed, paper_applies) + "\n"),
            "png": draw_sweep(world, results, summary, out, OUTPUTS["png"])}

