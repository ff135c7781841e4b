"""The hostile rule-file corpus (tests/hostile/rule_files/manifest.yaml), run as a user runs it.

Each case goes through the installed ``fuzzy-diag`` in a subprocess, under a 1 GiB limit on
its address space and a timeout, from a folder that holds only the case's file: it must exit
1 with a message naming the file and the line, print no traceback, and leave every file as it
was (nothing written, nothing changed). The limits themselves are in fuzzyspec/limits.py and
docs/rule-files.md ("Limits").
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

CORPUS = Path(__file__).parent / "hostile" / "rule_files"
CASES = yaml.safe_load((CORPUS / "manifest.yaml").read_text(encoding="utf-8"))
MEMORY_LIMIT = 1 << 30     # bytes of address space
TIMEOUT_S = 120            # a bound on a hang, not a speed test (a case takes about a second)


def _ts_header(terms: str) -> str:
    return ("schema_version: 1\nname: big\ntype: takagi_sugeno\ninputs:\n  c:\n    range: {min: 0, max: 1}\n"
            f"    terms:\n{terms}  r:\n    range: {{min: 0, max: 1}}\n    terms: {{t: {{shape: constant, level: 1}}}}\n"
            "outputs:\n  y: {}\n")


def too_big() -> tuple[str, int]:
    return "schema_version: 1\n" + "#" * (3 << 20) + "\n", 2


def too_many_values() -> tuple[str, int]:
    return "schema_version: 1\nname: [" + "1, " * 250_000 + "]\n", 2


def too_many_terms() -> tuple[str, int]:
    terms = "".join(f"      t{k}: {{shape: constant, level: 1}}\n" for k in range(101))
    return _ts_header(terms) + "rules:\n  - {if: {c: t0}, then: {y: 1}}\n", 8


def too_many_rules() -> tuple[str, int]:
    """Six tables of 100 × 100 cells: the sixth brings the file past 50,000 rules."""
    columns = [f"t{k}" for k in range(100)]
    text = _ts_header("".join(f"      {c}: {{shape: constant, level: 1}}\n" for c in columns)) + "tables:\n"
    row = "      - {when: {r: t}, cells: {" + ", ".join(f"{c}: 1" for c in columns) + "}}\n"
    line = 0
    for t in range(6):
        if t == 5:
            line = text.count("\n") + 1
        text += f"  - name: T{t}\n    output: y\n    columns: {{input: c, terms: [{', '.join(columns)}]}}\n    rows:\n" + row * 100
    return text, line


GENERATORS = {f.__name__: f for f in (too_big, too_many_values, too_many_terms, too_many_rules)}


def _limited() -> None:  # in the child, before exec
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def _snapshot(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


def _cli() -> str:
    exe = shutil.which("fuzzy-diag", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("the fuzzy-diag console script is not installed next to this Python")
    return exe


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['file']}-{c['command']}{'-explain' if '--explain' in c.get('args', []) else ''}")
def test_hostile_rule_file_is_refused_with_its_place(case, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    target = work / case["file"]
    line = case["line"]
    if "generated" in case:
        text, line = GENERATORS[case["generated"]]()
        target.write_text(text, encoding="utf-8")
    else:
        shutil.copyfile(CORPUS / case["file"], target)
    before, corpus_before = _snapshot(work), _snapshot(CORPUS)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    done = subprocess.run([_cli(), case["command"], case["file"], *case.get("args", [])], cwd=work, env=env,
                          capture_output=True, text=True, timeout=TIMEOUT_S, preexec_fn=_limited)
    output = done.stdout + done.stderr
    assert done.returncode == 1, output
    assert "Traceback" not in output and "MemoryError" not in output and "RecursionError" not in output
    assert case["expect"] in done.stderr, done.stderr
    place = re.escape(case["file"]) + (rf":{line}(:\d+)?\b" if line is not None else r"\b")
    assert re.search(place, done.stderr), done.stderr
    assert len(done.stderr) < 2000, "a refusal is a line or two, not the hostile text quoted back"
    assert _snapshot(work) == before and _snapshot(CORPUS) == corpus_before
