"""``fuzzy-diag schema rule-file|world|hierarchy|tune``: the JSON Schema of each file kind.

Made from the pydantic models the loaders validate with, so an editor's YAML language
server checks and completes exactly what fuzzy-diag accepts (the whole-file checks —
a rule naming an unknown term, a table cell without its column — stay with
``fuzzy-diag validate``). Registered on the main app by :func:`register`.
"""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import Any, Optional

import typer

from fuzzyspec.output_files import write_text


class FileKind(str, Enum):
    rule_file = "rule-file"
    world = "world"
    hierarchy = "hierarchy"
    tune = "tune"


TITLES = {
    FileKind.rule_file: "fuzzy-diag rule file (schema_version 1)",
    FileKind.world: "fuzzy-diag scenario world file",
    FileKind.hierarchy: "fuzzy-diag controller hierarchy file",
    FileKind.tune: "fuzzy-diag tune file (fuzzy-diag tune)",
}


def schema_of(kind: FileKind) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of one file kind, keys as they are written in YAML."""
    if kind is FileKind.rule_file:
        from fuzzyspec.spec import RuleFile as model
    elif kind is FileKind.world:
        from fuzzy_diag.scenarios.world import WorldFile as model  # type: ignore[no-redef]
    elif kind is FileKind.tune:
        from fuzzy_diag.scenarios.tuning.tune_file import TuneFile as model  # type: ignore[no-redef]
    else:
        from fuzzy_diag.scenarios.hierarchy import HierarchyFile as model  # type: ignore[no-redef]
    schema = model.model_json_schema(by_alias=True, mode="validation")
    if kind is FileKind.rule_file:
        _allow_rule_file_shorthands(schema)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", **schema, "title": TITLES[kind]}


def _allow_rule_file_shorthands(schema: dict[str, Any]) -> None:
    """What the models' before-validators accept beyond their field types: a term
    parameter (or a point's x, mu) may name a constant, and ``NAME: 2.0`` is short for
    ``NAME: {value: 2.0}`` in ``constants``."""
    number_or_name = {"anyOf": [{"type": "number"}, {"type": "string", "description": "the name of a constant, optionally signed"}]}
    for name, definition in schema.get("$defs", {}).items():
        properties = definition.get("properties", {})
        is_term = "shape" in properties and "const" in properties["shape"]
        if is_term or name == "Point":
            for field, spec in properties.items():
                if spec.get("type") == "number":
                    properties[field] = {**{k: v for k, v in spec.items() if k != "type"}, **number_or_name}
    constants = schema["properties"].get("constants", {})
    for pattern, entry in constants.get("patternProperties", {}).items():
        constants["patternProperties"][pattern] = {"anyOf": [{"type": "number"}, entry]}


def register(app: typer.Typer) -> None:
    @app.command()
    def schema(
        kind: FileKind = typer.Argument(..., help="which file kind: rule-file, world, hierarchy or tune"),
        output: Optional[Path] = typer.Option(None, "--output", "-o", help="write the schema to this .json file instead of printing it"),
        force: bool = typer.Option(False, help="replace --output if it exists"),
    ) -> None:
        """Print the JSON Schema of a file kind, for an editor's YAML language server."""
        from fuzzy_diag.cli.main import BadInput, friendly

        @friendly
        def run() -> None:
            text = json.dumps(schema_of(kind), indent=2, ensure_ascii=False) + "\n"
            if output is None:
                typer.echo(text, nl=False)
                return
            if output.suffix.lower() != ".json":
                raise BadInput(f"{output}: a schema is written to a .json file")
            typer.echo(f"wrote {write_text(output, text, force=force)}")

        run()
