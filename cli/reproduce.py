"""``fuzzy-diag reproduce`` and ``fuzzy-diag sweep``: the paper's Section 6, side by side.

Wiring only; the work is in scenarios/reproduce.py and scenarios/sweep.py.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Optional

import typer

from fuzzy_diag.cli.main import BadInput, fail, fresh_folder, friendly
from fuzzyspec.output_files import OutputFolder

DEFAULT_SWEEP_BASE = "nav-d"
FORCE_HELP = "Replace files that exist in the output folder."


def _progress(length: int, label: str, quiet: bool):
    """A progress bar on stderr, or a stand-in that does nothing."""
    if quiet:
        class _Silent:
            def __enter__(self):
                return self

            def __exit__(self, *exc):
                return False

            def update(self, n):
                pass

        return _Silent()
    return typer.progressbar(length=length, label=label, file=sys.stderr)


def _check_jobs(jobs: int) -> None:
    if jobs < 1:
        raise typer.BadParameter("must be at least 1", param_hint="--jobs")


SCHEDULER_HELP = "Run the worlds on a Dask cluster, e.g. tcp://HOST:8786 (docs/cluster.md; the cluster extra)."


@contextmanager
def cluster_errors():
    """An unreachable scheduler or a missing extra is one line and exit 1."""
    from fuzzy_diag.scenarios.cluster import ClusterError

    try:
        yield
    except ClusterError as exc:
        raise BadInput(str(exc)) from None


def run_boundary_sweep(base: Path, n: int, seed: int, walls: list[str] | None, jobs: int,
                       overrides: tuple[str, ...], out: OutputFolder, quiet: bool, scheduler: str | None = None) -> dict:
    from fuzzy_diag.scenarios import prepare, provenance, sweep

    scene = prepare.prepare(base, overrides).world  # --set errors are reported before any run
    equipment = [w.name for w in scene.equipment]
    chosen = walls or equipment
    unknown = [w for w in chosen if w not in equipment]
    if unknown:
        raise BadInput(f"--walls {','.join(unknown)}: not equipment in {base} (equipment walls: {', '.join(equipment)})")
    points = sweep.sample_wall_points(scene.width, scene.height, chosen, n, seed)
    out.check(sweep.OUTPUTS.values())  # before the runs, so that a refusal costs none
    with _progress(len(points), f"sweeping {scene.name}", quiet) as bar:
        with cluster_errors():
            results = sweep.run_sweep(base, points, jobs=jobs, overrides=overrides, on_progress=bar.update,
                                      scheduler=scheduler)
    summary = sweep.summarise(results)
    summary["paper_applies"] = not provenance.changes_world(list(overrides))
    sweep.write_outputs(str(base), scene, results, summary, seed, out, summary["paper_applies"])
    return summary


@friendly
def reproduce(
    scenarios: Optional[list[str]] = typer.Argument(None, help="Paper scenarios by name (nav-a ...) or file; default all of scenarios/paper/."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Output folder (default: a fresh runs/reproduce)."),
    jobs: int = typer.Option(1, "--jobs", "-j", help="Worker processes."),
    overrides: list[str] = typer.Option([], "--set", "-s", help="Change a value in every scenario, PATH=VALUE (repeat): a scenario field, hierarchy.PATH or rules.ROLE.PATH (docs/workflow.md)."),
    sweep_n: int = typer.Option(60, "--sweep", help="Fault points of the boundary sweep (0: no sweep)."),
    sweep_seed: int = typer.Option(0, "--sweep-seed", help="Seed of the boundary sweep's fault points."),
    sweep_base: str = typer.Option(DEFAULT_SWEEP_BASE, "--sweep-base", help="Paper scenario whose start the sweep uses."),
    markdown: bool = typer.Option(False, "--markdown", help="Print the side-by-side table as Markdown."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", help=SCHEDULER_HELP),
) -> None:
    """Run every scenario of the paper's Section 6 and write report.md / report.csv (exit 1 if a goal is missed)."""
    from fuzzy_diag.scenarios import prepare
    from fuzzy_diag.scenarios import reproduce as rep
    from fuzzy_diag.scenarios import sweep

    _check_jobs(jobs)
    try:
        paths = rep.select_scenarios(scenarios or [])
        base = rep.select_scenarios([sweep_base])[0] if sweep_n > 0 else None
    except LookupError as exc:
        raise BadInput(str(exc)) from None
    for path in paths:  # every --set checked against every scenario before the first run
        prepare.prepare(path, overrides)
    folder = OutputFolder(out or fresh_folder(Path("runs") / "reproduce"), force=force)
    folder.check(rep.output_names(paths) + ([f"sweep/{name}" for name in sweep.OUTPUTS.values()] if base else []))
    with _progress(len(paths), "reproducing Section 6", quiet) as bar:
        with cluster_errors():
            summaries = rep.run_all(paths, folder, jobs=jobs, overrides=tuple(overrides), on_done=lambda s: bar.update(1),
                                    scheduler=scheduler)
    extra, sweep_ok = "", True
    if base is not None:
        summary = run_boundary_sweep(base, sweep_n, sweep_seed, None, jobs, tuple(overrides), folder.sub("sweep"),
                                     quiet, scheduler)
        sweep_ok = sweep.goal_met(summary)
        sweep_table = sweep.summary_markdown(summary, base.stem, sweep_seed, summary["paper_applies"])
        extra = "## Boundary sweep\n\n" + sweep_table + "\n\n![boundary sweep](sweep/sweep.png)"
    files = rep.write_report(summaries, folder, extra, tuple(overrides))
    checks = rep.all_checks(summaries)
    if markdown:
        if overrides:
            typer.echo(rep.overrides_note(overrides) + "\n")
        typer.echo(rep.markdown_table(checks))
        if extra:
            typer.echo("\n" + sweep_table)
    for s in summaries:
        typer.echo(f"{'ok    ' if s['met'] else 'MISSED'} {s['scenario']}", err=markdown)
    typer.echo(f"wrote {files['markdown']} and {files['csv']}", err=markdown)
    failed = rep.missed(summaries)
    if failed or not sweep_ok:
        lines = [f"  {c.scenario}: {c.metric} is {c.ours}, goal {c.goal}" for c in failed]
        if not sweep_ok:
            lines.append(f"  boundary sweep: {'; '.join(k + ' ' + v['goal'] for k, v in summary['goal'].items() if not v['met'])} missed")
        fail("goal missed:\n" + "\n".join(lines))


@friendly
def sweep_command(
    scenario: str = typer.Argument(..., help="Base scenario (file, builtin:NAME, or a paper scenario name such as nav-d)."),
    n: int = typer.Option(60, "--n", help="Number of random fault points."),
    seed: int = typer.Option(0, "--seed", help="Seed of the fault points."),
    walls: Optional[str] = typer.Option(None, "--walls", help="Comma-separated walls to draw points on (default: every equipment wall)."),
    jobs: int = typer.Option(1, "--jobs", "-j", help="Worker processes."),
    overrides: list[str] = typer.Option([], "--set", "-s", help="Change a value, PATH=VALUE (repeat): a scenario field, hierarchy.PATH or rules.ROLE.PATH (docs/workflow.md)."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Output folder (default: a fresh runs/sweep-NAME)."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", help=SCHEDULER_HELP),
) -> None:
    """Fault points at random along the equipment walls (the paper's boundary test); exit 1 if the goal is missed."""
    from fuzzy_diag.scenarios import catalog, reproduce as rep, sweep

    _check_jobs(jobs)
    if n < 1:
        raise typer.BadParameter("must be at least 1", param_hint="--n")
    try:
        by_name = {p.stem: p for p in rep.paper_scenarios()}
        base = by_name.get(scenario) or catalog.resolve(scenario)
    except LookupError as exc:
        raise BadInput(str(exc)) from None
    chosen = [w.strip() for w in walls.split(",") if w.strip()] if walls else None
    folder = OutputFolder(out or fresh_folder(Path("runs") / f"sweep-{Path(base).stem}"), force=force)
    summary = run_boundary_sweep(Path(base), n, seed, chosen, jobs, tuple(overrides), folder, quiet, scheduler)
    typer.echo(sweep.summary_markdown(summary, str(scenario), seed, summary["paper_applies"]))
    typer.echo(f"wrote {folder.root}/ (sweep.md, sweep.csv, sweep.json, sweep.png)")
    if not sweep.goal_met(summary):
        fail("goal missed: " + "; ".join(f"{k} {v['goal']}" for k, v in summary["goal"].items() if not v["met"]))


def register(app: typer.Typer) -> None:
    app.command("reproduce")(reproduce)
    app.command("sweep")(sweep_command)
