"""What a tune changes: the parameters (found in the rule files), their bounds and orderings.

A parameter is one number of a rule file (a named constant, or a breakpoint written as a
number) or of the hierarchy file. Tuning candidates are exactly ``--set`` items
(scenarios/overrides.py): ``rules.navigation.constants.L3=16.2``, so a candidate runs
through the same machinery, and the same per-process compiled-hierarchy cache, as any
``--set`` (scenarios/prepare.py). Nothing here knows which constants the controller has:
they are read from the files the tune names, and every name in the tune file is checked
against them, with the tune file's ``file:line:col``.

Orderings. A triangle needs a ≤ b ≤ c, a trapezoid a ≤ b ≤ c ≤ d, a shoulder a ≤ b: a
candidate that breaks one does not even load. These are derived from the term
definitions (wherever a tuned parameter appears in a term, signed constants included).
With ``keep_term_order`` the tops of an input's terms also keep the order they start in,
and ``increasing`` chains add declared orderings. A candidate is *repaired* (moved to the
nearest ordered point by pairwise averaging, then clipped to the bounds) and *penalised*
by how far the repair moved it (:meth:`ParameterSpace.repair`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fuzzyspec.errors import Location, Problem, SpecError, did_you_mean
from fuzzyspec.source import Document

from .orderings import REPAIR_SWEEPS, Affine, Constraint, _number, derived_constraints, meet
from .tune_file import ParameterEntry, TuneFile

HIERARCHY = "hierarchy"
UNTUNABLE_HIERARCHY = {("equipment", "protection_margin_m"): "must equal every world's protection_margin_m",
                       ("schema_version",): "is the file format"}


@dataclass(frozen=True)
class Parameter:
    """One tuned number: where it lives, where it starts, its bounds."""

    name: str                 # navigation.L3, navigation.theta_fault.Z.a, hierarchy.switching.avoid_threshold
    role: str | None          # the rule file's role; None for the hierarchy file; "" for a supervised tune's one file
    path: tuple[str, ...]     # inside its file: (constants, L3), (inputs, theta_fault, terms, Z, a), (switching, ...)
    start: float
    low: float
    high: float
    kind: str                 # constant | breakpoint | hierarchy
    unit: str | None
    where: Location           # the tune file's entry

    def item(self, value: float) -> str:
        """The ``--set`` item that gives this parameter ``value``."""
        dotted = ".".join(self.path)
        if self.role is None:
            return f"hierarchy.{dotted}={yaml_float(value)}"
        if self.role == "":
            return f"{dotted}={yaml_float(value)}"
        return f"rules.{self.role}.{dotted}={yaml_float(value)}"


def yaml_float(value: float) -> str:
    """A float that YAML reads back as the same float (``1e-05`` alone would be a string)."""
    text = repr(float(value))
    if "e" in text and "." not in text.split("e")[0]:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}.0e{exponent}"
    return text


@dataclass
class ParameterSpace:
    parameters: list[Parameter]
    constraints: list[Constraint] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)      # what "constants: all" left out, and why

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.parameters]

    @property
    def start(self) -> np.ndarray:
        return np.array([p.start for p in self.parameters])

    @property
    def low(self) -> np.ndarray:
        return np.array([p.low for p in self.parameters])

    @property
    def high(self) -> np.ndarray:
        return np.array([p.high for p in self.parameters])

    def to_unit(self, x: np.ndarray) -> np.ndarray:
        return (np.asarray(x, float) - self.low) / (self.high - self.low)

    def from_unit(self, u: np.ndarray) -> np.ndarray:
        return self.low + np.clip(np.asarray(u, float), 0.0, 1.0) * (self.high - self.low)

    def items(self, x: np.ndarray) -> tuple[str, ...]:
        """The ``--set`` items of candidate ``x`` (every parameter, in order)."""
        return tuple(p.item(float(v)) for p, v in zip(self.parameters, x))

    def violations(self, x: np.ndarray) -> list[tuple[Constraint, float]]:
        return [(c, v) for c in self.constraints if (v := c.violation(x)) > 1e-12]

    def repair(self, x: np.ndarray) -> tuple[np.ndarray, bool]:
        """The nearest ordered point by pairwise averaging, inside the bounds; whether it is ordered.

        Each violated ``lower ≤ upper`` moves both tuned sides to their meeting point (one
        side if the other is fixed), and everything is clipped to the bounds, until no
        constraint is violated or the sweeps run out."""
        y = np.clip(np.asarray(x, float).copy(), self.low, self.high)
        for _ in range(REPAIR_SWEEPS):
            moved = False
            for c in self.constraints:
                if c.violation(y) <= 1e-12:
                    continue
                moved = True
                meet(c, y)
            y = np.clip(y, self.low, self.high)
            if not moved:
                return y, True
        return y, not self.violations(y)

    def penalty(self, x: np.ndarray, repaired: np.ndarray) -> float:
        """Squared distance the repair moved ``x``, each parameter scaled by its range."""
        return float(np.sum((self.to_unit(x) - self.to_unit(repaired)) ** 2))


# -- building the space from the tune file and the loaded files ---------------------------------
@dataclass
class LoadedFiles:
    """The documents a tune changes: rule files by role ("" for a supervised tune), and the hierarchy."""

    rule_files: dict[str, Document]
    hierarchy: Document | None = None


def build_space(tune: TuneFile, tune_doc: Document, files: LoadedFiles) -> ParameterSpace:
    """Every parameter the tune file names, checked against ``files``; SpecError with its lines."""
    builder = _Builder(tune, tune_doc, files)
    for i, entry in enumerate(tune.parameters):
        builder.add(i, entry)
    builder.duplicates()
    if builder.problems:
        raise SpecError(builder.problems)
    space = ParameterSpace(builder.parameters, notes=builder.notes)
    space.constraints = derived_constraints(space, files, keep_term_order=tune.constraints.keep_term_order)
    space.constraints += builder.declared_chains(space)
    if builder.problems:
        raise SpecError(builder.problems)
    return space


class _Builder:
    def __init__(self, tune: TuneFile, doc: Document, files: LoadedFiles):
        self.tune, self.doc, self.files = tune, doc, files
        self.parameters: list[Parameter] = []
        self.problems: list[Problem] = []
        self.notes: list[str] = []
        self.entry_of: list[int] = []

    def fail(self, path: tuple, message: str) -> None:
        self.problems.append(self.doc.problem(path, message))

    def add(self, i: int, entry: ParameterEntry) -> None:
        here = ("parameters", i)
        if entry.kind == "hierarchy":
            self._hierarchy(i, entry)
            return
        role = self._role(i, entry)
        if role is None:
            return
        data = self.files.rule_files[role].data
        if entry.kind == "constant":
            constants = data.get("constants") or {}
            if entry.constant not in constants:
                self.fail(here + ("constant",), f"no constant '{entry.constant}' in {self._file_name(role)}"
                          f"{did_you_mean(str(entry.constant), constants)}; it has {', '.join(constants) or 'none'}")
                return
            self._constant(i, entry, role, str(entry.constant), constants[entry.constant])
        elif entry.kind == "constants":
            constants = data.get("constants") or {}
            for name in entry.exclude:
                if name not in constants:
                    self.fail(here + ("exclude",), f"no constant '{name}' in {self._file_name(role)}{did_you_mean(name, constants)}")
            for name, written in constants.items():
                if name in entry.exclude:
                    continue
                if _number(written) == 0.0:
                    self.notes.append(f"{self._prefix(role)}{name} left out: it is 0, so relative bounds are empty "
                                      "(name it on its own with min and max to tune it)")
                    continue
                self._constant(i, entry, role, name, written)
        else:
            self._breakpoint(i, entry, role, data)

    def _role(self, i: int, entry: ParameterEntry) -> str | None:
        roles = self.files.rule_files
        if self.tune.supervised:
            if entry.file is not None:
                self.fail(("parameters", i, "file"), "a supervised tune has one rule file: leave out 'file'")
                return None
            return ""
        if entry.file is None:
            self.fail(("parameters", i), f"say which rule file: file: ROLE (one of {', '.join(roles)})")
            return None
        if entry.file not in roles:
            self.fail(("parameters", i, "file"), f"unknown role '{entry.file}'{did_you_mean(entry.file, roles)}; "
                                                 f"the hierarchy's roles are {', '.join(roles)}")
            return None
        return entry.file

    def _file_name(self, role: str) -> str:
        return self.files.rule_files[role].file if role == "" else f"the {role} rule file ({self.files.rule_files[role].file})"

    @staticmethod
    def _prefix(role: str) -> str:
        return f"{role}." if role else ""

    def _bounds(self, i: int, entry: ParameterEntry, start: float, name: str) -> tuple[float, float] | None:
        if entry.relative is not None:
            a, b = start * (1 - entry.relative), start * (1 + entry.relative)
            return (min(a, b), max(a, b))
        low, high = float(entry.min), float(entry.max)  # type: ignore[arg-type]
        if not low <= start <= high:
            self.fail(("parameters", i, "min"), f"{name} starts at {start:g}, outside its bounds [{low:g}, {high:g}]")
            return None
        return low, high

    def _constant(self, i: int, entry: ParameterEntry, role: str, name: str, written: Any) -> None:
        start = _number(written)
        if start is None:
            self.fail(("parameters", i), f"constant {name} of {self._file_name(role)} is not a number")
            return
        full = self._prefix(role) + name
        bounds = self._bounds(i, entry, start, full)
        if bounds is not None:
            unit = written.get("unit") if isinstance(written, dict) else None
            self._keep(i, Parameter(full, role, ("constants", name), start, *bounds, "constant", unit,
                                    self.doc.location(("parameters", i))))

    def _breakpoint(self, i: int, entry: ParameterEntry, role: str, data: dict) -> None:
        variable, term, parameter = str(entry.term).split(".")
        here = ("parameters", i, "term")
        section = "inputs" if variable in (data.get("inputs") or {}) else "outputs"
        variables = {**(data.get("inputs") or {}), **(data.get("outputs") or {})}
        if variable not in variables:
            self.fail(here, f"no input or output '{variable}' in {self._file_name(role)}{did_you_mean(variable, variables)}")
            return
        terms = (variables[variable] or {}).get("terms") or {}
        if term not in terms:
            self.fail(here, f"{variable} has no term '{term}'{did_you_mean(term, terms)}; it has {', '.join(terms) or 'none'}")
            return
        written = terms[term]
        if not isinstance(written, dict):
            self.fail(here, f"{variable}.{term} is written in its one-line form; write it as a mapping to tune it")
            return
        if parameter not in written or parameter == "shape":
            names = [k for k in written if k != "shape"]
            self.fail(here, f"{variable}.{term} ({written.get('shape')}) has no parameter '{parameter}'"
                            f"{did_you_mean(parameter, names)}; it has {', '.join(names)}")
            return
        value = written[parameter]
        if isinstance(value, str):
            self.fail(here, f"{variable}.{term}.{parameter} is the constant '{value.strip().lstrip('+-').strip()}': "
                            "tune the constant instead (constant: NAME)")
            return
        start = _number(value)
        if start is None:
            self.fail(here, f"{variable}.{term}.{parameter} is not a number")
            return
        full = self._prefix(role) + str(entry.term)
        bounds = self._bounds(i, entry, start, full)
        if bounds is not None:
            unit = (variables[variable] or {}).get("unit")
            self._keep(i, Parameter(full, role, (section, variable, "terms", term, parameter), start, *bounds,
                                    "breakpoint", unit, self.doc.location(("parameters", i))))

    def _hierarchy(self, i: int, entry: ParameterEntry) -> None:
        here = ("parameters", i, "hierarchy")
        if self.files.hierarchy is None:
            self.fail(here, "a supervised tune has no hierarchy")
            return
        path = tuple(str(entry.hierarchy).split("."))
        if path in UNTUNABLE_HIERARCHY:
            self.fail(here, f"{entry.hierarchy} cannot be tuned: it {UNTUNABLE_HIERARCHY[path]}")
            return
        node: Any = self.files.hierarchy.data
        for k, part in enumerate(path):
            if not isinstance(node, dict) or part not in node:
                keys = list(node) if isinstance(node, dict) else []
                self.fail(here, f"the hierarchy file has no '{'.'.join(path[:k + 1])}'{did_you_mean(part, keys)}"
                                + (f"; there: {', '.join(keys)}" if keys else ""))
                return
            node = node[part]
        start = _number(node)
        if start is None:
            self.fail(here, f"{entry.hierarchy} is not a number in the hierarchy file (it is {node!r})")
            return
        full = f"{HIERARCHY}.{entry.hierarchy}"
        bounds = self._bounds(i, entry, start, full)
        if bounds is not None:
            self._keep(i, Parameter(full, None, path, start, *bounds, "hierarchy", None, self.doc.location(("parameters", i))))

    def _keep(self, i: int, parameter: Parameter) -> None:
        self.parameters.append(parameter)
        self.entry_of.append(i)

    def duplicates(self) -> None:
        seen: dict[str, int] = {}
        for parameter, i in zip(self.parameters, self.entry_of):
            if parameter.name in seen and seen[parameter.name] != i:
                self.fail(("parameters", i), f"{parameter.name} is already tuned by parameters item {seen[parameter.name] + 1}")
            seen.setdefault(parameter.name, i)

    def declared_chains(self, space: ParameterSpace) -> list[Constraint]:
        index = {name: k for k, name in enumerate(space.names)}
        out = []
        for c, chain in enumerate(self.tune.constraints.increasing):
            for j, name in enumerate(chain):
                if name not in index:
                    self.fail(("constraints", "increasing", c, j), f"'{name}' is not a tuned parameter"
                              f"{did_you_mean(name, index)}; tuned: {', '.join(space.names)}")
            for a, b in zip(chain, chain[1:]):
                if a in index and b in index:
                    out.append(Constraint(Affine(index[a]), Affine(index[b]), 0.0, f"declared: {a} ≤ {b}"))
                    if space.start[index[a]] > space.start[index[b]]:
                        self.fail(("constraints", "increasing", c), f"{a} ({space.start[index[a]]:g}) starts above "
                                                                   f"{b} ({space.start[index[b]]:g})")
        return out


