"""Edit a rule, run it (issue 12): init + edit, one file replaced, --set; provenance.

The end-to-end tests run the installed ``fuzzy-diag`` console script in a fresh
folder, as a user does after ``pip install .`` (tests/test_docs.py runs the README's
commands the same way: there `--set rules.navigation.constants.L3=…` changes the run).
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import pytest

import fuzzyspec
from fuzzyspec import SpecError, builtins
from fuzzy_diag.scenarios import catalog, prepare
from fuzzy_diag.scenarios.hierarchy import ROLES, load_hierarchy
from fuzzy_diag.scenarios.runner import run



def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def metrics(folder: Path) -> dict:
    return json.loads((folder / "metrics.json").read_text())


# -- the three ways, through the installed entry point ---------------------------------
def test_init_copies_wired_files_and_an_edited_cell_changes_the_run(fuzzy_diag_cli, tmp_path):
    made = fuzzy_diag_cli("init", "my", cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    names = {p.name for p in (tmp_path / "my").iterdir()}
    assert names == {"diagnostic_robot.yaml", "static_obstacle.yaml"} | {f"{r}.yaml" for r in ROLES}
    assert "fuzzy-diag simulate my/static_obstacle.yaml" in made.stdout

    base = fuzzy_diag_cli("simulate", "my/static_obstacle.yaml", "-q", "-o", "before", cwd=tmp_path)
    assert base.returncode == 0, base.stderr
    nav = tmp_path / "my" / "navigation.yaml"
    # One cell of Table 1 (row delta_theta Large, column SN: the fault a little to the right,
    # where the robot starts), as a person would edit it: the first "SN: -L1" in the file.
    edited_text, n = re.subn(r"SN: -L1\b", "SN: -L6", nav.read_text(), count=1)
    assert n == 1
    nav.write_text(edited_text)
    edited = fuzzy_diag_cli("simulate", "my/static_obstacle.yaml", "-q", "-o", "after", cwd=tmp_path)
    assert edited.returncode == 0, edited.stderr

    assert re.search(r"^\s+navigation\s+my/navigation\.yaml\s*$", edited.stdout, re.M), edited.stdout
    used = metrics(tmp_path / "after")["provenance"]["rule_files"]["navigation"]
    assert Path(used["path"]).resolve() == nav.resolve() and used["sha256"] == sha256(nav)
    assert metrics(tmp_path / "before")["provenance"]["rule_files"]["navigation"]["sha256"] != used["sha256"]
    assert (tmp_path / "before" / "trajectory.csv").read_text() != (tmp_path / "after" / "trajectory.csv").read_text()


def test_init_never_overwrites_and_writes_nothing_when_one_file_exists(fuzzy_diag_cli, tmp_path):
    (tmp_path / "my").mkdir()
    (tmp_path / "my" / "navigation.yaml").write_text("mine\n")
    result = fuzzy_diag_cli("init", "my", cwd=tmp_path)
    assert result.returncode == 1 and "Traceback" not in result.stderr
    assert "navigation.yaml" in result.stderr and "never overwrites" in result.stderr
    assert [p.name for p in (tmp_path / "my").iterdir()] == ["navigation.yaml"]
    assert (tmp_path / "my" / "navigation.yaml").read_text() == "mine\n"


def test_a_hierarchy_that_replaces_only_navigation(fuzzy_diag_cli, tmp_path):
    (tmp_path / "my_nav.yaml").write_text(builtins.resolve("builtin:navigation").read_text())
    roles = "\n".join(f"  {r}: {'my_nav.yaml' if r == 'navigation' else 'builtin:' + r}" for r in ROLES)
    hierarchy = builtins.resolve("builtin:diagnostic_robot").read_text()
    start, end = hierarchy.index("rulebases:"), hierarchy.index("switching:")
    (tmp_path / "h.yaml").write_text(hierarchy[:start] + "rulebases:\n" + roles + "\n\n" + hierarchy[end:])
    scenario = catalog.resolve("builtin:static_obstacle").read_text()
    (tmp_path / "s.yaml").write_text(scenario.replace("hierarchy: builtin:diagnostic_robot", "hierarchy: h.yaml"))

    result = fuzzy_diag_cli("simulate", "s.yaml", "-q", "-o", "out", "--set", "sim.time_limit_s=2", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    used = metrics(tmp_path / "out")["provenance"]["rule_files"]
    assert Path(used["navigation"]["path"]).resolve() == (tmp_path / "my_nav.yaml").resolve()
    assert {r: used[r]["builtin"] for r in ROLES if r != "navigation"} == {r: f"builtin:{r}" for r in ROLES if r != "navigation"}
    assert re.search(r"^\s+navigation\s+my_nav\.yaml\s*$", result.stdout, re.M)
    assert re.search(r"^\s+urgency\s+builtin:urgency\s*$", result.stdout, re.M)


def test_a_scenario_that_replaces_one_rule_file(fuzzy_diag_cli, tmp_path):
    (tmp_path / "nav.yaml").write_text(builtins.resolve("builtin:navigation").read_text())
    scenario = catalog.resolve("builtin:static_obstacle").read_text()
    replaced = scenario.replace("hierarchy: builtin:diagnostic_robot",
                                "hierarchy: builtin:diagnostic_robot\n  rules: {navigation: nav.yaml}")
    (tmp_path / "s.yaml").write_text(replaced)
    result = fuzzy_diag_cli("simulate", "s.yaml", "-q", "-o", "out", "--set", "sim.time_limit_s=2", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    used = metrics(tmp_path / "out")["provenance"]["rule_files"]
    assert used["navigation"]["chosen_by"] == "scenario" and used["urgency"]["chosen_by"] == "hierarchy"
    assert "from the scenario's controller.rules" in result.stdout

    (tmp_path / "bad.yaml").write_text(replaced.replace("rules: {navigation: nav.yaml}", "rules: {navigaton: nav.yaml}"))
    bad = fuzzy_diag_cli("simulate", "bad.yaml", "-q", cwd=tmp_path)
    line = next(i for i, l in enumerate(replaced.splitlines(), 1) if "rules: {navigation" in l)
    assert bad.returncode == 1 and f"bad.yaml:{line}:" in bad.stderr and "did you mean 'navigation'" in bad.stderr


def test_a_wrong_set_path_is_a_set_error_with_a_suggestion(fuzzy_diag_cli, tmp_path):
    result = fuzzy_diag_cli("simulate", "builtin:static_obstacle", "-q", "--set", "rules.navigation.constants.L33=18",
                            cwd=tmp_path)
    assert result.returncode == 1 and "Traceback" not in result.stderr
    assert "--set rules.navigation.constants.L33=18" in result.stderr and "did you mean 'L3'" in result.stderr
    assert not (tmp_path / "runs").exists()


def test_version_and_list(fuzzy_diag_cli, tmp_path):
    from importlib import metadata

    version = fuzzy_diag_cli("--version", cwd=tmp_path)
    assert version.returncode == 0 and version.stdout.strip() == f"fuzzy-diag {metadata.version('fuzzy-diag')}"
    listing = fuzzy_diag_cli("list", cwd=tmp_path)
    assert listing.returncode == 0, listing.stderr
    lines = listing.stdout.splitlines()
    for name in [*builtins.names(), *catalog.names()]:
        line = next((l for l in lines if l.split()[:1] == [name]), None)
        assert line is not None, name
        assert len(line.split(None, 1)[1]) > 20  # a description follows the name
    assert re.search(r"^\s+navigation\s+T–S\s+Fault-point search navigation", listing.stdout, re.M)


MPC_BLOCKER = '''
import sys


class _NoScipy:
    """Makes scipy unimportable, as in an install without the mpc extra."""

    def find_spec(self, name, path=None, target=None):
        if name == "scipy" or name.startswith("scipy."):
            raise ImportError(f"No module named {name!r}")
        return None


sys.meta_path.insert(0, _NoScipy())
'''


def test_mpc_without_scipy_names_the_extra_and_exits_1(fuzzy_diag_cli, tmp_path):
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(MPC_BLOCKER)
    result = fuzzy_diag_cli("simulate", "builtin:paper/moving-2", "-q", "--set", "controller.kind=mpc",
                            cwd=tmp_path, env={"PYTHONPATH": str(tmp_path / "site")})
    assert result.returncode == 1, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    assert "--set controller.kind=mpc" in result.stderr and "pip install 'fuzzy-diag[mpc]'" in result.stderr
    assert not (tmp_path / "runs").exists()


# -- the pieces, in process ---------------------------------------------------------------
def test_fuzzyspec_load_finds_builtins_and_refuses_names_outside_the_package():
    assert fuzzyspec.load("builtin:navigation").name == "navigation"
    with pytest.raises(SpecError, match="did you mean 'navigation'"):
        fuzzyspec.load("builtin:navgation")
    for outside in ("builtin:../scenarios/examples/navigation", "builtin:/etc/passwd", "builtin:.hidden"):
        with pytest.raises(SpecError, match="cannot name a file outside its package"):
            fuzzyspec.load(outside)


def test_a_registered_folder_adds_builtins(tmp_path, monkeypatch):
    monkeypatch.setattr(builtins, "_registered", [])
    (tmp_path / "mine.yaml").write_text(builtins.resolve("builtin:urgency").read_text().replace("name: urgency", "name: mine"))
    with pytest.raises(SpecError):
        fuzzyspec.load("builtin:mine")
    builtins.register_folder(tmp_path)
    assert fuzzyspec.load("builtin:mine").name == "mine"


@pytest.mark.parametrize("item, check", [
    ("rules.navigation.constants.L3=18", lambda h: h.systems["navigation"].constants["L3"] == 18.0),
    ("rules.navigation.inputs.theta_fault.terms.Z.a=-20",
     lambda h: h.systems["navigation"].spec.inputs["theta_fault"].terms["Z"].a == -20.0),
    ("rules.navigation.tables.0.rows.0.cells.SP=+L6",
     lambda h: h.systems["navigation"].spec.tables[0].rows[0].cells["SP"] == "+L6"),
    ("rules.navigation.tables.Table 1.rows.0.cells.SP=+L6",
     lambda h: h.systems["navigation"].spec.tables[0].rows[0].cells["SP"] == "+L6"),
    ("hierarchy.switching.avoid_threshold=0.6", lambda h: h.switching.avoid_threshold == 0.6),
])
def test_set_paths_reach_constants_breakpoints_cells_and_the_hierarchy(item, check):
    h = load_hierarchy("builtin:diagnostic_robot", overrides=[item])
    assert check(h)
    assert h.systems["navigation"].constants["L1"] == fuzzyspec.load("builtin:navigation").constants["L1"]


def test_constants_keep_their_unit_and_note_when_set():
    h = load_hierarchy("builtin:diagnostic_robot", overrides=["rules.navigation.constants.L3=18"])
    constant = h.systems["navigation"].spec.constants["L3"]
    assert constant.value == 18.0 and constant.unit == "deg" and constant.note


@pytest.mark.parametrize("item, message", [
    ("rules.navigaton.constants.L3=18", "unknown role 'navigaton' (did you mean 'navigation'?)"),
    ("rules.navigation.constants.L33=18", "unknown key 'L33' in constants (did you mean 'L3'?)"),
    ("rules.navigation.tables.Table 3.rows.0.cells.SP=1", "or by name: 'Table 1', 'Arrival', 'Table 1 (fault behind)', 'Table 2'"),
    ("rules.navigation.tables.0.rows.0.cells.SPP=1", "did you mean 'SP'"),
    ("hierarchy.switching.avoid_treshold=0.6", "did you mean 'avoid_threshold'"),
    ("rule.navigation.constants.L3=18", "unknown key 'rule' (did you mean 'rules'?)"),
])
def test_wrong_set_paths_are_located_at_the_set_with_a_suggestion(item, message):
    with pytest.raises(SpecError) as info:
        prepare.prepare(catalog.resolve("builtin:static_obstacle"), [item])
    assert f"--set {item}" in str(info.value) and message in str(info.value)


def test_rule_files_are_compiled_once_per_process_and_again_when_edited(tmp_path, monkeypatch):
    calls = []
    real = prepare.load_hierarchy
    monkeypatch.setattr(prepare, "load_hierarchy", lambda *a, **k: calls.append(a) or real(*a, **k))
    prepare.clear_cache()
    scenario = catalog.resolve("builtin:navigation")
    first = prepare.prepare(scenario, ["fault.position.x=1.0", "rules.navigation.constants.L3=18"])
    second = prepare.prepare(scenario, ["fault.position.x=2.0", "rules.navigation.constants.L3=18"])
    assert first.hierarchy is second.hierarchy and len(calls) == 1  # another world, the same rule files
    third = prepare.prepare(scenario, ["rules.navigation.constants.L3=17"])
    assert third.hierarchy is not first.hierarchy and len(calls) == 2  # other overrides, another controller

    (tmp_path / "h").mkdir()
    for role in ROLES:
        (tmp_path / "h" / f"{role}.yaml").write_text(builtins.resolve(f"builtin:{role}").read_text())
    (tmp_path / "h" / "h.yaml").write_text(builtins.resolve("builtin:diagnostic_robot").read_text())
    (tmp_path / "s.yaml").write_text(scenario.read_text().replace("builtin:diagnostic_robot", "h/h.yaml"))
    before = prepare.prepare(tmp_path / "s.yaml").hierarchy
    nav = tmp_path / "h" / "navigation.yaml"
    nav.write_text(nav.read_text().replace("L3: {value: 15.0", "L3: {value: 16.0"))
    after = prepare.prepare(tmp_path / "s.yaml").hierarchy
    assert after is not before and after.systems["navigation"].constants["L3"] == 16.0


def test_a_shared_controller_holds_nothing_over_from_the_previous_run():
    """A rule file with on_no_rule_fired: hold keeps a value between evaluations; a cached
    controller must start each run as a fresh one would."""
    world = prepare.prepare(catalog.resolve("builtin:navigation"), ["sim.time_limit_s=1"]).world
    h = prepare.controller_for(world)
    nav = h.systems["navigation"]
    nav._held = {name: 123.0 for name in nav.output_names}
    run(world, hierarchy=h)
    assert all(v != 123.0 for v in nav._held.values())


@pytest.mark.parametrize("line, expected", [
    ("  hierarchy: builtin:diagnostic_robot   # the shipped one\n", "  hierarchy: h.yaml   # the shipped one\n"),
    ("  hierarchy: 'builtin:diagnostic_robot'\n", "  hierarchy: h.yaml\n"),
    ("controller: {hierarchy: builtin:diagnostic_robot, kind: fuzzy}\n", "controller: {hierarchy: h.yaml, kind: fuzzy}\n"),
])
def test_init_rewrites_a_reference_in_place_keeping_the_rest_of_the_line(line, expected):
    from fuzzy_diag.cli.workflow import replace_scalar
    from fuzzyspec.source import parse_document

    text = line if line.startswith("controller") else "controller:\n" + line
    want = expected if line.startswith("controller") else "controller:\n" + expected
    assert replace_scalar(text, parse_document(text), ("controller", "hierarchy"), "h.yaml") == want


def test_init_copies_a_paper_scenario_with_its_reference_block(fuzzy_diag_cli, tmp_path):
    made = fuzzy_diag_cli("init", "m2", "--scenario", "builtin:paper/moving-2", cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    checked = fuzzy_diag_cli("validate", *sorted(p.name for p in (tmp_path / "m2").iterdir()), cwd=tmp_path / "m2")
    assert checked.returncode == 0, checked.stderr
    assert "scenario 'moving-2'" in checked.stdout and "controller hierarchy" in checked.stdout
    shipped = catalog.resolve("builtin:paper/moving-2").read_text()
    copied = (tmp_path / "m2" / "moving-2.yaml").read_text()
    assert copied == shipped.replace("hierarchy: builtin:diagnostic_robot", "hierarchy: diagnostic_robot.yaml")
