"""The hostile command-line corpus (tests/hostile/cli/cases.yaml; issue 11).

Every case runs the installed ``fuzzy-diag`` in a subprocess under a memory limit
(RLIMIT_AS), a CPU limit and a timeout, in a fresh folder it sets up (files, symlinks
out of it, hard links, pipes), and asserts: exit 1, a message naming the path or
place, no traceback, and that nothing in the tree changed except the intended output
(every file's content and inode, every link's target).
"""

from __future__ import annotations

import hashlib
import os
import resource
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
CASES = yaml.safe_load((REPO / "tests" / "hostile" / "cli" / "cases.yaml").read_text(encoding="utf-8"))
MEMORY_BYTES = 1 << 30      # 1 GiB of address space
CPU_SECONDS = 60
TIMEOUT_S = 120             # wall clock, on a loaded machine; only a hang reaches it
PLACEHOLDERS = {"{deep}": "[" * 1000 + "]" * 1000, "{long}": "[" + "1, " * 7000 + "1]", "{longname}": "n" * 300}


def fuzzy_diag() -> str:
    beside = Path(sys.executable).with_name("fuzzy-diag")
    found = str(beside) if beside.exists() else shutil.which("fuzzy-diag")
    if not found:
        pytest.skip("fuzzy-diag is not installed")
    return found


def set_up(work: Path, outside: Path, setup: dict) -> None:
    for name in setup.get("dirs", []):
        (work / name).mkdir(parents=True, exist_ok=True)
    for name, text in setup.get("files", {}).items():
        (work / name).parent.mkdir(parents=True, exist_ok=True)
        (work / name).write_text(text, encoding="utf-8")
    for name, source in setup.get("copy", {}).items():
        (work / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(REPO / source, work / name)
    for name, pairs in setup.get("replace", {}).items():
        text = (work / name).read_text(encoding="utf-8")
        for old, new in pairs:
            assert old in text, f"set-up: {old!r} not in {name}"
            text = text.replace(old, new)
        (work / name).write_text(text, encoding="utf-8")
    for name, target in setup.get("links", {}).items():
        (work / name).parent.mkdir(parents=True, exist_ok=True)
        (work / name).symlink_to(target.replace("{outside}", str(outside)))
    for name, existing in setup.get("hardlinks", {}).items():
        os.link(work / existing, work / name)
    for name in setup.get("fifos", []):
        os.mkfifo(work / name)
    for name in setup.get("readonly", []):
        (work / name).chmod(0o500)


def snapshot(root: Path) -> dict[str, tuple]:
    """Every entry below ``root``: (kind, inode, content hash or link target)."""
    seen = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            path = Path(folder, name)
            info = path.lstat()
            if stat.S_ISLNK(info.st_mode):
                seen[str(path.relative_to(root))] = ("link", info.st_ino, os.readlink(path))
            elif stat.S_ISREG(info.st_mode):
                seen[str(path.relative_to(root))] = ("file", info.st_ino, hashlib.sha256(path.read_bytes()).hexdigest())
            else:
                seen[str(path.relative_to(root))] = (stat.S_IFMT(info.st_mode), info.st_ino, None)
    return seen


def limits(case: dict):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
        resource.setrlimit(resource.RLIMIT_CPU, (CPU_SECONDS, CPU_SECONDS))
        if "fsize" in case.get("limits", {}):
            size = case["limits"]["fsize"]
            resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))
    return apply


def changed(before: dict, after: dict, allowed: list[str]) -> list[str]:
    def intended(path: str) -> bool:
        return any(path == a or path.startswith(a.rstrip("/") + "/") for a in allowed)

    return sorted(p for p in set(before) | set(after) if before.get(p) != after.get(p) and not intended(p))


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_hostile_command_line(case, tmp_path):
    if case.get("setup", {}).get("readonly") and os.geteuid() == 0:
        pytest.skip("root writes into read-only folders")
    work, outside = tmp_path / "work", tmp_path / "outside"
    work.mkdir()
    outside.mkdir()
    (outside / "precious.txt").write_text("the user's file outside the folder named\n")
    set_up(work, outside, case.get("setup", {}))
    before = snapshot(tmp_path)
    args = [arg for arg in case["args"]]
    for key, value in PLACEHOLDERS.items():
        args = [a.replace(key, value) for a in args]
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg", "COLUMNS": "200"}
    try:
        done = subprocess.run([fuzzy_diag(), *args], cwd=work, capture_output=True, text=True, env=env,
                              timeout=TIMEOUT_S, preexec_fn=limits(case), stdin=subprocess.DEVNULL)
    finally:
        for name in case.get("setup", {}).get("readonly", []):
            (work / name).chmod(0o700)
    said = done.stdout + done.stderr
    assert "Traceback" not in said, said
    assert done.returncode == 1, said
    for fragment in case["expect"]:
        assert fragment in said, f"{fragment!r} not in: {said}"
    assert changed(before, snapshot(tmp_path), ["work/" + c for c in case.get("changes", [])]) == [], said
    for allowed in case.get("changes", []):  # an intended output left nothing half-written in it
        target = work / allowed
        assert not target.is_dir() or not any(p.name.endswith(".part") or ".part." in p.name
                                              for p in target.rglob("*")), sorted(target.rglob("*"))


# -- the same classes, in process, where a subprocess cannot reach ------------------------
def test_builtin_never_resolves_through_a_symlink_out_of_its_folder(tmp_path, monkeypatch):
    from fuzzyspec import builtins

    shipped, secret = tmp_path / "shipped", tmp_path / "secret.yaml"
    shipped.mkdir()
    secret.write_text("schema_version: 1\n")
    (shipped / "leak.yaml").symlink_to(secret)
    monkeypatch.setattr(builtins, "_registered", [shipped])
    monkeypatch.setattr(builtins, "_entry_point_folders", lambda: ())
    assert "leak" not in builtins.names()
    with pytest.raises(builtins.BuiltinNotFound, match="symbolic link leading out of"):
        builtins.resolve("builtin:leak")


def test_builtin_name_with_a_newline_or_nul_is_not_a_name():
    from fuzzyspec import builtins

    for name in ("navigation\n", "nav\x00igation"):
        with pytest.raises(builtins.BuiltinNotFound, match="not a built-in name") as info:
            builtins.check_name(name)
        assert "\n" not in str(info.value) and "\x00" not in str(info.value)


def test_a_set_value_nested_100000_deep_is_refused_without_recursing():
    from fuzzyspec.errors import SpecError
    from fuzzy_diag.scenarios.overrides import MAX_VALUE_DEPTH, parse_override

    with pytest.raises(SpecError, match="at most 10,000"):
        parse_override("robot.start.x=" + "[" * 100_000 + "]" * 100_000)
    with pytest.raises(SpecError, match=f"deeper than {MAX_VALUE_DEPTH}"):
        parse_override("robot.start.x=" + "[" * (MAX_VALUE_DEPTH + 1) + "]" * (MAX_VALUE_DEPTH + 1))
    assert parse_override("a.b=" + "[" * MAX_VALUE_DEPTH + "]" * MAX_VALUE_DEPTH)[1] is not None
    assert parse_override("sim.time_limit_s=1e2") == (["sim", "time_limit_s"], 100.0)


@pytest.mark.parametrize("items, fragment", [
    (["sim.time_limit_s=3600.5"], "3600 s"),
    (["sim.step_s=1.5", "sim.time_limit_s=100.0"], "1 s per control step"),
    (["sim.step_s=0.0359", "sim.time_limit_s=3600.0"], "100,000 steps"),
])
def test_run_limits_refuse_past_the_documented_bound(items, fragment):
    from fuzzyspec.errors import SpecError
    from fuzzy_diag.scenarios.world import load_world

    with pytest.raises(SpecError, match=fragment) as info:
        load_world(REPO / "scenarios" / "examples" / "static_obstacle.yaml", items)
    assert "--set sim." in str(info.value) or "static_obstacle.yaml:" in str(info.value)


def test_run_limits_accept_the_bound_itself():
    from fuzzy_diag.scenarios.world import MAX_STEPS, MAX_TIME_LIMIT_S, load_world

    world = load_world(REPO / "scenarios" / "examples" / "static_obstacle.yaml",
                       [f"sim.time_limit_s={MAX_TIME_LIMIT_S}", f"sim.step_s={MAX_TIME_LIMIT_S / MAX_STEPS}"])
    assert round(world.time_limit / world.step) == MAX_STEPS


def test_simulate_refuses_its_outputs_before_it_runs(tmp_path, monkeypatch):
    from fuzzyspec.output_files import OutputError
    from fuzzy_diag.scenarios import runner
    from fuzzy_diag.scenarios.world import load_world

    (tmp_path / "speed.png").write_text("mine")
    monkeypatch.setattr(runner, "run", lambda *a, **k: pytest.fail("ran before refusing"))
    with pytest.raises(OutputError, match="speed.png: exists"):
        runner.run_scenario(load_world(REPO / "scenarios" / "examples" / "static_obstacle.yaml"), tmp_path)
    assert (tmp_path / "speed.png").read_text() == "mine"
