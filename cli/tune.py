"""``fuzzy-diag tune TUNE.yaml -o DIR``: learn levels and breakpoints, declared in a tune file.

Wiring only; the work is in scenarios/tuning/. Progress goes to stderr on a terminal (not
with --quiet); an interrupt (Ctrl-C) keeps the checkpoint, and the same command resumes.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Optional

import typer

from fuzzy_diag.cli.main import BadInput, friendly
from fuzzy_diag.cli.reproduce import SCHEDULER_HELP, cluster_errors


def _clock(seconds: float | None) -> str:
    if seconds is None:
        return "?"
    seconds = int(round(seconds))
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m" if seconds >= 3600 else f"{seconds // 60}m{seconds % 60:02d}s"


class Progress:
    """One line per generation, and a run counter on the current line, on stderr."""

    def __init__(self, enabled: bool, runs_per_generation: int):
        self.enabled, self.per_generation, self.runs = enabled, runs_per_generation, 0

    def run_done(self) -> None:
        self.runs += 1
        if self.enabled:
            sys.stderr.write(f"\r  {self.runs} run(s) ...")
            sys.stderr.flush()

    def generation(self, g) -> None:
        self.runs = 0
        if not self.enabled:
            return
        label = "start" if g.index == 0 else f"generation {g.index}/{g.of}"
        cached = "" if g.evaluated else ", from the checkpoint"
        sys.stderr.write(f"\r{label}: best {g.best:.4f}, median {g.median:.4f}, elapsed {_clock(g.elapsed_s)}, "
                         f"left ~{_clock(g.left_s)}{cached}\n")
        sys.stderr.flush()


def register(app: typer.Typer) -> None:
    @app.command("tune")
    @friendly
    def tune_command(
        tune_file: str = typer.Argument(..., help="Tune file (YAML), or builtin:NAME (e.g. builtin:diagnostic_robot)."),
        out: Path = typer.Option(..., "-o", "--out", help="Output folder: tuned rule files, report, checkpoint."),
        jobs: int = typer.Option(1, "--jobs", "-j", help="Worker processes."),
        force: bool = typer.Option(False, "--force", help="Replace outputs that exist (and a checkpoint of another tune)."),
        quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress."),
        scheduler: Optional[str] = typer.Option(None, "--scheduler", help=SCHEDULER_HELP),
    ) -> None:
        """Tune constants and breakpoints: closed loop on worlds (hierarchy:) or from data (rule_file:, data:)."""
        from fuzzy_diag.scenarios.tuning import optimisers, supervised, tuner
        from fuzzy_diag.scenarios.tuning.backend import BatchBackend
        from fuzzy_diag.scenarios.tuning.checkpoint import StaleCheckpoint
        from fuzzy_diag.scenarios.tuning.run import tune_hierarchy
        from fuzzy_diag.scenarios.tuning.tune_file import read_tune_file

        if jobs < 1:
            raise typer.BadParameter("must be at least 1", param_hint="--jobs")
        path = tuner.resolve_tune_path(tune_file)
        spec, _ = read_tune_file(path)
        show = not quiet and sys.stderr.isatty()
        begun = time.perf_counter()
        try:
            if spec.supervised:
                result = supervised.tune_rule_file(supervised.prepare(path), out, force=force)
                for line in result.summary_lines():
                    typer.echo(line)
                return
            setup = tuner.prepare(path)
            progress = Progress(show, len(setup.train))
            backend = BatchBackend(jobs, scheduler)
            try:
                with cluster_errors():
                    outcome = tune_hierarchy(setup, out, backend, force=force, on_generation=progress.generation,
                                             on_run=progress.run_done)
            finally:
                backend.close()
        except optimisers.MissingOptimiser as exc:
            raise BadInput(str(exc)) from None
        except StaleCheckpoint as exc:
            raise BadInput(str(exc)) from None
        except KeyboardInterrupt:
            typer.echo(f"\ninterrupted; the checkpoint in {out}/ keeps every finished generation: run the same "
                       "command again to resume", err=True)
            raise typer.Exit(130) from None
        for line in summary_lines(outcome, time.perf_counter() - begun):
            typer.echo(line)


def summary_lines(outcome, wall_s: float) -> list[str]:
    lines = []
    for name, records in outcome.records.items():
        n = len(records)
        if n:
            clean = sum(r.clean_success for r in records)
            contacts = sum(r.collision for r in records)
            lines.append(f"  {name:17s} clean success {clean}/{n}, contacts {contacts}/{n}")
    lines.append(f"tuned hierarchy: {outcome.hierarchy}")
    lines.append(f"report: {outcome.files['report']} ({wall_s / 60:.1f} min in this session)")
    return lines
