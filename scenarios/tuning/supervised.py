"""Supervised tuning of one rule file from a table of inputs and wanted outputs.

What MATLAB users know from ``tunefis`` with training data. The tune file names the rule
file, ``data: table.csv`` (a header of input, signal and output names, one sample a row),
the parameters and the optimiser. Parameters split in two:

* **levels**: constants of a Takagi–Sugeno file used only in the rules' consequents. A
  T–S output is Σ wᵢ zᵢ / Σ wᵢ with the firing strengths wᵢ fixed by the inputs and the
  breakpoints, so it is affine in the levels: y = y(s) + A (c − s). A is measured column by
  column (each level moved by a small step, the file compiled again), each column is
  checked to be linear (a level used in a nonlinear expression, or a circular output, is
  handed to the optimiser instead), and c is the exact least-squares solution, bounded
  (scipy's BVLS) only if the plain one leaves the bounds;
* **breakpoints** (and anything not linear): the optimiser (CMA-ES or differential
  evolution) searches them; every candidate's levels are solved exactly again (variable
  projection), so the optimiser's dimension is the number of breakpoints only.

The fit is the root-mean-square error over every output column, each divided by its
output's range (so steering in degrees and traction in m/s² weigh alike); the report
gives each output's RMSE in its own unit.
"""

from __future__ import annotations

import copy
import csv
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from fuzzyspec import compile_document
from fuzzyspec.errors import EvaluationError, Location, Problem, SpecError
from fuzzyspec.inference import FuzzySystem
from fuzzyspec.output_files import OutputFolder
from fuzzyspec.source import Document, read_document

from ..overrides import OverriddenDocument, apply_overrides, constant_value_path
from . import optimisers
from .parameters import LoadedFiles, ParameterSpace, build_space
from .rewrite import Change, rewrite, shown, value_text
from .tune_file import TuneFile, named_file, read_tune_file

STEP_SHARE = 1e-3       # a level's measuring step, as a share of its bounds' width
LINEAR_TOLERANCE = 1e-9


@dataclass
class Data:
    inputs: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]
    rows: int


@dataclass
class SupervisedSetup:
    path: Path
    tune: TuneFile
    rule_path: Path
    rule_doc: Document
    data: Data
    space: ParameterSpace
    scales: dict[str, float]          # output → the width its errors are divided by


def prepare(path: Path) -> SupervisedSetup:
    tune, doc = read_tune_file(path)
    base = path.parent
    rule_path = named_file(doc, "rule_file", base, "rule file")
    rule_doc = read_document(rule_path)
    system = compile_document(rule_doc)
    data_path = base / str(tune.data)
    if not data_path.is_file():
        raise SpecError([doc.problem(("data",), f"no such data file: {data_path}")])
    data = read_data(data_path, system)
    space = build_space(tune, doc, LoadedFiles({"": rule_doc}))
    others = [p.name for k, p in enumerate(space.parameters) if k in Fit.split(space, rule_doc)[1]]
    if others and tune.optimiser is None:
        raise SpecError([doc.problem(("parameters",), f"{', '.join(others)} are not levels solved by least squares "
                                                      "(breakpoints, or not linear in the outputs): give an optimiser")])
    scales = {}
    for name, wanted in data.outputs.items():
        r = system.output_spec(name).range
        spread = float(np.ptp(wanted)) if wanted.size else 0.0
        scales[name] = (r.max - r.min) if r is not None else (spread or 1.0)
    return SupervisedSetup(path, tune, rule_path, rule_doc, data, space, scales)


def read_data(path: Path, system: FuzzySystem) -> Data:
    """The table: a header of names the rule file knows, then finite numbers; ``file:line:col`` errors."""
    file = str(path)
    with path.open(encoding="utf-8", newline="") as handle:
        rows = list(csv.reader(handle))
    if not rows:
        raise SpecError.at(Location(file), "the data file is empty")
    header = [h.strip() for h in rows[0]]
    needed = list(system.input_names) + list(system.signal_names)
    problems = []
    for c, name in enumerate(header):
        if name not in needed and name not in system.output_names:
            problems.append(Problem(Location(file, 1, c + 1), f"'{name}' is neither an input nor an output of "
                                                               f"{system.name} (inputs: {', '.join(needed)}; outputs: {', '.join(system.output_names)})"))
    missing = [n for n in needed if n not in header]
    if missing:
        problems.append(Problem(Location(file, 1), f"no column for input {', '.join(missing)}"))
    if not any(h in system.output_names for h in header):
        problems.append(Problem(Location(file, 1), f"no column of wanted outputs ({', '.join(system.output_names)})"))
    values = np.zeros((max(len(rows) - 1, 0), len(header)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            problems.append(Problem(Location(file, r), f"{len(row)} values, the header has {len(header)}"))
            continue
        for c, text in enumerate(row):
            try:
                value = float(text)
            except ValueError:
                problems.append(Problem(Location(file, r, c + 1), f"{header[c]}: '{text}' is not a number"))
                continue
            if not math.isfinite(value):
                problems.append(Problem(Location(file, r, c + 1), f"{header[c]}: {text} is not a finite number"))
            values[r - 2, c] = value
    if len(rows) < 2:
        problems.append(Problem(Location(file), "no data rows below the header"))
    if problems:
        raise SpecError(problems)
    columns = {h: values[:, c] for c, h in enumerate(header)}
    return Data({n: columns[n] for n in needed}, {n: columns[n] for n in header if n in system.output_names}, len(rows) - 1)


# -- evaluating a candidate ----------------------------------------------------------------------
def compile_with(doc: Document, items: Sequence[str]) -> FuzzySystem:
    """The rule file with ``items`` (``constants.L3=…``) applied, compiled (the --set machinery)."""
    data = copy.deepcopy(doc.data)
    applied = apply_overrides(data, list(items), redirect=constant_value_path, may_add=False)
    return compile_document(OverriddenDocument(doc.file, data, doc.value_positions, doc.key_positions, overridden=applied))


class Fit:
    """Outputs of the rule file at given parameter values, and the exact levels for given breakpoints."""

    def __init__(self, setup: SupervisedSetup):
        self.setup, self.space = setup, setup.space
        self.levels, self.others = self.split(setup.space, setup.rule_doc)

    @staticmethod
    def split(space: ParameterSpace, rule_doc: Document) -> tuple[list[int], list[int]]:
        """Indices of the levels (T–S constants used only in consequents) and of the rest."""
        takagi_sugeno = rule_doc.data.get("type") == "takagi_sugeno"
        in_terms = _constants_in_terms(rule_doc.data)
        levels = [k for k, p in enumerate(space.parameters)
                  if takagi_sugeno and p.kind == "constant" and p.path[1] not in in_terms]
        return levels, [k for k in range(len(space.parameters)) if k not in levels]

    def outputs(self, x: np.ndarray) -> dict[str, np.ndarray] | None:
        try:
            system = compile_with(self.setup.rule_doc, self.space.items(x))
            out = system.evaluate(self.setup.data.inputs)
        except (SpecError, EvaluationError):
            return None
        return {name: np.asarray(out[name], float) for name in self.setup.data.outputs}

    def residual(self, y: dict[str, np.ndarray]) -> np.ndarray:
        return np.concatenate([(y[n] - self.setup.data.outputs[n]) / self.setup.scales[n] for n in self.setup.data.outputs])

    def error(self, x: np.ndarray) -> float:
        y = self.outputs(x)
        return math.inf if y is None else float(np.sqrt(np.mean(self.residual(y) ** 2)))

    def solve_levels(self, x: np.ndarray) -> np.ndarray:
        """``x`` with its levels replaced by the least-squares solution (the others fixed)."""
        if not self.levels:
            return x
        base = self.outputs(x)
        if base is None:
            return x
        r0 = self.residual(base)
        linear, columns = [], []
        for k in self.levels:
            p = self.space.parameters[k]
            h = STEP_SHARE * (p.high - p.low)
            one, two = x.copy(), x.copy()
            one[k] += h
            two[k] += 2 * h
            y1, y2 = self.outputs(one), self.outputs(two)
            if y1 is None or y2 is None:
                continue
            column = (self.residual(y1) - r0) / h
            second = (self.residual(y2) - r0) / (2 * h)
            if np.allclose(column, second, rtol=1e-6, atol=LINEAR_TOLERANCE):
                linear.append(k)
                columns.append(column)
        if not linear:
            return x
        a = np.stack(columns, axis=1)
        idx = np.array(linear)
        # r(c) = r0 + A (c − x): minimise |r0 + A d|, d = c − x
        d, *_ = np.linalg.lstsq(a, -r0, rcond=None)
        c = x[idx] + d
        low, high = self.space.low[idx], self.space.high[idx]
        if np.any(c < low) or np.any(c > high):
            from scipy.optimize import lsq_linear

            c = x[idx] + lsq_linear(a, -r0, bounds=(low - x[idx], high - x[idx]), method="bvls").x
        out = x.copy()
        out[idx] = c
        return out


def _constants_in_terms(data: dict) -> set[str]:
    """Names used as term parameters (breakpoints), not as levels."""
    used = set()
    for section in ("inputs", "outputs"):
        for spec in (data.get(section) or {}).values():
            for term in ((spec or {}).get("terms") or {}).values():
                if isinstance(term, dict):
                    for key, value in term.items():
                        if key != "shape" and isinstance(value, str):
                            used.add(value.strip().lstrip("+-").strip())
                elif isinstance(term, str):   # the one-line form: shape(a=NAME, ...)
                    used.update(re.findall(r"=\s*[+-]?\s*([A-Za-z_][A-Za-z0-9_]*)", term))
    return used


@dataclass
class SupervisedResult:
    setup: SupervisedSetup
    start_error: float
    error: float
    values: np.ndarray
    written: dict[str, float]
    per_output: dict[str, tuple[float, float]]   # output → (RMSE at the start, tuned), in its unit
    files: dict[str, Path]

    def summary_lines(self) -> list[str]:
        lines = [f"fit: normalised RMSE {self.start_error:.6g} -> {self.error:.6g} on {self.setup.data.rows} rows"]
        for name, (before, after) in self.per_output.items():
            lines.append(f"  {name}: RMSE {before:.6g} -> {after:.6g}")
        lines.append(f"wrote {', '.join(str(p) for p in self.files.values())}")
        return lines


def fit(setup: SupervisedSetup) -> np.ndarray:
    """The best parameters: exact levels, and the optimiser for the rest (if any)."""
    model = Fit(setup)
    space = setup.space
    if not model.others:
        return model.solve_levels(space.start)
    others = np.array(model.others)
    best = {"error": math.inf, "x": space.start}
    weight = setup.tune.constraints.repair_penalty

    def evaluate(units: Sequence[np.ndarray]) -> list[float]:
        values = []
        for u in units:
            x = space.start.copy()
            x[others] = space.low[others] + np.clip(u, 0, 1) * (space.high[others] - space.low[others])
            y, ordered = space.repair(x)
            solved = model.solve_levels(y) if ordered else y
            error = model.error(solved) if ordered else math.inf
            if error < best["error"]:
                best.update(error=error, x=solved)
            values.append((error if math.isfinite(error) else 1e6) + weight * space.penalty(x, y))
        return values

    evaluate([space.to_unit(space.start)[others]])
    optimisers.minimise(evaluate, space.to_unit(space.start)[others], setup.tune.optimiser)  # type: ignore[arg-type]
    return best["x"]


def tune_rule_file(setup: SupervisedSetup, out: Path, *, force: bool = False) -> SupervisedResult:
    folder = OutputFolder(out, force=force, inputs=(setup.path, setup.rule_path))
    name = setup.rule_path.name
    folder.check([name, "report.md", "summary.json"])
    model = Fit(setup)
    space = setup.space
    x = fit(setup)
    texts = [value_text(float(v), p.low, p.high) for p, v in zip(space.parameters, x)]
    if space.violations(np.array([float(t) for t in texts])) or model.error(np.array([float(t) for t in texts])) > model.error(x) + 1e-9:
        texts = [repr(float(v)) for v in x]    # rounding would cost accuracy: write the values in full
    written = np.array([float(t) for t in texts])
    changes = [Change(p.path, p.start, float(t), t) for p, t in zip(space.parameters, texts) if float(t) != p.start]
    original = setup.rule_path.read_text(encoding="utf-8")
    text = rewrite(original, changes, setup.tune.name, str(setup.rule_path)) if changes else original
    files = {"rule_file": folder.write_text(name, text)}
    tuned = compile_document(read_document(files["rule_file"]))   # the written file loads
    per_output = {}
    start_out, tuned_out = model.outputs(space.start), tuned.evaluate(setup.data.inputs)
    for n, wanted in setup.data.outputs.items():
        before = float(np.sqrt(np.mean((start_out[n] - wanted) ** 2))) if start_out is not None else math.nan
        per_output[n] = (before, float(np.sqrt(np.mean((np.asarray(tuned_out[n]) - wanted) ** 2))))
    start_error, error = model.error(space.start), model.error(written)
    result = SupervisedResult(setup, start_error, error, x, dict(zip(space.names, written.tolist())), per_output, files)
    files["report"] = folder.write_text("report.md", _report(result, model) + "\n")
    files["summary"] = folder.write_text("summary.json", json.dumps({
        "rows": setup.data.rows, "normalised_rmse": {"start": start_error, "tuned": error},
        "rmse": {n: {"start": b, "tuned": a} for n, (b, a) in per_output.items()},
        "levels_solved_exactly": [space.names[k] for k in model.levels],
        "optimised": [space.names[k] for k in model.others], "written": result.written}, indent=2) + "\n")
    return result


def _optimiser_words(s: SupervisedSetup) -> str:
    o = s.tune.optimiser
    return "" if o is None or not Fit.split(s.space, s.rule_doc)[1] else \
        f" ({o.method}, {o.generations} generations of {o.population}, seed {o.seed})"


def _report(result: SupervisedResult, model: Fit) -> str:
    s = result.setup
    lines = [f"# Tune `{s.tune.name}` (supervised)", "", s.tune.description.strip(), "",
             f"Rule file `{s.rule_path}` fitted to `{s.tune.data}` ({s.data.rows} rows). Levels solved by least "
             f"squares: {', '.join(s.space.names[k] for k in model.levels) or 'none'}; optimised: "
             f"{', '.join(s.space.names[k] for k in model.others) or 'none'}" + _optimiser_words(s) + ".", "",
             "| output | RMSE at the start | RMSE tuned |", "|---|---:|---:|"]
    lines += [f"| {n} | {b:.6g} | {a:.6g} |" for n, (b, a) in result.per_output.items()]
    lines += ["", f"Normalised RMSE (each output divided by its range): {result.start_error:.6g} → {result.error:.6g}.", "",
              "| parameter | start | tuned | bounds |", "|---|---:|---:|---|"]
    lines += [f"| {p.name} | {shown(p.start)} | {shown(result.written[p.name])} | [{shown(p.low)}, {shown(p.high)}] |"
              for p in s.space.parameters]
    return "\n".join(lines)
