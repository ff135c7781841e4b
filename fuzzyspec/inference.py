"""The compiled evaluator of one rule file: zero-order Takagi–Sugeno or Mamdani.

Built once by :func:`fuzzyspec.load`; :meth:`FuzzySystem.evaluate` takes scalars
(returns floats) or numpy arrays of one shape (returns arrays). Two fast paths do the
work — :mod:`fuzzyspec.scalar_path` (plain floats) and :mod:`fuzzyspec.batch_path`
(numpy, chunked) — and give the same bits for the same point (gaussians aside: libm
and numpy round exp apart; circular means and powers use numpy's functions on both
paths). The straightforward
numpy evaluator kept here (:meth:`FuzzySystem.evaluate_reference`, also behind
:meth:`FuzzySystem.explain`) is the reference they are tested against.
"""

from __future__ import annotations

import math
from functools import reduce
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from .batch_path import BatchPath
from .defuzzifiers import DEFUZZIFIERS
from .errors import EvaluationError, did_you_mean
from .exact_centroid import ExactCentroid
from .finite import NotFinite, check_outputs, empty_set_problem, finite_consequents, rule_label
from .expressions import BoundExpression
from .output_plans import MamdaniPlan, TakagiSugenoPlan
from .rule_tables import build_rule_tables
from .norms import S_NORM_ARRAYS, T_NORM_ARRAYS, hedged_array
from .rules import Clause, Condition, Rule
from .scalar_path import ScalarPath, wrap_input  # noqa: F401 (wrap_input: the scalar twin of wrap_array)
from .spec import InputSpec, OutputSpec, RuleFile
from .terms import Term

# Mamdani batches are aggregated in chunks so that (samples × universe) stays small.
_MAMDANI_CHUNK_ELEMENTS = 2_000_000


@dataclass(frozen=True)
class _Input:
    name: str
    spec: InputSpec
    labels: tuple[str, ...]
    terms: tuple[Term, ...]
    copies: tuple[tuple[bool, bool], ...] = ()

    def memberships(self, x: np.ndarray) -> np.ndarray:
        """Shape ``(n_terms, *x.shape)``; circular inputs see their neighbours' periods."""
        if self.spec.circular is None:
            return np.stack([t.membership(x) for t in self.terms])
        period = self.spec.circular.period
        return np.stack([_wrapped_membership(t, x, period, c) for t, c in zip(self.terms, self.copies)])


def _wrap_copies(term: Term, spec: InputSpec) -> tuple[bool, bool]:
    """Which shifted copies of a term a circular input needs: (x + period, x − period).

    The parts of a term beyond one end of the range wrap round to the other end (a set
    centred on +180 covers −180); open-ended sides (shoulders) do not wrap.
    """
    lo, hi = term.support()
    open_left, open_right = term.open_ended
    return (not open_right and hi > spec.range.max, not open_left and lo < spec.range.min)


def _wrapped_membership(term: Term, x: np.ndarray, period: float, copies: tuple[bool, bool]) -> np.ndarray:
    mu = term.membership(x)
    if copies[0]:
        mu = np.maximum(mu, term.membership(x + period))
    if copies[1]:
        mu = np.maximum(mu, term.membership(x - period))
    return mu


def _wrapped_mu(term: Term, x: float, period: float, copies: tuple[bool, bool]) -> float:
    """Scalar twin of :func:`_wrapped_membership`."""
    mu = term.mu(x)
    if copies[0]:
        mu = max(mu, term.mu(x + period))
    if copies[1]:
        mu = max(mu, term.mu(x - period))
    return mu


@dataclass
class InputReading:
    """How one input was read: the raw value, the value used, and every term's degree."""

    raw: float
    used: float
    clipped: bool
    memberships: dict[str, float]


@dataclass
class RuleFiring:
    index: int
    text: str
    origin: str
    strength: float
    outputs: dict[str, float | str]


@dataclass
class OutputResult:
    value: float
    fired: bool
    universe: np.ndarray | None = None
    aggregated: np.ndarray | None = None
    term_activations: dict[str, float] = field(default_factory=dict)


@dataclass
class Explanation:
    """A rule viewer: what each input read as, how strongly each rule fired, the outputs."""

    system: str
    inputs: dict[str, InputReading]
    rules: list[RuleFiring]
    outputs: dict[str, OutputResult]

    def fired_rules(self, threshold: float = 0.0) -> list[RuleFiring]:
        return [r for r in self.rules if r.strength > threshold]

    def format(self, *, all_rules: bool = False) -> str:
        lines = [f"system {self.system}", "inputs:"]
        for name, reading in self.inputs.items():
            degrees = ", ".join(f"{label} {mu:.3f}" for label, mu in reading.memberships.items() if mu > 0) or "no term"
            note = f" (clipped from {reading.raw:g})" if reading.clipped else ""
            lines.append(f"  {name} = {reading.used:g}{note}: {degrees}")
        lines.append("rules:" if all_rules else "rules that fired:")
        shown = self.rules if all_rules else self.fired_rules()
        for r in shown:
            lines.append(f"  [{r.index + 1:>3}] {r.strength:.4f}  {r.text}   <- {r.origin}")
        if not shown:
            lines.append("  (none)")
        lines.append("outputs:")
        for name, out in self.outputs.items():
            lines.append(f"  {name} = {out.value:.6g}" + ("" if out.fired else "  (no rule fired)"))
        return "\n".join(lines)


class FuzzySystem:
    """A validated, compiled rule file."""

    def __init__(self, spec: RuleFile, rules: Sequence[Rule], *, constants: Mapping[str, float], source: str):
        self.spec = spec
        self.rules = tuple(rules)
        self.constants = dict(constants)
        self.source = source
        self.name = spec.name
        self.type = spec.type
        self.input_names = tuple(spec.inputs)
        self.signal_names = tuple(spec.signals)
        self.output_names = tuple(spec.outputs)
        self._inputs = tuple(
            _Input(name, s, tuple(s.terms), tuple(s.terms.values()), tuple(_wrap_copies(t, s) for t in s.terms.values()))
            for name, s in spec.inputs.items()
        )
        self._label_index = {i.name: {label: k for k, label in enumerate(i.labels)} for i in self._inputs}
        # Per rule: the items its condition AND-s (the form fuzzyspec.rule_tables reads).
        self._conditions = [self._condition_items(rule) for rule in self.rules]
        self._weights = np.array([rule.weight for rule in self.rules])
        self._weight_list = [rule.weight for rule in self.rules]
        self._rules_of = {o: [k for k, r in enumerate(self.rules) if o in r.consequents] for o in self.output_names}
        self._labels = [rule_label(r.origin, r.location) for r in self.rules]
        self._held: dict[str, float | None] = {o: None for o in self.output_names}
        self._universe = {o: self._grid(o) for o in self.output_names} if self.type == "mamdani" else {}
        self._mamdani_tables = {o: self._mamdani_table(o) for o in self._universe}
        self._exact = {o: self._exact_centroid(o) for o in self._universe}
        self._exact = {o: e for o, e in self._exact.items() if e is not None}
        self._compile_fast_paths()

    def _condition_items(self, rule: Rule) -> tuple[tuple, ...]:
        positions = {i.name: p for p, i in enumerate(self._inputs)}

        def clause_item(c: Clause) -> tuple:
            if not c.labels:
                return ("any",)
            atoms = tuple(("is", positions[c.input], self._label_index[c.input][label], c.hedges_of(k))
                          for k, label in enumerate(c.labels))
            return atoms[0] if len(atoms) == 1 else ("or", atoms)

        def node_item(node: Condition | Clause) -> tuple:
            if isinstance(node, Clause):
                return clause_item(node)
            return (node.op, tuple(node_item(part) for part in node.parts))

        if rule.condition is None:
            return tuple(clause_item(c) for c in rule.clauses)
        top = node_item(rule.condition)
        return top[1] if top[0] == "and" else (top,)

    def _compile_fast_paths(self) -> None:
        tables = build_rule_tables([len(i.terms) for i in self._inputs], self._conditions, self._weight_list)
        self._scalar_path = ScalarPath(self, tables)
        self._batch_path = BatchPath(self, tables)

    # The fast paths are closures: they are rebuilt after unpickling, not pickled.
    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state.pop("_scalar_path", None)
        state.pop("_batch_path", None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._compile_fast_paths()

    def __repr__(self) -> str:
        return f"FuzzySystem({self.name!r}, {self.type}, {len(self.rules)} rules, from {self.source})"

    # -- public API --------------------------------------------------------------
    def evaluate(self, values: Mapping[str, float | np.ndarray]) -> dict[str, float | np.ndarray]:
        """Crisp outputs for crisp inputs (and signals): floats for scalars, arrays for arrays."""
        if _plain_numbers(values) or all(isinstance(v, (float, int)) or np.ndim(v) == 0 for v in values.values()):
            return self._scalar_path(values)
        x, _ = self._read(values)
        try:
            with np.errstate(over="ignore", under="ignore"):  # a far tail overflows to the membership it tends to
                out = self._batch_path(x)
        except NotFinite as exc:
            raise self._not_finite(exc, x) from None
        return {o: self._no_rule_fired(o, v, ~np.isnan(v), x) for o, v in out.items()}

    def _not_finite(self, exc: NotFinite, x: Mapping[str, np.ndarray | float]) -> EvaluationError:
        """``exc`` as the user reads it: the file, what is not finite, and the point."""
        def at(v) -> float:
            a = np.asarray(v, dtype=float)
            return float(a if a.ndim == 0 else a.reshape(-1)[exc.column or 0])
        where = "" if exc.column is None or all(np.ndim(v) == 0 for v in x.values()) else f" at {np.unravel_index(exc.column, np.shape(next(iter(x.values()))))}"
        point = ", ".join(f"{k}={at(v):g}" for k, v in x.items())
        return EvaluationError(f"{self.source}: {exc.what}{where} ({point})")

    def evaluate_reference(self, values: Mapping[str, float | np.ndarray]) -> dict[str, float | np.ndarray]:
        """The same numbers as :meth:`evaluate` by the plain, rule-by-rule numpy route.

        Slow; kept as the yardstick for the fast paths (tests) and for :meth:`explain`.
        """
        x, scalar = self._read(values)
        try:
            with np.errstate(over="ignore", under="ignore"):
                strengths = self._strengths(x)
                out = {o: self._output(o, strengths, x)[0] for o in self.output_names}
        except NotFinite as exc:
            raise self._not_finite(exc, x) from None
        if scalar:
            return {o: float(v) for o, v in out.items()}
        return out

    def output_plan(self, name: str) -> TakagiSugenoPlan | MamdaniPlan:
        """What the fast paths need to compute output ``name`` from rule strengths."""
        rows = self._rules_of[name]
        spec = self.spec.outputs[name]
        if self.type == "takagi_sugeno":
            clip = (spec.range.min, spec.range.max) if spec.range is not None else None
            return TakagiSugenoPlan(name, rows, [self.rules[k].consequents[name] for k in rows], len(self.rules),  # type: ignore[misc]
                                    spec.circular.period if spec.circular else None, clip,
                                    weighted_sum=_ts_method(spec) == "weighted_sum", labels=self._labels)
        y, term_mu, term_of_rule = self._mamdani_tables[name]
        ops = self.spec.operators
        return MamdaniPlan(name, rows, term_of_rule, term_mu.shape[0], y, term_mu,
                           spec.defuzzifier.method if spec.defuzzifier else "centroid",
                           ops.implication, ops.aggregation, self._exact.get(name), labels=self._labels)

    def explain(self, values: Mapping[str, float]) -> Explanation:
        """Every rule's firing strength and every output's aggregated set, for one point."""
        x, scalar = self._read(values)
        if not scalar:
            raise EvaluationError("explain() takes one point (scalars), not arrays")
        with np.errstate(over="ignore", under="ignore"):
            strengths = self._strengths(x)
        readings = {}
        for i in self._inputs:
            raw = float(np.asarray(values[i.name], dtype=float))
            mu = i.memberships(x[i.name])
            readings[i.name] = InputReading(raw, float(x[i.name]), self._was_clipped(i, raw), dict(zip(i.labels, map(float, mu))))
        firings = []
        for k, rule in enumerate(self.rules):
            outputs = {
                o: (c if isinstance(c, str) else float(c(x))) for o, c in rule.consequents.items()
            }
            firings.append(RuleFiring(k, rule.text(), rule.origin, float(strengths[k]), outputs))
        results = {}
        for o in self.output_names:
            try:
                value, fired, aggregated, activations = self._output(o, strengths, x, detail=True)
            except NotFinite as exc:
                raise self._not_finite(exc, x) from None
            results[o] = OutputResult(float(value), bool(fired), self._universe.get(o), aggregated, activations)
        return Explanation(self.name, readings, firings, results)

    def reset(self) -> None:
        """Forget held outputs (the ``hold`` no-rule-fired choice)."""
        self._held = {o: None for o in self.output_names}

    def memberships(self, name: str, x: np.ndarray) -> dict[str, np.ndarray]:
        """Each term's membership over ``x`` for an input or a Mamdani output (for plots)."""
        x = np.asarray(x, dtype=float)
        for i in self._inputs:
            if i.name == name:
                if i.spec.circular is not None:  # the same wrap as evaluate()
                    x = wrap_array(x, i.spec.range.min, i.spec.circular.period)
                return dict(zip(i.labels, i.memberships(x)))
        spec = self.spec.outputs.get(name)
        if spec is not None and spec.terms:
            return {label: t.membership(x) for label, t in spec.terms.items()}
        raise KeyError(f"'{name}' is not an input or a Mamdani output of {self.name}")

    def input_spec(self, name: str) -> InputSpec:
        return self.spec.inputs[name]

    def output_spec(self, name: str) -> OutputSpec:
        return self.spec.outputs[name]

    # -- reading inputs ----------------------------------------------------------
    def _check_names(self, values: Mapping[str, object]) -> tuple[str, ...]:
        expected = self.input_names + self.signal_names
        unknown = [k for k in values if k not in expected]
        if unknown:
            raise EvaluationError(
                f"{self.source}: '{unknown[0]}' is not an input or signal of {self.name}{did_you_mean(unknown[0], expected)}; "
                f"expected {', '.join(expected)}"
            )
        missing = [k for k in expected if k not in values]
        if missing:
            raise EvaluationError(f"{self.source}: missing value for {', '.join(repr(m) for m in missing)}")
        return expected

    def _read(self, values: Mapping[str, float | np.ndarray]) -> tuple[dict[str, np.ndarray], bool]:
        expected = self._check_names(values)
        try:
            arrays = [np.asarray(values[k], dtype=float) for k in expected]
        except (TypeError, ValueError) as exc:
            raise EvaluationError(f"{self.source}: inputs must be numbers or numeric arrays ({exc})") from None
        scalar = all(a.ndim == 0 for a in arrays)
        try:
            arrays = np.broadcast_arrays(*arrays)
        except ValueError:
            shapes = ", ".join(f"{k} {a.shape}" for k, a in zip(expected, arrays))
            raise EvaluationError(f"{self.source}: inputs have different shapes: {shapes}") from None
        x = dict(zip(expected, arrays))
        for name, a in x.items():
            if np.isnan(a).any():
                raise EvaluationError(f"{self.source}: {name} is NaN" + ("" if scalar else f" at {_first(np.isnan(a))}"))
        for i in self._inputs:
            x[i.name] = self._in_range(i, x[i.name], scalar)
        return x, scalar

    def _in_range(self, i: _Input, a: np.ndarray, scalar: bool) -> np.ndarray:
        lo, hi = i.spec.range.min, i.spec.range.max
        if i.spec.circular is not None:
            infinite = np.isinf(a)
            if infinite.any():
                raise EvaluationError(circular_infinity(self.source, i.name, float(a if scalar else a[_first(infinite)]),
                                                        "" if scalar else f" at {_first(infinite)}"))
            return wrap_array(a, lo, i.spec.circular.period)
        if self.spec.on_out_of_range == "extrapolate":
            return a
        outside = (a < lo) | (a > hi)
        if outside.any() and self.spec.on_out_of_range == "error":
            where = "" if scalar else f" at {_first(outside)}"
            bad = float(a) if scalar else float(a[_first(outside)])
            raise EvaluationError(f"{self.source}: {i.name} = {bad:g}{where} is outside its range [{lo:g}, {hi:g}]")
        return np.minimum(np.maximum(a, lo), hi)  # np.clip, without its wrapper (a batch reads each input through here)

    def _was_clipped(self, i: _Input, raw: float) -> bool:
        return (i.spec.circular is None and self.spec.on_out_of_range != "extrapolate"
                and not (i.spec.range.min <= raw <= i.spec.range.max))

    # -- no rule fired, for one point (the scalar fast path calls this) ------------------
    def _point_no_rule_fired(self, name: str, x: dict[str, float]) -> float:
        policy = self.spec.no_rule_fired(name)
        if policy.action == "error":
            point = ", ".join(f"{k}={v:g}" for k, v in x.items())
            raise EvaluationError(f"{self.source}: no rule fired for output '{name}' ({point})")
        held = self._held[name]
        value = held if (policy.action == "hold" and held is not None) else policy.fallback
        self._held[name] = value
        return value

    # -- inference ---------------------------------------------------------------
    def _strengths(self, x: dict[str, np.ndarray]) -> np.ndarray:
        """Firing strength of every rule, weights applied: shape ``(n_rules, *shape)``."""
        shape = next(iter(x.values())).shape
        mu = [i.memberships(x[i.name]) for i in self._inputs]
        t_norm = T_NORM_ARRAYS[self.spec.and_operator]
        s_norm = S_NORM_ARRAYS[self.spec.operators.or_]

        def degree(item: tuple) -> np.ndarray:
            if item[0] == "any":
                return np.ones(shape)
            if item[0] == "is":
                _, position, term, hedges = item
                hedge = hedged_array(hedges)
                return mu[position][term] if hedge is None else hedge(mu[position][term])
            norm = t_norm if item[0] == "and" else s_norm
            return reduce(norm, [degree(part) for part in item[1]])

        strengths = np.empty((len(self.rules),) + shape)
        for k, items in enumerate(self._conditions):
            strengths[k] = reduce(t_norm, [degree(item) for item in items]) if items else np.ones(shape)
        return strengths * self._weights.reshape((-1,) + (1,) * len(shape))

    def _output(self, name: str, strengths: np.ndarray, x: dict[str, np.ndarray], detail: bool = False):
        rules = self._rules_of[name]
        if self.type == "takagi_sugeno":
            value, fired = self._takagi_sugeno(name, rules, strengths[rules], x)
            aggregated, activations = None, {}
        else:
            value, fired, aggregated, activations = self._mamdani(name, rules, strengths[rules], detail)
        value = self._no_rule_fired(name, value, fired, x)
        return (value, fired, aggregated, activations) if detail else (value, fired)

    def _takagi_sugeno(self, name: str, rules: list[int], w: np.ndarray, x: dict[str, np.ndarray]):
        shape = w.shape[1:]
        consequents = [self.rules[k].consequents[name] for k in rules]
        c = np.stack([np.broadcast_to(np.asarray(e(x), dtype=float), shape) for e in consequents])  # type: ignore[operator]
        flat_w, flat_c = w.reshape(len(rules), -1), c.reshape(len(rules), -1)
        rule_of = np.array(rules, dtype=np.intp)[:, None]
        c = finite_consequents(flat_c, flat_w, rule_of, self._labels, name).reshape(c.shape)
        total = w.sum(axis=0)
        fired = total > 0
        spec = self.spec.outputs[name]
        with np.errstate(invalid="ignore", divide="ignore"):
            if spec.circular is not None:
                turn = 2.0 * math.pi / spec.circular.period
                value = np.arctan2((w * np.sin(c * turn)).sum(axis=0), (w * np.cos(c * turn)).sum(axis=0)) / turn
            elif _ts_method(spec) == "weighted_sum":
                value = np.where(fired, (w * c).sum(axis=0), np.nan)
            else:
                value = (w * c).sum(axis=0) / total
        check_outputs(np.reshape(value, -1), np.reshape(total, -1), name, flat_w, rule_of, self._labels)
        if spec.range is not None:
            value = np.clip(value, spec.range.min, spec.range.max)
        return value, fired

    def _grid(self, name: str) -> np.ndarray:
        spec = self.spec.outputs[name]
        resolution = (spec.defuzzifier.resolution if spec.defuzzifier else 1001)
        return np.linspace(spec.range.min, spec.range.max, resolution)  # type: ignore[union-attr]

    def _mamdani_table(self, name: str) -> tuple[np.ndarray, np.ndarray, list[int]]:
        """The universe, each term sampled on it, and each rule's term index."""
        spec = self.spec.outputs[name]
        labels = list(spec.terms)  # type: ignore[arg-type]
        term_mu = np.stack([t.membership(self._universe[name]) for t in spec.terms.values()])  # type: ignore[union-attr]
        term_of_rule = [labels.index(self.rules[k].consequents[name]) for k in self._rules_of[name]]  # type: ignore[arg-type]
        return self._universe[name], term_mu, term_of_rule

    def _exact_centroid(self, name: str) -> ExactCentroid | None:
        spec = self.spec.outputs[name]
        if spec.defuzzifier is None or not spec.defuzzifier.exact:
            return None
        return ExactCentroid(spec.terms, spec.range.min, spec.range.max, self.spec.operators.implication)  # type: ignore[arg-type, union-attr]

    def _mamdani(self, name: str, rules: list[int], alpha: np.ndarray, detail: bool):
        spec = self.spec.outputs[name]
        y = self._universe[name]
        labels = list(spec.terms)  # type: ignore[arg-type]
        term_mu = np.stack([t.membership(y) for t in spec.terms.values()])  # type: ignore[union-attr]
        term_of_rule = np.array([labels.index(self.rules[k].consequents[name]) for k in rules])  # type: ignore[arg-type]
        shape = alpha.shape[1:]
        flat = alpha.reshape(len(rules), -1)
        method = DEFUZZIFIERS[(spec.defuzzifier.method if spec.defuzzifier else "centroid")]
        implication_min = self.spec.operators.implication == "min"
        aggregation = self.spec.operators.aggregation
        chunk = max(1, _MAMDANI_CHUNK_ELEMENTS // (y.size * max(len(rules), 1)))
        values = np.empty(flat.shape[1])
        last_set = None
        for start in range(0, flat.shape[1], chunk):
            a = flat[:, start:start + chunk]  # (rules, B)
            clipped = (
                np.minimum(a[:, :, None], term_mu[term_of_rule][:, None, :])
                if implication_min
                else a[:, :, None] * term_mu[term_of_rule][:, None, :]
            )  # (rules, B, N)
            if aggregation == "sum":
                aggregated = np.minimum(clipped.sum(axis=0), 1.0)
            elif aggregation == "probor":
                aggregated = 1.0 - np.prod(1.0 - clipped, axis=0)
            else:
                aggregated = clipped.max(axis=0)
            if name in self._exact:
                levels = np.stack([a[term_of_rule == t].max(axis=0) if (term_of_rule == t).any() else np.zeros(a.shape[1])
                                   for t in range(term_mu.shape[0])])
                values[start:start + chunk] = self._exact[name].batch(levels)
            else:
                values[start:start + chunk] = method(y, aggregated)
            last_set = aggregated
        if np.isnan(flat).any():
            check_outputs(np.full(flat.shape[1], np.nan), flat.sum(axis=0), name, flat, np.array(rules)[:, None], self._labels)
        empty = (flat.sum(axis=0) > 0) & np.isnan(values)
        if empty.any():  # rules fired, but their set is empty on the grid: not "no rule fired"
            raise empty_set_problem(name, int(np.nonzero(empty)[0][0]))
        values = values.reshape(shape)
        fired = (flat.sum(axis=0) > 0).reshape(shape)
        activations: dict[str, float] = {}
        if detail:
            for label in labels:
                mask = [r for r, t in enumerate(term_of_rule) if labels[t] == label]
                activations[label] = float(flat[mask, 0].max()) if mask else 0.0
            return values, fired, last_set[0], activations  # type: ignore[index]
        return values, fired, None, activations

    def _no_rule_fired(self, name: str, value: np.ndarray, fired: np.ndarray, x: dict[str, np.ndarray]) -> np.ndarray:
        if fired.all():
            if value.ndim == 0:
                self._held[name] = float(value)
            return value
        policy = self.spec.no_rule_fired(name)
        if policy.action == "error":
            where = "" if value.ndim == 0 else f" at {_first(~fired)}"
            point = ", ".join(f"{k}={float(v if v.ndim == 0 else v[_first(~fired)]):g}" for k, v in x.items())
            raise EvaluationError(f"{self.source}: no rule fired for output '{name}'{where} ({point})")
        held = self._held[name]
        fallback = held if (policy.action == "hold" and held is not None) else policy.fallback
        value = np.where(fired, value, fallback)
        if value.ndim == 0:
            self._held[name] = float(value)
        return value


def wrap_array(a: np.ndarray, lo: float, period: float) -> np.ndarray:
    """Array twin of :func:`fuzzyspec.scalar_path.wrap_input`."""
    inside = (a >= lo) & (a < lo + period)
    return a if inside.all() else np.where(inside, a, (a - lo) % period + lo)


def circular_infinity(source: str, name: str, value: float, where: str = "") -> str:
    return f"{source}: {name} = {value:g}{where}: a circular input needs a finite angle (infinity has no place on the circle)"


def _ts_method(spec: OutputSpec) -> str:
    return spec.defuzzifier.method if spec.defuzzifier is not None else "weighted_average"


def _plain_numbers(values: Mapping[str, object]) -> bool:
    """True when every value is a Python float or int — the common case, checked in C
    (the sum of such values is a float or an int; an array or a numpy scalar is not)."""
    try:
        return type(sum(values.values())) in (float, int)  # type: ignore[arg-type]
    except TypeError:
        return False


def _first(mask: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i[0]) for i in np.nonzero(mask))
