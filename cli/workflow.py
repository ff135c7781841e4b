"""``fuzzy-diag init`` and ``fuzzy-diag list``: start from the built-ins, see what ships.

``init DIR`` copies a scenario, its hierarchy and the hierarchy's rule files into DIR and
rewires the copies to each other (the scenario names the copied hierarchy, the hierarchy
the copied rule files), so that editing DIR/navigation.yaml changes what
``fuzzy-diag simulate DIR/SCENARIO.yaml`` runs. Nothing is overwritten without
``--force``: if any of the files exists, nothing is written (fuzzyspec/output_files.py),
and even with ``--force`` a copy never replaces the file it is copied from. The copies
are the shipped files byte for byte, except for the one value per reference that is
rewritten in place, so every comment and every constant's note stays.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import typer
import yaml

from fuzzyspec import builtins
from fuzzyspec.output_files import OutputFolder
from fuzzyspec.source import Document, PathKey, parse_document

DEFAULT_SCENARIO = "builtin:static_obstacle"
# A full stop and a space before a word ends a sentence, except after an abbreviation.
_SENTENCE_END = re.compile(r"(?<!\be\.g)(?<!\bi\.e)(?<!\bal)(?<!\bvs)(?<!\bcf)\.\s+(?=[A-Za-z])")
DESCRIPTION_WIDTH = 72


# -- rewriting one value of a YAML file in place --------------------------------------
def replace_scalar(text: str, doc: Document, path: PathKey, new: str) -> str:
    """``text`` with the plain or quoted scalar at ``path`` replaced by ``new`` (comments kept)."""
    line, column = doc.value_positions[tuple(path)]
    lines = text.splitlines(keepends=True)
    row, start = lines[line - 1], column - 1
    end = _scalar_end(row, start)
    lines[line - 1] = row[:start] + new + row[end:]
    result = "".join(lines)
    if value_at(parse_document(result, doc.file).data, path) != new:  # pragma: no cover - a guard, not a branch
        raise ValueError(f"{doc.file}:{line}:{column}: could not rewrite the value in place")
    return result


def value_at(data: object, path: PathKey) -> object:
    for key in path:
        data = data[key]  # type: ignore[index]
    return data


def _scalar_end(row: str, start: int) -> int:
    quote = row[start]
    if quote in "'\"":
        end = row.index(quote, start + 1)
        return end + 1
    match = re.compile(r"\s+#|\s*[,}\]]|\s*$").search(row, start)
    return match.start() if match else len(row)


# -- what init copies -------------------------------------------------------------------
@dataclass
class Copy:
    """A file to write into the folder: its name there, its text, where it came from."""

    name: str
    text: str
    source: Path
    role: str


@dataclass
class Plan:
    copies: list[Copy] = field(default_factory=list)

    def add(self, source: Path, text: str, role: str) -> str:
        """The name ``source`` gets in the folder (a second file of the same name gets a suffix)."""
        for c in self.copies:
            if c.source.resolve() == source.resolve():
                return c.name
        name, n = source.name, 1
        while any(c.name == name for c in self.copies):
            n += 1
            name = f"{source.stem}-{n}{source.suffix}"
        self.copies.append(Copy(name, text, source, role))
        return name


def plan_copies(scenario: Path) -> tuple[Plan, Copy]:
    """The files ``init`` writes for ``scenario``: hierarchy, rule files, the scenario itself."""
    from fuzzy_diag.scenarios.hierarchy import ROLES

    plan = Plan()
    scenario_text = scenario.read_text(encoding="utf-8")
    scenario_doc = parse_document(scenario_text, str(scenario))
    controller = scenario_doc.data["controller"]
    hierarchy_path = builtins.resolve_reference(controller["hierarchy"], scenario.parent)
    hierarchy_text = hierarchy_path.read_text(encoding="utf-8")
    hierarchy_doc = parse_document(hierarchy_text, str(hierarchy_path))
    for role in ROLES:
        reference = hierarchy_doc.data["rulebases"][role]
        source = builtins.resolve_reference(reference, hierarchy_path.parent)
        name = plan.add(source, source.read_text(encoding="utf-8"), role)
        if reference != name:
            hierarchy_text = replace_scalar(hierarchy_text, hierarchy_doc, ("rulebases", role), name)
            hierarchy_doc = parse_document(hierarchy_text, str(hierarchy_path))
    hierarchy_name = plan.add(hierarchy_path, hierarchy_text, "hierarchy")
    scenario_text = _rewire(scenario_text, scenario_doc, ("controller", "hierarchy"), hierarchy_name)
    for role, reference in (controller.get("rules") or {}).items():
        source = builtins.resolve_reference(reference, scenario.parent)
        name = plan.add(source, source.read_text(encoding="utf-8"), role)
        scenario_text = _rewire(scenario_text, parse_document(scenario_text, str(scenario)), ("controller", "rules", role), name)
    scene = Copy(scenario.name, scenario_text, scenario, "scenario")
    plan.copies.append(scene)
    return plan, scene


def _rewire(text: str, doc: Document, path: PathKey, name: str) -> str:
    return text if value_at(doc.data, path) == name else replace_scalar(text, parse_document(text, doc.file), path, name)


# -- list -------------------------------------------------------------------------------
def one_line(description: object) -> str:
    """The first sentence of a description, cut to one line."""
    text = " ".join(str(description or "").split())
    first = _SENTENCE_END.split(text, maxsplit=1)[0].rstrip(".")
    if len(first) > DESCRIPTION_WIDTH:
        first = first[: DESCRIPTION_WIDTH - 1].rsplit(" ", 1)[0] + "…"
    return first


def kind_of(data: dict) -> str:
    if "rulebases" in data:
        return "hierarchy"
    return {"takagi_sugeno": "T–S", "mamdani": "Mamdani"}.get(str(data.get("type")), "?")


def listing() -> list[str]:
    from fuzzy_diag.scenarios import catalog

    rule_files = builtins.files()
    scenarios = {name: catalog.resolve(builtins.PREFIX + name) for name in catalog.names()}
    width = max(len(n) for n in [*rule_files, *scenarios])
    lines = ["rule files and hierarchies (builtin:NAME, for a hierarchy, eval, plot, export, init):"]
    for name, path in rule_files.items():
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        lines.append(f"  {name:{width}}  {kind_of(data):9}  {one_line(data.get('description'))}")
    lines += ["", "scenarios (builtin:NAME, for simulate, reproduce, sweep, init --scenario):"]
    for name, path in scenarios.items():
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        lines.append(f"  {name:{width}}  {one_line(data.get('description'))}")
    return lines


def register(app: typer.Typer) -> None:
    from fuzzy_diag.cli.main import BadInput, friendly

    @app.command("init")
    @friendly
    def init_command(
        folder: Path = typer.Argument(..., help="Folder to write the copies into (created if missing)."),
        scenario: str = typer.Option(DEFAULT_SCENARIO, "--scenario", help="The scenario to copy (builtin:NAME or a file)."),
        force: bool = typer.Option(False, "--force", help="Replace files of the same names in FOLDER (never the files "
                                                          "being copied)."),
    ) -> None:
        """Copy a scenario, its hierarchy and its rule files into FOLDER, wired to each other, ready to edit."""
        from fuzzy_diag.scenarios import catalog

        try:
            source = catalog.resolve(scenario)
        except LookupError as exc:
            raise BadInput(str(exc)) from None
        from fuzzy_diag.scenarios.world import load_world

        load_world(source)  # a broken scenario is refused before anything is written
        plan, scene = plan_copies(source)
        out = OutputFolder(folder, force=force, inputs=tuple(c.source for c in plan.copies))
        there = [c.name for c in plan.copies if (folder / c.name).exists() or (folder / c.name).is_symlink()]
        if there and not force:
            raise BadInput(f"{folder}/ already holds {', '.join(there)}; init never overwrites a file without "
                           "--force: choose another folder, or move those files away")
        out.check([c.name for c in plan.copies])
        for c in plan.copies:
            out.write_text(c.name, c.text)
        width = max(len(c.name) for c in plan.copies)
        typer.echo(f"wrote {folder}/:")
        for c in plan.copies:
            typer.echo(f"  {c.name:{width}}  {c.role}" + ("" if c.role in ("scenario", "hierarchy") else " rule file"))
        run = folder / scene.name
        typer.echo(f"next: edit {folder / 'navigation.yaml'} (Table 1 is under tables:), then\n"
                   f"  fuzzy-diag simulate {run}")

    @app.command("list")
    @friendly
    def list_command() -> None:
        """Show the built-in rule files and scenarios with their one-line descriptions."""
        for line in listing():
            typer.echo(line)
