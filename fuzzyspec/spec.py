"""The rule-file schema (``schema_version: 1``) as pydantic models.

This module says what a rule file may contain and checks each part on its own
(types, parameter order, ranges). Checks that need the whole file — a rule naming an
unknown term, a table whose cells do not match its columns — are in
:mod:`fuzzyspec.loader`, which also turns the file into rules. The language is
described for users in ``docs/rule-files.md``.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from .limits import MAX_TERMS
from .term_catalog import AnyTerm
from .validation import HEDGED_LABEL, IDENTIFIER

DONT_CARE = "any"

Identifier = Annotated[str, Field(pattern=IDENTIFIER)]
# A label as written in an antecedent, with optional hedges before it ("not poor",
# "very good"; see fuzzyspec.norms for what each hedge computes).
LabelText = Annotated[str, Field(pattern=HEDGED_LABEL)]
# A clause of an antecedent: one label, a list of labels (their OR), or "any".
Labels = Union[LabelText, list[LabelText]]
# A whole antecedent in the text form ("service is poor or food is rancid").
ConditionText = Annotated[str, Field(min_length=1)]
# A consequent as written: a number, a constant, a signed constant or an expression
# (T-S), or the name of an output term (Mamdani).
Consequent = Union[float, str]


class Strict(BaseModel):
    """No unknown keys, no NaN or infinity anywhere, and no type guessed: a number written
    as a string ("5.0") or a boolean where a number goes is refused, never converted."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, populate_by_name=True, strict=True)


class Range(Strict):
    min: float
    max: float

    @model_validator(mode="after")
    def _ordered(self) -> "Range":
        if not self.min < self.max:
            raise ValueError(f"range needs min < max, got min={self.min}, max={self.max}")
        if not math.isfinite(self.max - self.min):
            raise ValueError(f"range [{self.min:g}, {self.max:g}] is wider than a double can hold (max − min overflows)")
        return self

    def clip(self, value: float) -> float:
        return min(max(value, self.min), self.max)


class Circular(Strict):
    """The variable wraps with this period (360 for degrees)."""

    period: float = Field(gt=0)

    @model_validator(mode="after")
    def _turn_is_finite(self) -> "Circular":
        if not math.isfinite(2.0 * math.pi / self.period):
            raise ValueError(f"period {self.period:g} is too small to turn into an angle (2π / period overflows)")
        return self


class ConstantSpec(Strict):
    value: float
    unit: str | None = None
    note: str | None = None


class NoRuleFired(Strict):
    """What an output is when no rule fires: ``default`` value, ``hold`` the last, ``error``."""

    action: Literal["default", "hold", "error"]
    value: float | None = None

    @model_validator(mode="after")
    def _value_where_needed(self) -> "NoRuleFired":
        if self.action == "default" and self.value is None:
            raise ValueError("action 'default' needs a 'value'")
        if self.action == "error" and self.value is not None:
            raise ValueError("action 'error' takes no 'value'")
        return self

    @property
    def fallback(self) -> float:
        """The value used by ``default``, and by ``hold`` before anything is held."""
        return 0.0 if self.value is None else self.value


class Operators(Strict):
    """Fuzzy operators; ``None`` means the usual choice for the file's type."""

    # The formulas are in fuzzyspec.norms.
    and_: Literal["product", "min", "bounded_difference", "drastic", "einstein", "hamacher", "nilpotent_min"] | None = Field(
        default=None, alias="and")
    or_: Literal["max", "probor", "bounded_sum", "drastic", "einstein", "hamacher", "nilpotent_max"] = Field(
        default="max", alias="or")
    implication: Literal["min", "product"] = "min"
    # sum is bounded: min(1, Σ) (fuzzylite's BoundedSum); probor folds a + b − ab.
    aggregation: Literal["max", "sum", "probor"] = "max"


TAKAGI_SUGENO_METHODS = ("weighted_average", "weighted_sum")


class Defuzzifier(Strict):
    # weighted_average (Σ w·z / Σ w, the default) and weighted_sum (Σ w·z) are for
    # takagi_sugeno outputs; the others for Mamdani outputs.
    method: Literal["centroid", "bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum",
                    "weighted_average", "weighted_sum"] = "centroid"
    resolution: int = Field(default=1001, ge=3, le=1_000_001)
    # centroid only: integrate the piecewise-linear aggregated set in closed form instead
    # of on `resolution` points (which then only sample the set for plots and explain).
    exact: bool = False

    @model_validator(mode="after")
    def _exact_is_a_centroid(self) -> "Defuzzifier":
        if self.exact and self.method != "centroid":
            raise ValueError(f"'exact: true' is only available for method 'centroid', not '{self.method}'")
        return self


class InputSpec(Strict):
    description: str | None = None
    unit: str | None = None
    range: Range
    circular: Circular | None = None
    terms: dict[Identifier, AnyTerm] = Field(min_length=1, max_length=MAX_TERMS)

    @model_validator(mode="after")
    def _period_matches_range(self) -> "InputSpec":
        if self.circular and not math.isclose(self.range.max - self.range.min, self.circular.period):
            raise ValueError(
                f"a circular input's range must span one period: max − min = "
                f"{self.range.max - self.range.min:g}, period = {self.circular.period:g}"
            )
        return self

    @field_validator("terms")
    @classmethod
    def _no_reserved(cls, terms: dict[str, Any]) -> dict[str, Any]:
        if DONT_CARE in terms:
            raise ValueError(f"'{DONT_CARE}' is reserved for don't-care and cannot name a term")
        return terms


class SignalSpec(Strict):
    description: str | None = None
    unit: str | None = None


class OutputSpec(Strict):
    description: str | None = None
    unit: str | None = None
    range: Range | None = None
    circular: Circular | None = None
    on_no_rule_fired: NoRuleFired | None = None
    terms: dict[Identifier, AnyTerm] | None = Field(default=None, max_length=MAX_TERMS)
    defuzzifier: Defuzzifier | None = None


class RuleSpec(Strict):
    name: str | None = None
    if_: Union[dict[Identifier, Labels], ConditionText] = Field(alias="if")
    then: dict[Identifier, Consequent] = Field(min_length=1)
    weight: float = Field(default=1.0, ge=0.0, le=1.0)
    note: str | None = None


class TableColumns(Strict):
    input: Identifier
    terms: list[Identifier] = Field(min_length=1)


class TableRow(Strict):
    when: dict[Identifier, Labels] = Field(default_factory=dict)
    cells: dict[Identifier, Consequent] = Field(min_length=1)
    note: str | None = None


class TableSpec(Strict):
    name: str
    output: Identifier
    given: dict[Identifier, Labels] = Field(default_factory=dict)
    columns: TableColumns
    rows: list[TableRow] = Field(min_length=1)
    weight: float = Field(default=1.0, ge=0.0, le=1.0)
    note: str | None = None


class SurfaceSpec(Strict):
    """A control surface worth plotting: ``output`` over ``x`` × ``y``, others held fixed."""

    name: str | None = None
    output: Identifier
    x: Identifier
    y: Identifier
    fixed: dict[Identifier, float] = Field(default_factory=dict)
    note: str | None = None


class RuleFile(Strict):
    schema_version: Literal[1]
    name: Annotated[str, Field(pattern=IDENTIFIER)]
    description: str = ""
    type: Literal["takagi_sugeno", "mamdani"]
    operators: Operators = Operators()
    on_no_rule_fired: NoRuleFired = NoRuleFired(action="error")
    # extrapolate: read the terms outside the range as they are (fuzzylite's lock-range: false).
    on_out_of_range: Literal["clip", "error", "extrapolate"] = "clip"
    constants: dict[Identifier, ConstantSpec] = Field(default_factory=dict)
    inputs: dict[Identifier, InputSpec] = Field(min_length=1)
    signals: dict[Identifier, SignalSpec] = Field(default_factory=dict)
    outputs: dict[Identifier, OutputSpec] = Field(min_length=1)
    rules: list[RuleSpec] = Field(default_factory=list)
    tables: list[TableSpec] = Field(default_factory=list)
    surfaces: list[SurfaceSpec] = Field(default_factory=list)

    @field_validator("constants", mode="before")
    @classmethod
    def _bare_numbers(cls, constants: Any) -> Any:
        """``L1: 2.0`` is short for ``L1: {value: 2.0}``."""
        if isinstance(constants, dict):
            return {k: ({"value": v} if isinstance(v, (int, float)) and not isinstance(v, bool) else v) for k, v in constants.items()}
        return constants

    @property
    def and_operator(self) -> str:
        return self.operators.and_ or ("product" if self.type == "takagi_sugeno" else "min")

    def no_rule_fired(self, output: str) -> NoRuleFired:
        return self.outputs[output].on_no_rule_fired or self.on_no_rule_fired


class ConstantsOnly(BaseModel):
    """The constants block alone, validated first so terms may refer to constants."""

    model_config = ConfigDict(extra="ignore", allow_inf_nan=False, strict=True)
    constants: dict[Identifier, ConstantSpec] = Field(default_factory=dict)

    _bare_numbers = field_validator("constants", mode="before")(RuleFile._bare_numbers.__func__)  # type: ignore[attr-defined]
