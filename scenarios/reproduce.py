"""Reproduce the paper's Section 6: run every scenario under ``scenarios/paper/``, check
it against our goal and write a side-by-side report (report.md, report.csv).

The goal for every scenario (issue 5; a bar higher than the paper's):

* **arrives**: the run ends ``arrived`` with the front centre within 30 cm of the fault;
* **never touches anything**: footprint clearance ≥ 5 cm to the equipment and to every
  obstacle, over the whole run;
* **shows the behaviour the paper describes**, where the scenario's ``reference.expect``
  names it, checked from the logged modes, priority obstacle and steering command:
  ``never_leaves_navigation``, ``avoids_to`` (sign of the steering command summed over the
  first avoidance episode), ``returns_to_navigation`` (an avoidance episode, and the run
  ends in navigation), ``priority_sequence`` (the obstacles avoided, in order, repeats
  collapsed, must begin with the given list).

Each scenario runs in its own folder (metrics.json, trajectory.csv, the PNG panels) plus
``goals.json`` with the checks; ``jobs > 1`` runs scenarios in worker processes.
"""

from __future__ import annotations

import dataclasses
import json
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable, Iterable

from fuzzyspec.output_files import OutputFolder, csv_text

from . import catalog
from .batch import run_batch, run_worlds
from .controller import NAVIGATION
from .prepare import prepare
from .provenance import changes_world, paper_applies
from .runner import RunResult, write_outputs
from .runner import output_names as run_output_names
from .world import CLEAN_CLEARANCE_M

GOAL_FAULT_DISTANCE_M = 0.30
GOAL_CLEARANCE_M = CLEAN_CLEARANCE_M
GROUP_ORDER = ("nav", "static", "moving", "multi")
NOT_THE_PAPERS = "n/a"  # the paper column when --set changed the world: its figures are for another one
PANELS = ("trajectory", "speed", "steering")
GOALS = "goals.json"   # one scenario's checks, beside its run files
REPORT = {"markdown": "report.md", "csv": "report.csv"}


# -- which scenarios ----------------------------------------------------------------
def paper_directory() -> Path:
    return catalog.directory() / "paper"


def table_order(path: Path) -> tuple[int, str]:
    """nav-a … nav-f, static-1 … 3, moving-1 … 6, multi-1 … 2 (the paper's order)."""
    group = path.stem.split("-")[0]
    rank = GROUP_ORDER.index(group) if group in GROUP_ORDER else len(GROUP_ORDER)
    return rank, path.stem


def paper_scenarios() -> list[Path]:
    return sorted(paper_directory().glob("*.yaml"), key=table_order)


def select_scenarios(names: Iterable[str]) -> list[Path]:
    """Scenario files by name (``nav-a``), by path, or all of scenarios/paper/ when empty."""
    names = list(names)
    if not names:
        return paper_scenarios()
    by_name = {p.stem: p for p in paper_scenarios()}
    chosen = []
    for name in names:
        if name in by_name:
            chosen.append(by_name[name])
        elif Path(name).is_file():
            chosen.append(Path(name))
        else:
            raise LookupError(f"no paper scenario '{name}'; known: {', '.join(by_name)}")
    return chosen


# -- the behaviour log and its checks ------------------------------------------------
@dataclass(frozen=True)
class Step:
    """What the behaviour checks read from one control step."""

    mode: str
    priority: str | None
    steering_cmd_deg: float


def behaviour_log(result: RunResult) -> list[Step]:
    import math

    return [Step(s.decision.mode, s.decision.priority, math.degrees(s.steering_cmd)) for s in result.samples]


def avoidance_episodes(log: list[Step]) -> list[list[Step]]:
    """Maximal runs of consecutive steps not in navigation mode."""
    episodes, current = [], []
    for step in log:
        if step.mode != NAVIGATION:
            current.append(step)
        elif current:
            episodes.append(current)
            current = []
    if current:
        episodes.append(current)
    return episodes


def never_leaves_navigation(log: list[Step]) -> bool:
    return all(step.mode == NAVIGATION for step in log)


def first_avoidance_side(log: list[Step]) -> str | None:
    """``left``/``right``: the sign of the steering command summed over the first avoidance."""
    episodes = avoidance_episodes(log)
    if not episodes:
        return None
    total = sum(step.steering_cmd_deg for step in episodes[0])
    return "left" if total > 0 else "right" if total < 0 else None


def returns_to_navigation(log: list[Step]) -> bool:
    return bool(avoidance_episodes(log)) and log[-1].mode == NAVIGATION


def avoided_sequence(log: list[Step]) -> list[str]:
    """The priority obstacles of the avoidance steps, in order, repeats collapsed."""
    sequence: list[str] = []
    for step in log:
        if step.mode != NAVIGATION and step.priority and (not sequence or sequence[-1] != step.priority):
            sequence.append(step.priority)
    return sequence


# -- checks -----------------------------------------------------------------------------
@dataclass(frozen=True)
class Check:
    """One row of the report: a scenario's metric, the paper's figure, ours, the goal."""

    scenario: str
    metric: str
    paper: str
    ours: str
    goal: str
    met: bool


def _cm(metres: float | None) -> str:
    return "—" if metres is None else f"{100 * metres:.1f}"


def _paper_obstacle(reference: dict, name: str) -> float | None:
    value = reference.get("min_obstacle_clearance_m")
    return value.get(name) if isinstance(value, dict) else value


def metric_checks(name: str, metrics: dict) -> list[Check]:
    """Arrival, final distance and clearances against the goal, beside the paper's figures."""
    if not paper_applies(metrics):
        return [dataclasses.replace(c, paper=NOT_THE_PAPERS) for c in metric_checks(name, {**metrics, "provenance": None})]
    ref = metrics.get("reference") or {}
    final = metrics["final_fault_distance_m"]
    equipment = metrics["min_equipment_clearance_m"]
    checks = [
        Check(name, "outcome", "arrived", metrics["outcome"], "arrived", metrics["outcome"] == "arrived"),
        Check(name, "front centre to fault (cm)", _cm(ref.get("final_fault_distance_m")), _cm(final),
              f"≤ {100 * GOAL_FAULT_DISTANCE_M:.0f}", final <= GOAL_FAULT_DISTANCE_M),
        Check(name, "min clearance to equipment (cm)", _cm(ref.get("min_equipment_clearance_m")), _cm(equipment),
              f"≥ {100 * GOAL_CLEARANCE_M:.0f}", equipment >= GOAL_CLEARANCE_M),
    ]
    for obstacle, gap in (metrics["min_obstacle_clearance_m"]["per_obstacle"] or {}).items():
        checks.append(Check(name, f"min clearance to {obstacle} (cm)", _cm(_paper_obstacle(ref, obstacle)), _cm(gap),
                            f"≥ {100 * GOAL_CLEARANCE_M:.0f}", gap >= GOAL_CLEARANCE_M))
    return checks


def behaviour_checks(name: str, expect: dict | None, log: list[Step]) -> list[Check]:
    """The paper's narrative for this scenario, as far as ``reference.expect`` states it."""
    expect = expect or {}
    checks = []
    if expect.get("never_leaves_navigation"):
        modes = sorted({s.mode for s in log})
        checks.append(Check(name, "never leaves navigation", "yes", "yes" if modes == [NAVIGATION] else
                            "no (" + ", ".join(modes) + ")", "yes", never_leaves_navigation(log)))
    if expect.get("avoids_to"):
        side = first_avoidance_side(log)
        checks.append(Check(name, "first avoidance turns", expect["avoids_to"], side or "no avoidance",
                            expect["avoids_to"], side == expect["avoids_to"]))
    if expect.get("returns_to_navigation"):
        ok = returns_to_navigation(log)
        checks.append(Check(name, "returns to navigation", "yes", "yes" if ok else "no", "yes", ok))
    if expect.get("priority_sequence"):
        wanted, seen = list(expect["priority_sequence"]), avoided_sequence(log)
        checks.append(Check(name, "avoids, in order", " → ".join(wanted), " → ".join(seen) or "none",
                            " → ".join(wanted) + " first", seen[: len(wanted)] == wanted))
    return checks


# -- running ------------------------------------------------------------------------------
def summary_of(result: RunResult, folder: OutputFolder) -> dict:
    """Write one scenario's outputs into ``folder``; return its metrics and checks."""
    world = result.world
    write_outputs(result, folder)
    metrics = result.metrics
    expect = (metrics.get("reference") or {}).get("expect")
    behaviour = behaviour_checks(world.name, expect, behaviour_log(result))
    if not paper_applies(metrics):
        behaviour = [dataclasses.replace(c, paper=NOT_THE_PAPERS) for c in behaviour]
    checks = metric_checks(world.name, metrics) + behaviour
    summary = {"scenario": world.name, "description": world.description, "folder": str(folder.root),
               "metrics": metrics, "checks": [asdict(c) for c in checks],
               "met": all(c.met for c in checks)}
    folder.write_text(GOALS, json.dumps(summary, indent=2) + "\n")
    return summary


def output_names(paths: list[Path]) -> list[str]:
    """Every file :func:`run_all` and :func:`write_report` write below the output folder."""
    runs = [f"{p.stem}/{name}" for p in paths for name in [*run_output_names(), GOALS]]
    return runs + list(REPORT.values())


def run_one(path: str | Path, folder: OutputFolder, overrides: tuple[str, ...] = ()) -> dict:
    """Run one scenario into ``folder``; return its metrics and checks."""
    prepared = prepare(path, overrides)
    return summary_of(run_batch([prepared.world], prepared.hierarchy)[0], folder)


def run_all(paths: list[Path], out: OutputFolder, *, jobs: int = 1, overrides: tuple[str, ...] = (),
            on_done: Callable[[dict], None] | None = None, scheduler: str | None = None) -> list[dict]:
    """Every scenario into ``out/NAME/``, in table order: simulated together (lockstep, on
    the cluster at ``scheduler`` if given), then each one's outputs written, in ``jobs``
    worker processes when ``jobs > 1`` (drawing the panels is the slow part)."""
    prepared = [prepare(p, overrides) for p in paths]
    results = run_worlds([p.world for p in prepared], controllers=[p.hierarchy for p in prepared], jobs=jobs,
                         scheduler=scheduler, keep_samples=True)
    tasks = [(p, r, out.sub(p.stem)) for p, r in zip(paths, results)]
    summaries: dict[str, dict] = {}
    if jobs <= 1:
        for path, result, folder in tasks:
            summaries[path.stem] = summary_of(result, folder)
            if on_done:
                on_done(summaries[path.stem])
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(summary_of, result, folder): path.stem for path, result, folder in tasks}
            for future in as_completed(futures):
                summaries[futures[future]] = future.result()
                if on_done:
                    on_done(summaries[futures[future]])
    return [summaries[p.stem] for p in paths]


def all_checks(summaries: list[dict]) -> list[Check]:
    return [Check(**c) for s in summaries for c in s["checks"]]


def missed(summaries: list[dict]) -> list[Check]:
    return [c for c in all_checks(summaries) if not c.met]


# -- the report ---------------------------------------------------------------------------
def markdown_table(checks: list[Check]) -> str:
    """The side-by-side table: one row per scenario and metric."""
    lines = ["| scenario | metric | paper | ours | goal | met |", "|---|---|---|---|---|---|"]
    previous = None
    for c in checks:
        shown = c.scenario if c.scenario != previous else ""
        previous = c.scenario
        lines.append(f"| {shown} | {c.metric} | {c.paper} | {c.ours} | {c.goal} | {'yes' if c.met else '**no**'} |")
    return "\n".join(lines)


def checks_csv(checks: list[Check]) -> str:
    return csv_text([["scenario", "metric", "paper", "ours", "goal", "met"]] +
                    [[c.scenario, c.metric, c.paper, c.ours, c.goal, "yes" if c.met else "no"] for c in checks])


def scenario_section(summary: dict, out: Path) -> str:
    name, m = summary["scenario"], summary["metrics"]
    folder = Path(summary["folder"]).resolve().relative_to(out.resolve()).as_posix()
    source = (m.get("reference") or {}).get("source", "")
    verdict = "meets the goal" if summary["met"] else "**misses the goal**"
    lines = [f"### {name}: {m['outcome']}, {verdict}", "", f"*{source}*", "", summary["description"].strip(), "",
             markdown_table([Check(**c) for c in summary["checks"]]), "",
             f"time {m['duration_s']:.1f} s, mode switches {m['mode_switches']}, time in mode "
             + ", ".join(f"{k} {v:.1f} s" for k, v in m["time_in_mode_s"].items()), ""]
    lines += [" ".join(f"![{name} {panel}]({folder}/{panel}.png)" for panel in PANELS), ""]
    return "\n".join(lines)


def overrides_note(overrides: tuple[str, ...] | list[str]) -> str:
    """What the report says about ``--set``: which items, and whether the paper's figures still apply."""
    if not overrides:
        return ""
    note = "Run with --set " + ", --set ".join(f"`{o}`" for o in overrides) + "."
    changed = changes_world(list(overrides))
    if changed:
        note += (f" {', '.join(f'`{c}`' for c in changed)} changed the worlds, so they differ from the paper's: "
                 f"the paper's figures are not shown ('{NOT_THE_PAPERS}').")
    return note


def report_markdown(summaries: list[dict], out: Path, extra: str = "", overrides: tuple[str, ...] = ()) -> str:
    checks = all_checks(summaries)
    failed = missed(summaries)
    head = [
        "# Reproducing the paper's Section 6", "",
        f"{len(summaries)} scenarios, {sum(s['met'] for s in summaries)} meet the goal "
        f"(arrived within {100 * GOAL_FAULT_DISTANCE_M:.0f} cm; clearance ≥ {100 * GOAL_CLEARANCE_M:.0f} cm to equipment "
        "and every obstacle, from the 429 × 190 mm footprint; the behaviour the paper describes). "
        "Distances in cm; 'paper' is the figure the paper reports (— where it gives none).", "",
    ]
    if overrides:
        head += [overrides_note(overrides), ""]
    if failed:
        head += ["Missed: " + "; ".join(f"{c.scenario} {c.metric} ({c.ours}, goal {c.goal})" for c in failed), ""]
    body = ["## Side by side", "", markdown_table(checks), ""]
    if extra:
        body += [extra, ""]
    body += ["## Scenarios", ""] + [scenario_section(s, out) for s in summaries]
    return "\n".join(head + body)


def write_report(summaries: list[dict], out: OutputFolder, extra: str = "",
                 overrides: tuple[str, ...] = ()) -> dict[str, Path]:
    return {"markdown": out.write_text(REPORT["markdown"], report_markdown(summaries, out.root, extra, overrides) + "\n"),
            "csv": out.write_text(REPORT["csv"], checks_csv(all_checks(summaries)))}
