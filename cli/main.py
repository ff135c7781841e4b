"""``fuzzy-diag``: validate, evaluate and plot rule files; simulate scenarios.

Exit codes: 0 ok, 1 bad input (the message names the file, the place and the problem),
2 usage. No command prints a traceback for a user's mistake.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Any, Callable, Optional, TypeVar

import typer

import fuzzyspec
from fuzzy_diag import rulebases
from fuzzyspec import EvaluationError, SpecError, builtins
from fuzzyspec.output_files import OutputError, OutputFolder, check_target

app = typer.Typer(
    name="fuzzy-diag",
    help="Fuzzy control of mobile robots from YAML rule files: validate, evaluate, plot, simulate.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
plot_app = typer.Typer(help="Draw membership functions and control surfaces.", no_args_is_help=True)
app.add_typer(plot_app, name="plot")

F = TypeVar("F", bound=Callable[..., Any])


def _print_version(value: bool) -> None:
    if value:
        from fuzzy_diag.scenarios.provenance import package_version

        typer.echo(f"fuzzy-diag {package_version()}")
        raise typer.Exit()


@app.callback()
def _options(
    version: bool = typer.Option(False, "--version", callback=_print_version, is_eager=True, help="Print the version and exit."),
) -> None:
    """Fuzzy control of mobile robots from YAML rule files: validate, evaluate, plot, simulate."""


class BadInput(Exception):
    """A user-facing error that is not tied to a place in a file."""


def fail(message: str) -> None:
    typer.echo(message, err=True)
    raise typer.Exit(1)


def friendly(command: F) -> F:
    """Turn the library's errors into messages on stderr and exit status 1."""

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except SpecError as exc:
            fail(f"error: {exc}" if len(exc.problems) == 1 else "errors:\n" + "\n".join(f"  {p}" for p in exc.problems))
        except (EvaluationError, BadInput) as exc:
            fail(f"error: {exc}")
        except OutputError as exc:  # an output that may not be written (fuzzyspec/output_files.py)
            fail(f"error: {exc}" if "\n" not in str(exc) else f"errors:\n  {str(exc).replace(chr(10), chr(10) + '  ')}")
        except OSError as exc:  # one the commands did not foresee (reading an input, say): still one line
            fail(f"error: {exc.filename or 'a file'}: {exc.strerror or exc}")

    return wrapper  # type: ignore[return-value]


def resolve_rule_file(reference: str) -> Path:
    """A path, or ``builtin:NAME`` among the shipped rule files (fuzzyspec.builtins)."""
    return builtins.resolve_reference(reference)


def resolve_any_file(reference: str) -> Path:
    """A path, or ``builtin:NAME`` among the shipped rule files and then the scenarios."""
    if not builtins.is_builtin(reference):
        return Path(reference).expanduser()
    from fuzzy_diag.scenarios import catalog

    builtins.check_name(reference[len(builtins.PREFIX):])  # a name that would leave the package: refused
    try:
        return builtins.resolve(reference)
    except builtins.BuiltinNotFound:
        pass  # not a rule file: perhaps a scenario
    try:
        return catalog.resolve(reference)
    except LookupError:
        raise BadInput(
            f"no built-in file '{reference}'; rule files: {', '.join(builtins.names())}; scenarios: {', '.join(catalog.names())}"
        ) from None


def load_rule_file(reference: str) -> fuzzyspec.FuzzySystem:
    return fuzzyspec.load(resolve_rule_file(reference))


def check_set_items(items: list[str]) -> None:
    """``--set`` items of a scenario command are PATH=VALUE (what PATH means is the loader's to say)."""
    for item in items:
        if "=" not in item:
            raise typer.BadParameter(f"expected PATH=VALUE, got {item!r}", param_hint="--set")


def parse_assignments(pairs: list[str], option: str = "--set") -> dict[str, str]:
    """``["x=1.0", "y=2"]`` → ``{"x": "1.0", "y": "2"}``; a malformed pair is a usage error."""
    result: dict[str, str] = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise typer.BadParameter(f"expected NAME=VALUE, got {pair!r}", param_hint=option)
        result[name.strip()] = value.strip()
    return result


def numeric_assignments(pairs: list[str], option: str = "--set") -> dict[str, float]:
    values = {}
    for name, text in parse_assignments(pairs, option).items():
        try:
            values[name] = float(text)
        except ValueError:
            raise typer.BadParameter(f"{name}={text!r} is not a number", param_hint=option) from None
    return values


def image_path(path: Path) -> Path:
    """Plots go only to image files, so a slip of the finger cannot overwrite a YAML file."""
    if path.suffix.lower() not in _plots().IMAGE_SUFFIXES:
        raise typer.BadParameter(f"{path} is not an image file name ({', '.join(_plots().IMAGE_SUFFIXES)})", param_hint="-o")
    return path


def _plots():
    from fuzzy_diag.cli import plots  # matplotlib is imported only by commands that draw

    return plots


# -- validate / eval -------------------------------------------------------------------
@app.command()
@friendly
def validate(files: list[str] = typer.Argument(..., help="Rule, hierarchy or scenario files (paths or builtin:NAME).")) -> None:
    """Check rule files, controller hierarchies and scenarios; every problem as file:line:column."""
    problems: list[str] = []
    for reference in files:
        try:
            summary = validate_one(resolve_any_file(reference))
            typer.echo(f"ok  {reference}: {summary}")
        except SpecError as exc:
            problems.extend(str(p) for p in exc.problems)
        except BadInput as exc:
            problems.append(str(exc))
    if problems:
        fail("\n".join(problems))


def validate_one(path: Path) -> str:
    """Validate one YAML file of whichever kind it is; return a one-line summary."""
    doc = fuzzyspec.read_document(path)
    if isinstance(doc.data, dict) and "rulebases" in doc.data:
        from fuzzy_diag.scenarios import hierarchy

        controller = hierarchy.load_hierarchy(path)
        return f"controller hierarchy '{controller.spec.name}' with {len(controller.systems)} rule files"
    if isinstance(doc.data, dict) and "world" in doc.data:
        from fuzzy_diag.scenarios import prepare

        scenario = prepare.prepare(path).world  # its hierarchy and rule files are checked too
        return f"scenario '{scenario.name}', {len(scenario.obstacles)} obstacles"
    fis = fuzzyspec.compile_document(doc)
    return f"{fis.type} '{fis.name}', {len(fis.input_names)} inputs, {len(fis.output_names)} outputs, {len(fis.rules)} rules"


@app.command("eval")
@friendly
def evaluate(
    file: str = typer.Argument(..., help="Rule file (path or builtin:NAME)."),
    assignments: list[str] = typer.Option([], "--set", "-s", help="An input or signal value, NAME=VALUE (repeat)."),
    explain: bool = typer.Option(False, "--explain", help="Show every input's degrees and the rules that fired."),
    all_rules: bool = typer.Option(False, "--all-rules", help="With --explain, list rules that did not fire too."),
) -> None:
    """Evaluate a rule file at one point."""
    fis = load_rule_file(file)
    values = numeric_assignments(assignments)
    if explain:
        typer.echo(fis.explain(values).format(all_rules=all_rules))
        return
    for name, value in fis.evaluate(values).items():
        unit = fis.output_spec(name).unit
        dimensionless = unit in (None, "", "1")  # SI writes the unit of a pure number as 1; a reader wants none
        typer.echo(f"{name} = {value:.6g}" + ("" if dimensionless else f" {unit}"))


# -- plot ------------------------------------------------------------------------------
@plot_app.command("mf")
@friendly
def plot_mf(
    file: str = typer.Argument(..., help="Rule file (path or builtin:NAME)."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", help="Image file (default NAME_mf.png)."),
    force: bool = typer.Option(False, "--force", help="Replace the image if it exists."),
) -> None:
    """Draw every membership function of a rule file."""
    fis = load_rule_file(file)
    path = check_target(image_path(out or Path(f"{fis.name}_mf.png")), force=force)
    plots = _plots()
    typer.echo(f"wrote {plots.save(plots.membership_figure(fis), path, force=force)}")


@plot_app.command("surface")
@friendly
def plot_surface(
    file: str = typer.Argument(..., help="Rule file (path or builtin:NAME)."),
    x: str = typer.Option(..., "--x", help="Input on the x axis."),
    y: str = typer.Option(..., "--y", help="Input on the y axis."),
    output: str = typer.Option(..., "--output", help="Output to draw."),
    assignments: list[str] = typer.Option([], "--set", "-s", help="Fixed value of another input or signal, NAME=VALUE."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", help="Image file (default NAME_OUTPUT.png)."),
    force: bool = typer.Option(False, "--force", help="Replace the image if it exists."),
) -> None:
    """Draw one output over two inputs, the others fixed (like gensurf)."""
    fis = load_rule_file(file)
    check_surface(fis, x, y, output)
    fixed = numeric_assignments(assignments)
    missing = [n for n in fis.input_names + fis.signal_names if n not in fixed and n not in (x, y)]
    if missing:
        raise BadInput(f"{fis.source}: give a fixed value for {', '.join(missing)} with --set NAME=VALUE")
    path = check_target(image_path(out or Path(f"{fis.name}_{output}.png")), force=force)
    plots = _plots()
    typer.echo(f"wrote {plots.save(plots.surface_figure(fis, x, y, output, fixed), path, force=force)}")


def check_surface(fis: fuzzyspec.FuzzySystem, x: str, y: str, output: str) -> None:
    for axis, name in (("--x", x), ("--y", y)):
        if name not in fis.input_names:
            raise BadInput(f"{fis.source}: {axis} '{name}' is not an input of {fis.name}{fuzzyspec.errors.did_you_mean(name, fis.input_names)}; inputs: {', '.join(fis.input_names)}")
    if x == y:
        raise BadInput("--x and --y must be different inputs")
    if output not in fis.output_names:
        raise BadInput(f"{fis.source}: '{output}' is not an output of {fis.name}; outputs: {', '.join(fis.output_names)}")


@plot_app.command("surfaces")
@friendly
def plot_surfaces(
    files: list[str] = typer.Argument(None, help="Rule files (default: every built-in one)."),
    out: Path = typer.Option(Path("surfaces"), "-o", "--out", help="Folder for the PNGs."),
    force: bool = typer.Option(False, "--force", help="Replace PNGs that exist in the folder."),
) -> None:
    """Draw every surface a rule file lists under `surfaces:` (all built-ins by default)."""
    references = files or [f"{rulebases.BUILTIN_PREFIX}{n}" for n in rulebases.names()]
    planned = []  # every surface and its file name, checked before the first is drawn
    for reference in references:
        path = resolve_rule_file(reference)
        doc = fuzzyspec.read_document(path)
        if isinstance(doc.data, dict) and "rulebases" in doc.data:
            continue  # the controller hierarchy: no surfaces of its own
        fis = fuzzyspec.compile_document(doc)
        if not fis.spec.surfaces:
            typer.echo(f"note: {reference} lists no surfaces", err=True)
        for k, s in enumerate(fis.spec.surfaces):
            check_surface(fis, s.x, s.y, s.output)
            missing = [n for n in fis.input_names + fis.signal_names if n not in s.fixed and n not in (s.x, s.y)]
            if missing:
                raise BadInput(f"{fis.source}: surfaces[{k + 1}] needs a fixed value for {', '.join(missing)}")
            planned.append((fis, s, f"{fis.name}_{k + 1}_{s.output}.png"))  # short; the title has the surface's name
    if not planned:
        fail("no surfaces to draw")
    folder = OutputFolder(out, force=force)
    folder.check([name for _, _, name in planned])
    plots = _plots()
    for fis, s, name in planned:
        fig = plots.surface_figure(fis, s.x, s.y, s.output, s.fixed, title=s.name)
        try:
            typer.echo(f"wrote {folder.save_figure(name, fig, dpi=120)}")
        finally:
            plots.plt.close(fig)


# -- simulate --------------------------------------------------------------------------
def fresh_folder(base: Path) -> Path:
    """``base``, or ``base-2``, ``base-3``, ... : the first that does not exist yet."""
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


def _cm(value: float | None) -> str:
    return "—" if value is None else f"{value * 100:.1f} cm"


def summary_lines(metrics: dict[str, Any]) -> list[str]:
    """The short table printed after a run, with the paper's figures where the file has them.

    When ``--set`` changed the world the paper's figures describe another world: the
    column is left out and a line says why.
    """
    from fuzzy_diag.scenarios.provenance import paper_applies

    applies = paper_applies(metrics)
    reference = (metrics.get("reference") or {}) if applies else {}
    per_obstacle = (metrics.get("min_obstacle_clearance_m") or {}).get("per_obstacle") or {}
    rows = [
        ("outcome", str(metrics["outcome"]), ""),
        ("time", f"{metrics['duration_s']:.2f} s ({metrics['steps']} steps)", ""),
        ("front centre to fault", _cm(metrics["final_fault_distance_m"]), _ref(reference.get("final_fault_distance_m"))),
        ("min clearance, equipment", _cm(metrics["min_equipment_clearance_m"]), _ref(reference.get("min_equipment_clearance_m"))),
    ]
    obstacle_reference = reference.get("min_obstacle_clearance_m")
    for name, value in per_obstacle.items():
        paper = obstacle_reference.get(name) if isinstance(obstacle_reference, dict) else obstacle_reference
        rows.append((f"min clearance, {name}", _cm(value), _ref(paper)))
    rows.append(("mode switches", str(metrics["mode_switches"]), ""))
    width = max(len(r[0]) for r in rows)
    lines = [f"{'':{width}}  {'ours':<22}" + ("paper" if reference else "")]
    lines += [f"{label:{width}}  {ours:<22}{paper}" for label, ours, paper in rows]
    if not applies and metrics.get("reference"):
        changed = metrics["provenance"]["world_changed_by"]
        lines.append(f"(no paper column: --set {', --set '.join(changed)} changed the world, so it differs from the paper's)")
    return lines


def _ref(metres: float | None) -> str:
    return "" if metres is None else _cm(metres)


def shown_path(path: str) -> str:
    """A path relative to the working directory when it lies below it, else as it is."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return path


def rule_file_lines(provenance: dict[str, Any]) -> list[str]:
    """Which hierarchy and rule files a run used (metrics.json has their sha256)."""
    if "hierarchy" not in provenance:
        return []
    files = {"hierarchy": provenance["hierarchy"], **provenance["rule_files"]}
    width = max(len(role) for role in files)
    lines = ["rule files used (sha256 in metrics.json):"]
    for role, use in files.items():
        where = use["builtin"] if use["builtin"].startswith(builtins.PREFIX) else shown_path(use["path"])
        notes = (["from the scenario's controller.rules"] if use["chosen_by"] == "scenario" else []) + \
            [f"--set {item}" for item in use.get("set", [])]
        lines.append(f"  {role:{width}}  {where}" + (f"  ({'; '.join(notes)})" if notes else ""))
    if provenance.get("note"):
        lines.append(f"  ({provenance['note']})")
    return lines


@app.command()
@friendly
def simulate(
    scenario: str = typer.Argument(..., help="Scenario file, or builtin:NAME (e.g. builtin:static_obstacle)."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Output folder (default: a fresh runs/NAME)."),
    overrides: list[str] = typer.Option([], "--set", "-s", help="Change a value, PATH=VALUE (repeat): a field of the scenario (robot.start.x=0.5), of the hierarchy (hierarchy.switching.avoid_threshold=0.6) or of a rule file (rules.navigation.constants.L3=18); see docs/workflow.md."),
    gif: bool = typer.Option(False, "--gif", help="Also write an animation (run.gif)."),
    force: bool = typer.Option(False, "--force", help="Replace files that exist in the output folder."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Run a robot through a scenario under the hierarchical fuzzy controller."""
    from fuzzy_diag.scenarios import catalog, prepare, runner

    check_set_items(overrides)
    try:
        path = catalog.resolve(scenario)
    except LookupError as exc:
        raise BadInput(str(exc)) from None
    prepared = prepare.prepare(path, overrides)
    scene = prepared.world
    inputs = (path, *(use.path for use in prepared.hierarchy.files.values()))  # never replaced, even with --force
    folder = OutputFolder(out or fresh_folder(Path("runs") / scene.name), force=force, inputs=inputs)
    folder.check(runner.output_names(gif=gif))  # before the run, so that a refusal costs none
    if quiet:
        result = runner.run_scenario(scene, folder, gif=gif, hierarchy=prepared.hierarchy)
    else:
        with typer.progressbar(length=1000, label=f"simulating {scene.name}", file=sys.stderr) as bar:
            done = [0]

            def progress(t: float, limit: float) -> None:
                step = int(1000 * min(t / limit, 1.0)) - done[0]
                if step > 0:
                    bar.update(step)
                    done[0] += step

            result = runner.run_scenario(scene, folder, progress=progress, gif=gif, hierarchy=prepared.hierarchy)
    for line in summary_lines(result.metrics) + rule_file_lines(result.metrics["provenance"]):
        typer.echo(line)
    typer.echo(f"wrote {folder.root}/ (metrics.json, trajectory.csv, PNG panels{', run.gif' if gif else ''})")


from fuzzy_diag.cli.interop import register as register_interop; register_interop(app)  # noqa: E402,E702 export / import
from fuzzy_diag.cli.reproduce import register as register_reproduce; register_reproduce(app)  # noqa: E402,E702 reproduce / sweep
from fuzzy_diag.cli.bench import register as register_bench; register_bench(app)  # noqa: E402,E702 bench
from fuzzy_diag.cli.workflow import register as register_workflow; register_workflow(app)  # noqa: E402,E702 init / list
from fuzzy_diag.cli.codegen import register as register_codegen; register_codegen(app)  # noqa: E402,E702 codegen
from fuzzy_diag.cli.schema import register as register_schema; register_schema(app)  # noqa: E402,E702 schema
from fuzzy_diag.cli.worlds import register as register_worlds; register_worlds(app)  # noqa: E402,E702 worlds generate / evaluate
from fuzzy_diag.cli.tune import register as register_tune; register_tune(app)  # noqa: E402,E702 tune


def main() -> None:  # pragma: no cover - console entry point
    app()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(app())
