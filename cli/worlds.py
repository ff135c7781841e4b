"""``fuzzy-diag worlds generate`` and ``fuzzy-diag evaluate``: random worlds and the suite runner.

Wiring only; the work is in scenarios/generate.py, scenarios/fairness.py and
scenarios/evaluate.py. Every file goes through fuzzyspec/output_files.py (nothing is
overwritten without ``--force``), and every file a command would write is checked before
anything is generated or run.
"""

from __future__ import annotations

import json
import sys
import time
from collections import Counter
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from fuzzy_diag.cli.main import BadInput, check_set_items, fresh_folder, friendly
from fuzzy_diag.cli.reproduce import SCHEDULER_HELP, _check_jobs, _progress, cluster_errors
from fuzzyspec.output_files import OutputError, OutputFolder

worlds_app = typer.Typer(help="Random worlds for testing a controller where nobody tuned it.", no_args_is_help=True)


class Family(str, Enum):
    navigation = "navigation"
    static = "static"
    moving = "moving"
    mixed = "mixed"


GALLERY_PER_FAMILY = 24  # failures' panels per family by default: a page to look through, not a suite's worth of re-runs


class ControllerKind(str, Enum):
    fuzzy = "fuzzy"
    mpc = "mpc"


def check_outputs(folder: OutputFolder, names: list[str]) -> None:
    """Refuse before any work if an output may not be written; a long list is cut short."""
    try:
        folder.check(names)
    except OutputError as exc:
        lines = str(exc).splitlines()
        if len(lines) > 4:
            lines = lines[:3] + [f"... and {len(lines) - 3} more"]
        raise OutputError("\n".join(lines)) from None


def progress_bar(length: int, label: str, quiet: bool):
    """A bar on stderr only when it is a terminal and --quiet was not given."""
    return _progress(length, label, quiet or not sys.stderr.isatty())


@worlds_app.command("generate")
@friendly
def generate_command(
    family: Family = typer.Option(..., "--family", help="navigation, static, moving or mixed."),
    n: int = typer.Option(..., "--n", help="How many worlds."),
    seed: int = typer.Option(..., "--seed", help="Seed (≥ 0); world i of a seed is the same whatever --n is."),
    out: Path = typer.Option(..., "-o", "--out", help="Folder for the world files and manifest.json."),
    force: bool = typer.Option(False, "--force", help="Replace files that exist."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Write N fair random worlds (valid world files) and a manifest of what was drawn and redrawn."""
    from fuzzy_diag.scenarios import generate

    if n < 1:
        raise typer.BadParameter("must be at least 1", param_hint="--n")
    if seed < 0:
        raise typer.BadParameter("must be ≥ 0", param_hint="--seed")
    indices = range(n)
    names = [generate.world_name(family.value, seed, i) + ".yaml" for i in indices]
    folder = OutputFolder(out, force=force)
    check_outputs(folder, names + ["manifest.json"])
    begun = time.perf_counter()
    made = []
    with progress_bar(n, f"generating {family.value} worlds", quiet) as bar:
        for i in indices:
            try:
                made.append(generate.generate_world(family.value, seed, i))
            except generate.GenerationError as exc:
                raise BadInput(str(exc)) from None
            bar.update(1)
    elapsed = time.perf_counter() - begun
    for world, name in zip(made, names):
        folder.write_text(name, world.text)
    manifest = generate.manifest(made, family.value, seed)
    folder.write_text("manifest.json", json.dumps(manifest, indent=2) + "\n")
    for line in generate.summary_lines(manifest, elapsed):
        typer.echo(line)
    others = sorted(set(p.name for p in Path(out).glob("*.yaml")) - set(names))
    if others:
        typer.echo(f"note: {out} also holds {len(others)} other .yaml file(s) (e.g. {others[0]}); "
                   "`fuzzy-diag evaluate` runs every world file it finds there", err=True)
    typer.echo(f"wrote {n} worlds and manifest.json to {out}/")


@friendly
def evaluate_command(
    directory: Path = typer.Argument(..., help="Folder of world files (searched recursively)."),
    jobs: int = typer.Option(1, "--jobs", "-j", help="Worker processes."),
    controller: Optional[ControllerKind] = typer.Option(
        None, "--controller", help="fuzzy or mpc (the MPC baseline; needs the mpc extra, scipy). Default: each file's own."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", help="Output folder (default: a fresh runs/evaluate-DIR)."),
    force: bool = typer.Option(False, "--force", help="Replace files that exist in the output folder."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", help=SCHEDULER_HELP),
    gallery: int = typer.Option(
        GALLERY_PER_FAMILY, "--gallery", metavar="N",
        help="Trajectory panels of at most N failures per family, the first N by world name (each is one more run "
             "and a drawing); 0: none."),
    overrides: list[str] = typer.Option(
        [], "--set", "-s",
        help="Change a value in every world, PATH=VALUE (repeat): a world field (controller.hierarchy=my/h.yaml), "
             "hierarchy.PATH or rules.ROLE.PATH (docs/workflow.md)."),
) -> None:
    """Run every world below DIR; per family: arrival, clean success, collisions, ... with 95 % intervals."""
    from fuzzy_diag.scenarios import evaluate

    _check_jobs(jobs)
    if gallery < 0:
        raise typer.BadParameter("must be ≥ 0 (0: no panels)", param_hint="--gallery")
    if not directory.is_dir():
        raise BadInput(f"{directory}: not a folder")
    paths = evaluate.find_worlds(directory)
    if not paths:
        raise BadInput(f"{directory}: no world files (*.yaml) in it or below it")
    check_set_items(overrides)
    worlds = evaluate.load_suite(paths, controller.value if controller else None, overrides)
    controllers = evaluate.suite_controllers(worlds, overrides)
    kinds = Counter(w.spec.controller.kind for w in worlds)
    if kinds.get("mpc"):
        _need_scipy()
    folder = OutputFolder(out or fresh_folder(Path("runs") / f"evaluate-{directory.resolve().name}"
                                              + ("-mpc" if controller == ControllerKind.mpc else "")), force=force)
    check_outputs(folder, evaluate.output_names(worlds, directory, gallery))
    begun = time.perf_counter()
    with progress_bar(len(worlds), f"evaluating {len(worlds)} worlds", quiet) as bar:
        with cluster_errors():
            runs = evaluate.run_worlds(worlds, jobs=jobs, root=directory, gallery=gallery, on_progress=bar.update,
                                       scheduler=scheduler, controllers=controllers)
    conditions = {"directory": str(directory), "n": len(runs), "jobs": jobs, "scheduler": scheduler, "gallery": gallery,
                  "set": list(overrides),
                  "controller": ", ".join(f"{k} ({v})" for k, v in sorted(kinds.items())),
                  "wall_s": time.perf_counter() - begun}
    files = evaluate.write_outputs(runs, folder, directory, conditions)
    for family, group in evaluate.by_family(runs).items():
        typer.echo(f"\n{family} ({conditions['controller']})\n")
        typer.echo(evaluate.family_table(evaluate.summarise(group)))
    typer.echo(f"\n{len(runs)} worlds in {conditions['wall_s']:.0f} s, {evaluate.where_run(conditions)}; "
               f"intervals are 95 % Wilson score intervals")
    panels = sum(r.panel_png is not None for r in runs)
    typer.echo(f"wrote {files['report']}, {files['results']}, {files['summary']}"
               + (f" and {panels} failures' panels in {folder.root}/gallery/ (--gallery {gallery} per family)"
                  if panels else ""))


def _need_scipy() -> None:
    try:
        import scipy  # noqa: F401
    except ImportError:
        raise BadInput("the MPC baseline needs scipy: pip install 'fuzzy-diag[mpc]'") from None


def register(app: typer.Typer) -> None:
    app.add_typer(worlds_app, name="worlds")
    app.command("evaluate")(evaluate_command)
