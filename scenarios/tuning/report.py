"""What a closed-loop tune writes beside the tuned files: report.md, convergence.png,
summary.json, progress.csv (one row per generation) and results.csv (one row per world
and controller of the closing runs)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Sequence

from fuzzyspec.output_files import OutputFolder

from ..evaluate import wilson_interval
from .checkpoint import Checkpoint
from .objective import Record, Score
from .rewrite import Change, shown
from .tuner import RULES_FOLDER, Setup, rule_copies

REPORT_FILES = ("report.md", "convergence.png", "summary.json", "progress.csv", "results.csv")
RATES = (("clean success", lambda r: r.clean_success), ("arrived", lambda r: r.arrived),
         ("collision", lambda r: r.collision), ("equipment contact", lambda r: r.equipment_contact),
         ("obstacle contact", lambda r: r.obstacle_contact))


def rate_cell(records: Sequence[Record], test) -> str:
    n = len(records)
    k = sum(bool(test(r)) for r in records)
    lo, hi = wilson_interval(k, n)
    return f"{k}/{n} = {100 * k / n:.0f} % ({100 * lo:.0f}–{100 * hi:.0f})" if n else "—"


def rates(records: Sequence[Record]) -> dict:
    n = len(records)
    out = {}
    for label, test in RATES:
        k = sum(bool(test(r)) for r in records)
        out[label.replace(" ", "_")] = {"k": k, "n": n, "rate": k / n if n else None,
                                        "interval_95": list(wilson_interval(k, n))}
    return out


def comparison_table(records: dict[str, list[Record]], scores: dict[str, Score]) -> str:
    head = "| suite | controller | " + " | ".join(label for label, _ in RATES) + " | objective (contacts, terms) |"
    lines = [head, "|---|---|" + "---|" * len(RATES) + "---|"]
    for name, group in records.items():
        controller, suite = name.split("/")
        s = scores.get(name)
        objective = f"{s.objective:.4f} ({s.contacts:g}, {s.terms:.4f})" if s else "—"
        lines.append(f"| {'held-out' if suite == 'validation' else suite} | {controller} | "
                     + " | ".join(rate_cell(group, test) for _, test in RATES) + f" | {objective} |")
    return "\n".join(lines)


def family_table(setup: Setup, records: dict[str, list[Record]]) -> str:
    lines = ["| suite | group | n | start: clean success | tuned: clean success |", "|---|---|---:|---|---|"]
    for suite, worlds in (("train", setup.train), ("validation", setup.validation)):
        groups = sorted({w.group for w in worlds})
        for group in groups:
            idx = [i for i, w in enumerate(worlds) if w.group == group]
            cells = []
            for controller in ("start", "tuned"):
                chosen = records.get(f"{controller}/{suite}") or []
                cells.append(rate_cell([chosen[i] for i in idx], RATES[0][1]) if chosen else "—")
            lines.append(f"| {'held-out' if suite == 'validation' else suite} | {group} | {len(idx)} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


def moved_table(setup: Setup, written: dict[str, float]) -> str:
    rows = []
    for p in setup.space.parameters:
        new = written[p.name]
        rows.append((abs(new - p.start) / (p.high - p.low), p, new))
    rows.sort(key=lambda r: -r[0])
    lines = ["| parameter | unit | start | tuned | bounds | moved (share of range) |", "|---|---|---:|---:|---|---:|"]
    for share, p, new in rows:
        lines.append(f"| {p.name} | {p.unit or ''} | {shown(p.start)} | {shown(new)} | [{shown(p.low)}, {shown(p.high)}] "
                     f"| {100 * share:.1f} % |")
    return "\n".join(lines)


def convergence_figure(generations: list[dict]):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7, 4), layout="constrained")
    ax = fig.add_subplot()
    g = [row["generation"] for row in generations]
    ax.plot(g, [row["best"] for row in generations], marker="o", label="best so far")
    ax.plot(g, [row["median"] for row in generations], marker=".", linestyle="--", label="generation median")
    ax.axhline(generations[0]["best"], color="grey", linewidth=0.8, label="start (generation 0)")
    ax.set_xlabel("generation")
    ax.set_ylabel("objective (lower is better)")
    low, high = min(row["best"] for row in generations), max(row["median"] for row in generations)
    if low > 0 and high / low > 20:     # spans orders of magnitude (a supervised-like fit): log scale
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def progress_csv(generations: list[dict]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["generation", "best", "median", "population", "evaluated", "elapsed_s"])
    for row in generations:
        writer.writerow([row["generation"], f"{row['best']:.6g}", f"{row['median']:.6g}", row["population"],
                         row["evaluated"], f"{row['elapsed_s']:.1f}"])
    return buffer.getvalue()


def results_csv(setup: Setup, records: dict[str, list[Record]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    fields = list(Record.__dataclass_fields__)
    writer.writerow(["suite", "controller", "world", "group", *fields])
    for name, group in records.items():
        controller, suite = name.split("/")
        worlds = setup.train if suite == "train" else setup.validation
        for w, r in zip(worlds, group):
            writer.writerow([suite, controller, w.world.name, w.group, *[getattr(r, f) for f in fields]])
    return buffer.getvalue()


def write_report(folder: OutputFolder, setup: Setup, checkpoint: Checkpoint, written: dict[str, float],
                 records: dict[str, list[Record]], scores: dict[str, Score], changes: dict[str, list[Change]],
                 elapsed_s: float) -> dict[str, Path]:
    opt = setup.tune.optimiser
    assert opt is not None   # a closed-loop tune has one (tune_file.TuneFile)
    names = rule_copies(setup)
    simulated = len(checkpoint.evaluations)
    conditions = {
        "tune_file": str(setup.path), "hierarchy": str(setup.hierarchy_path), "optimiser": opt.model_dump(),
        "parameters": len(setup.space.parameters), "constraints": len(setup.space.constraints),
        "train_worlds": len(setup.train), "validation_worlds": len(setup.validation),
        "candidates_simulated": simulated, "wall_s": elapsed_s,
    }
    changed = [f"`{RULES_FOLDER}/{names[role]}` ({len(c)} value(s))" for role, c in changes.items() if role != "None"]
    if "None" in changes:
        changed.append(f"`{RULES_FOLDER}/{names['hierarchy']}` ({len(changes['None'])} value(s))")
    lines = [
        f"# Tune `{setup.tune.name}`", "",
        setup.tune.description.strip(), "",
        f"Tune file `{setup.path}`, starting from `{setup.hierarchy_path}`. {opt.method}, {opt.generations} "
        f"generations of {opt.population}, seed {opt.seed}; {len(setup.space.parameters)} parameters, "
        f"{len(setup.space.constraints)} ordering constraints; {len(setup.train)} training worlds, "
        f"{len(setup.validation)} held-out worlds; {simulated} candidates simulated; {elapsed_s / 60:.1f} min wall time.",
        "",
        f"The tuned hierarchy is `{RULES_FOLDER}/{names['hierarchy']}` (with copies of its rule files beside it; "
        f"changed: {', '.join(changed) or 'nothing'}). Every changed constant's note says "
        "\"tuned from A to B\"; a changed breakpoint says so in a comment on its line.", "",
        "## Train and held-out", "",
        "Rates with 95 % Wilson score intervals (in parentheses, %). The tuned rows are the files as written "
        "(values rounded to 1/10,000 of each range), loaded back and run; the held-out worlds were not seen "
        "during the search. Objective: contacts × scale + mean of the weighted terms (docs/tune.md).", "",
        comparison_table(records, scores), "",
        family_table(setup, records), "",
        "## Convergence", "",
        "![convergence](convergence.png)", "",
        "## Parameters, the ones that moved most first", "",
        moved_table(setup, written), "",
    ]
    if setup.space.notes:
        lines += ["## Notes", ""] + [f"- {n}" for n in setup.space.notes] + [""]
    summary = {"conditions": conditions, "scores": {k: v.as_dict() for k, v in scores.items()},
               "rates": {k: rates(v) for k, v in records.items()}, "written": written,
               "start": dict(zip(setup.space.names, setup.space.start.tolist()))}
    fig = convergence_figure(checkpoint.generations)
    return {
        "report": folder.write_text("report.md", "\n".join(lines) + "\n"),
        "convergence": folder.save_figure("convergence.png", fig, dpi=110),
        "summary": folder.write_text("summary.json", json.dumps(summary, indent=2) + "\n"),
        "progress": folder.write_text("progress.csv", progress_csv(checkpoint.generations)),
        "results": folder.write_text("results.csv", results_csv(setup, records)),
    }
