"""The tune file (``schema_version: 1``): what to tune, on what, toward what, with what.

Two kinds, told apart by their first key:

* ``hierarchy:`` — closed loop: the hierarchy to start from, its constants and
  breakpoints with bounds, a training suite and a held-out validation suite of worlds,
  an objective over the run metrics, and the optimiser;
* ``rule_file:`` with ``data:`` — supervised: one rule file fitted to a table of inputs
  and wanted outputs (least squares on Takagi–Sugeno levels, the optimiser for
  breakpoints).

Validated like every other file: unknown keys refused with a "did you mean", numbers
never read from strings, a reversed bound or an unknown metric reported with
``file:line:col``. What needs the rule files themselves (does the constant exist, is the
start inside the bounds) is checked in :mod:`.parameters` against the loaded files,
with the tune file's line too. Described for users in docs/tune.md.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from fuzzyspec.errors import SpecError, did_you_mean
from fuzzyspec.source import Document, read_document
from fuzzyspec.validation import validate

from ..generate import FAMILIES

Name = Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")]
Positive = Annotated[float, Field(gt=0)]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


# -- parameters --------------------------------------------------------------------------------
class ParameterEntry(Strict):
    """One tuned value, or every constant of one file.

    Exactly one of ``constant`` (a named constant), ``term`` (a breakpoint written as a
    number: ``VARIABLE.TERM.PARAMETER``), ``constants: all`` (every constant of ``file``)
    or ``hierarchy`` (a number of the hierarchy file, ``switching.avoid_threshold``).
    Bounds: ``min`` and ``max``, or ``relative`` (± that fraction of the start value).
    """

    file: Name | None = None          # the role (closed loop); omitted for a supervised tune
    constant: Name | None = None
    term: str | None = Field(default=None, pattern=r"^[A-Za-z_][A-Za-z0-9_]*\.[A-Za-z_][A-Za-z0-9_]*\.[A-Za-z_]+$")
    constants: Literal["all"] | None = None
    hierarchy: str | None = Field(default=None, pattern=r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)+$")
    min: float | None = None
    max: float | None = None
    relative: float | None = Field(default=None, gt=0, lt=1)
    exclude: list[Name] = Field(default_factory=list)   # with constants: all
    note: str | None = None

    @field_validator("max")
    @classmethod
    def _above_min(cls, high: float | None, info: ValidationInfo) -> float | None:
        low = info.data.get("min")
        if high is not None and low is not None and not low < high:
            raise ValueError(f"reversed or empty bounds: max {high:g} must be above min {low:g}")
        return high

    @model_validator(mode="after")
    def _one_kind_and_bounds(self) -> "ParameterEntry":
        kinds = [k for k in ("constant", "term", "constants", "hierarchy") if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError("give exactly one of constant, term, constants: all, hierarchy"
                             + (f" (got {', '.join(kinds)})" if kinds else ""))
        if self.hierarchy is not None and self.file is not None:
            raise ValueError("a hierarchy value belongs to no rule file: leave out 'file'")
        absolute = self.min is not None or self.max is not None
        if absolute and self.relative is not None:
            raise ValueError("give either min and max, or relative, not both")
        if absolute and (self.min is None or self.max is None):
            raise ValueError("give both min and max")
        if not absolute and self.relative is None:
            raise ValueError("give bounds: min and max, or relative (a fraction of the start value)")
        if self.constants == "all" and absolute:
            raise ValueError("constants: all takes relative bounds (each constant's own start ± a fraction)")
        if self.exclude and self.constants is None:
            raise ValueError("'exclude' goes with constants: all")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in ("constant", "term", "constants", "hierarchy") if getattr(self, k) is not None)


class Constraints(Strict):
    """Orderings kept while tuning (breakpoints inside one term are always kept ordered)."""

    # The terms of one input keep the order of their tops (peaks) they start in.
    keep_term_order: bool = True
    # Chains of parameter names, each ≤ the next (e.g. a ladder of levels).
    increasing: list[list[str]] = Field(default_factory=list)
    # Weight of the (normalised) squared distance a repair moved a candidate, added to
    # its objective so the optimiser learns where the feasible region is.
    repair_penalty: float = Field(default=1.0, ge=0)

    @field_validator("increasing")
    @classmethod
    def _chains(cls, chains: list[list[str]]) -> list[list[str]]:
        for chain in chains:
            if len(chain) < 2:
                raise ValueError("an increasing chain needs at least two parameters")
        return chains


# -- suites ------------------------------------------------------------------------------------
class GeneratedSpec(Strict):
    family: str
    seed: int = Field(ge=0)
    n: int = Field(ge=1, le=10_000)
    first: int = Field(default=0, ge=0)   # world indices first … first + n − 1

    @field_validator("family")
    @classmethod
    def _family(cls, family: str) -> str:
        if family not in FAMILIES:
            raise ValueError(f"unknown family '{family}'{did_you_mean(family, FAMILIES)}; families: {', '.join(FAMILIES)}")
        return family


class SuiteSpec(Strict):
    generated: list[GeneratedSpec] = Field(default_factory=list)
    scenarios: list[Annotated[str, Field(min_length=1)]] = Field(default_factory=list)  # files or builtin:NAME

    @model_validator(mode="after")
    def _not_empty(self) -> "SuiteSpec":
        if not self.generated and not self.scenarios:
            raise ValueError("a suite needs generated worlds or scenario files")
        return self


# -- objective ---------------------------------------------------------------------------------
HARD_METRICS = ("collision", "equipment_contact", "obstacle_contact")
# metric → its options (with defaults); each is in [0, 1] per world (docs/tune.md).
SOFT_METRICS: dict[str, dict[str, float]] = {
    "not_arrived": {},
    "not_clean": {},
    "final_distance": {"cap_m": 1.0},
    "time": {},
    "equipment_clearance": {"margin_m": 0.10},
    "obstacle_clearance": {"margin_m": 0.10},
    "mode_switches": {"cap": 20.0},
    "waiting": {},
}


class TermSpec(Strict):
    metric: str
    weight: Positive = 1.0
    cap_m: Positive | None = None
    margin_m: Positive | None = None
    cap: Positive | None = None

    @model_validator(mode="after")
    def _known(self) -> "TermSpec":
        if self.metric in HARD_METRICS:
            raise ValueError(f"'{self.metric}' is counted under objective.collisions (lexicographically first), "
                             "not weighed against the other terms")
        if self.metric not in SOFT_METRICS:
            known = list(SOFT_METRICS)
            raise ValueError(f"unknown metric '{self.metric}'{did_you_mean(self.metric, known + list(HARD_METRICS))}; "
                             f"metrics: {', '.join(known)}")
        allowed = SOFT_METRICS[self.metric]
        for option in ("cap_m", "margin_m", "cap"):
            if getattr(self, option) is not None and option not in allowed:
                raise ValueError(f"metric '{self.metric}' takes no '{option}'"
                                 + (f" (it takes {', '.join(allowed)})" if allowed else ""))
        return self

    def option(self, name: str) -> float:
        value = getattr(self, name)
        return SOFT_METRICS[self.metric][name] if value is None else value


class ObjectiveSpec(Strict):
    # Contact kinds counted over the suite and weighted; lexicographically before every
    # term below: no gain in distance or time can buy one (docs/tune.md).
    collisions: dict[str, Positive] = Field(default_factory=lambda: {"collision": 1.0})
    terms: list[TermSpec] = Field(min_length=1)

    @field_validator("collisions")
    @classmethod
    def _hard(cls, collisions: dict[str, float]) -> dict[str, float]:
        for name in collisions:
            if name not in HARD_METRICS:
                raise ValueError(f"unknown contact metric '{name}'{did_you_mean(name, HARD_METRICS)}; "
                                 f"collisions count {', '.join(HARD_METRICS)}")
        return collisions


# -- optimiser ---------------------------------------------------------------------------------
class OptimiserSpec(Strict):
    method: Literal["cma_es", "differential_evolution"] = "cma_es"
    generations: int = Field(ge=1, le=10_000)
    population: int = Field(ge=2, le=1_000)
    seed: int = Field(ge=0)
    # CMA-ES: the initial step, as a fraction of every parameter's range (x is scaled to [0, 1]).
    sigma: float = Field(default=0.2, gt=0, le=1)


class TuneFile(Strict):
    schema_version: Literal[1]
    name: Name
    description: str = ""
    hierarchy: str | None = None       # closed loop: the hierarchy to start from
    rule_file: str | None = None       # supervised: the one rule file ...
    data: str | None = None            # ... and its table (CSV) of inputs and wanted outputs
    parameters: list[ParameterEntry] = Field(min_length=1)
    constraints: Constraints = Constraints()
    train: SuiteSpec | None = None
    validation: SuiteSpec | None = None
    objective: ObjectiveSpec | None = None
    optimiser: OptimiserSpec | None = None   # a supervised tune of levels alone needs none

    @model_validator(mode="after")
    def _kind(self) -> "TuneFile":
        if (self.hierarchy is None) == (self.rule_file is None):
            raise ValueError("give either hierarchy (closed-loop tuning on worlds) or rule_file with data "
                             "(supervised tuning of one rule file)")
        if self.hierarchy is not None:
            missing = [k for k in ("train", "validation", "objective", "optimiser") if getattr(self, k) is None]
            if missing:
                raise ValueError(f"a closed-loop tune needs {', '.join(missing)}")
            if self.data is not None:
                raise ValueError("'data' goes with rule_file (supervised tuning), not with hierarchy")
        else:
            if self.data is None:
                raise ValueError("a supervised tune (rule_file) needs 'data': a CSV of inputs and wanted outputs")
            extra = [k for k in ("train", "validation", "objective") if getattr(self, k) is not None]
            if extra:
                raise ValueError(f"{', '.join(extra)} belong to a closed-loop tune (hierarchy), not to rule_file")
        return self

    @property
    def supervised(self) -> bool:
        return self.rule_file is not None


def named_file(doc: Document, key: str, base: Path, what: str) -> Path:
    """The file the tune file's ``key`` names (relative to ``base``, or ``builtin:NAME``); SpecError at its line."""
    from fuzzyspec import builtins

    try:
        path = builtins.resolve_reference(str(doc.data[key]), base)
    except builtins.BuiltinNotFound as exc:
        raise SpecError([doc.problem((key,), exc.problems[0].message)]) from None
    if not path.is_file():
        raise SpecError([doc.problem((key,), f"no such {what}: {path}")])
    return path


def read_tune_file(path: str | Path) -> tuple[TuneFile, Document]:
    """Read and validate a tune file; SpecError with ``file:line:col`` problems."""
    doc = read_document(path)
    return validate(doc, TuneFile), doc
