"""`fuzzy-diag schema`: the JSON Schemas accept every file that ships and catch what an
editor should flag (an unknown key, a misspelt shape, a wrong type)."""

from __future__ import annotations

import json

import pytest
import yaml
from typer.testing import CliRunner

from fuzzy_diag import rulebases
from fuzzy_diag.cli.main import app
from fuzzy_diag.cli.schema import FileKind, schema_of
from fuzzy_diag.scenarios import catalog

jsonschema = pytest.importorskip("jsonschema")


def validator(kind: FileKind):
    schema = schema_of(kind)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def load(path):
    return yaml.safe_load(path.read_text())


def test_every_shipped_rule_file_fits_the_rule_file_schema():
    check = validator(FileKind.rule_file)
    files = [p for p in rulebases.rule_files() if not p.stem.startswith("diagnostic_robot")] + rulebases.example_files()
    assert files
    for path in files:
        errors = [e.message for e in check.iter_errors(load(path))]
        assert not errors, (path.name, errors[:3])


def test_the_hierarchy_and_every_scenario_fit_their_schemas():
    for hierarchy in ("diagnostic_robot.yaml", "diagnostic_robot_tuned.yaml"):
        assert not list(validator(FileKind.hierarchy).iter_errors(load(rulebases.directory() / hierarchy))), hierarchy
    check = validator(FileKind.world)
    for name in catalog.names():
        errors = [e.message for e in check.iter_errors(load(catalog.resolve(f"builtin:{name}")))]
        assert not errors, (name, errors[:3])


@pytest.mark.parametrize("edit, expected", [
    (lambda d: d.update(colour="red"), "Additional properties are not allowed ('colour'"),
    (lambda d: d["inputs"]["x"]["terms"]["a"].update(shape="triangel"), "triangel"),
    (lambda d: d["inputs"]["x"]["terms"]["a"].update(b=[1]), "is not valid"),
    (lambda d: d.update(type="sugeno"), "'sugeno' is not one of"),
    (lambda d: d["operators"].update({"and": "minimum"}), "'minimum' is not valid"),
])
def test_the_rule_file_schema_flags_what_an_editor_should(edit, expected):
    data = {"schema_version": 1, "name": "s", "type": "takagi_sugeno", "operators": {"and": "min"},
            "constants": {"W": 2, "V": {"value": 1, "unit": "m"}},
            "inputs": {"x": {"range": {"min": 0, "max": 1}, "terms": {"a": {"shape": "triangle", "a": "-W", "b": 0, "c": "W"}}}},
            "outputs": {"y": {}}, "rules": [{"if": "x is not a", "then": {"y": 1}}]}
    check = validator(FileKind.rule_file)
    assert not list(check.iter_errors(data))  # constant names, bare constants and text conditions are accepted
    edit(data)
    messages = " | ".join(e.message for e in check.iter_errors(data))
    assert expected in messages


def test_cli_prints_each_schema_and_refuses_to_overwrite(tmp_path):
    runner = CliRunner()
    for kind in FileKind:
        result = runner.invoke(app, ["schema", kind.value])
        assert result.exit_code == 0 and json.loads(result.output)["title"].startswith("fuzzy-diag")
    target = tmp_path / "rule-file.json"
    assert runner.invoke(app, ["schema", "rule-file", "-o", str(target)]).exit_code == 0
    again = runner.invoke(app, ["schema", "rule-file", "-o", str(target)])
    assert again.exit_code == 1 and "not overwriting" in again.output and "Traceback" not in again.output


def test_the_schemas_in_docs_are_the_current_ones():
    """docs/schemas/*.json (which the examples' yaml-language-server lines point at)."""
    from pathlib import Path

    folder = Path(__file__).parent.parent / "docs" / "schemas"
    for kind in FileKind:
        written = json.loads((folder / f"{kind.value}.json").read_text())
        assert written == schema_of(kind), f"regenerate: fuzzy-diag schema {kind.value} -o docs/schemas/{kind.value}.json --force"


def test_the_shipped_tune_files_fit_their_schema():
    check = validator(FileKind.tune)
    files = sorted(rulebases.tune_directory().glob("*.yaml"))
    assert files
    for path in files:
        assert not list(check.iter_errors(load(path))), path
