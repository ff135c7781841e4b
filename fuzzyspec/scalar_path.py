"""The scalar fast path: one point in plain floats, compiled once per rule file.

Per call there is no numpy work: memberships come from per-input interval readers
(or per-term closures), and only the rules that can fire are touched. Each term slot
carries a bitmask of the rules that use it, so the rules whose every clause has a
non-zero membership are one AND of small integers per input; in the paper's tables
that is a handful of rules out of dozens or hundreds.

The arithmetic is the batch path's, operation for operation and in the same order
(the batch path adds exact zeros for the rules skipped here, which changes no bit),
so for the straight-sided terms both give the same bits; the reference evaluator in
:mod:`fuzzyspec.inference` agrees to rounding.
"""

from __future__ import annotations

from operator import mul
from typing import TYPE_CHECKING, Callable, Mapping

from .errors import EvaluationError
from .finite import NotFinite
from .membership_kernels import input_reader, scalar_kernel, wrapped_scalar_kernel
from .norms import S_NORMS, T_NORMS, hedged
from .rule_tables import RuleTables

if TYPE_CHECKING:  # pragma: no cover
    from .inference import FuzzySystem


def circular_infinity(source: str, name: str, value: float) -> str:
    from .inference import circular_infinity as message  # (inference imports this module)

    return message(source, name, value)

SPARSE_FROM_RULES = 32

# (position of the value, range min, range max, period or None, all degrees, the one
#  term's kernel when there is one, rules free of this input, rules of each term)
Reader = tuple[int, float, float, "float | None", Callable[[float], list[float]], "Callable[[float], float] | None",
               int, tuple[int, ...]]


class ScalarPath:
    def __init__(self, fis: "FuzzySystem", tables: RuleTables):
        self.fis = fis
        self.tables = tables
        self.expected = fis.input_names + fis.signal_names
        self.clip_error = fis.spec.on_out_of_range == "error"
        self.extrapolate = fis.spec.on_out_of_range == "extrapolate"
        self.derive = _derived_function(tables.derived, fis.spec.and_operator, fis.spec.operators.or_)
        self.readers = [self._reader(p, i) for p, i in enumerate(fis._inputs)]
        self.all_rules = (1 << len(tables.rule_slots)) - 1
        # Finding the rules that can fire costs ~0.1 µs per term; it pays off from a few
        # dozen rules on (measured on the paper's files).
        self.sparse = len(tables.rule_slots) > SPARSE_FROM_RULES
        self.every_rule = list(range(len(tables.rule_slots)))
        self.padded = [tuple(row) for row in tables.padded.tolist()]
        self.strengths = _strength_function(self.padded, fis.spec.and_operator,
                                            None if tables.unweighted else list(tables.weights))
        self.outputs = [fis.output_plan(name) for name in fis.output_names]
        self.needs_env = any(plan.expressions for plan in self.outputs)
        # Every input a single term on a plain range (the microphone ring's shape): the
        # memberships are two list comprehensions instead of a loop over the inputs.
        if not self.sparse and all(r[5] is not None and r[3] is None for r in self.readers):
            self._bounds = [(r[1], r[2]) for r in self.readers]
            self._kernels = [r[5] for r in self.readers]
            self._memberships = self._single_term_memberships  # type: ignore[method-assign]

    def _reader(self, position: int, i) -> Reader:
        spec = i.spec
        period = spec.circular.period if spec.circular else None
        copies = list(i.copies) if period is not None else [(False, False)] * len(i.terms)
        read = input_reader(list(i.terms), period, copies)
        single = None
        if read is None:
            kernels = [scalar_kernel(t) for t in i.terms]
            if period is not None:
                kernels = [wrapped_scalar_kernel(k, period, c) for k, c in zip(kernels, copies)]
            if len(kernels) == 1:
                single = kernels[0]
            read = lambda v: [k(v) for k in kernels]  # noqa: E731
        offset = self.tables.term_offsets[position]
        masks = self.tables.slot_rules[offset:offset + len(i.terms)]
        return (self.expected.index(i.name), spec.range.min, spec.range.max, period, read, single,
                self.tables.free_rules[position], masks)

    # -- evaluate ----------------------------------------------------------------------
    def __call__(self, values: Mapping[str, float]) -> dict[str, float]:
        xs = self._read(values)
        try:
            return self._evaluate(xs)
        except NotFinite as exc:
            raise self.fis._not_finite(exc, dict(zip(self.expected, xs))) from None

    def _evaluate(self, xs: list[float]) -> dict[str, float]:
        m, fired = self._memberships(xs)
        rules = _bits(fired) if self.sparse else self.every_rule
        strengths = self.strengths(m, rules)
        env = dict(zip(self.expected, xs)) if self.needs_env else None
        fis = self.fis
        out = {}
        for plan in self.outputs:
            if plan.rule_mask == self.all_rules:
                value = plan.point(rules, strengths, env)
            else:
                mine = [n for n, k in enumerate(rules) if plan.rule_mask >> k & 1]
                value = plan.point([rules[n] for n in mine], [strengths[n] for n in mine], env)
            if value == value:  # fired (not NaN)
                fis._held[plan.name] = value
            else:
                value = fis._point_no_rule_fired(plan.name, env or dict(zip(self.expected, xs)))
            out[plan.name] = value
        return out

    def _read(self, values: Mapping[str, float]) -> list[float]:
        if len(values) != len(self.expected):
            self.fis._check_names(values)  # raises, naming the unknown or missing key
        try:
            xs = [float(values[k]) for k in self.expected]
        except KeyError:
            self.fis._check_names(values)
            raise
        except (TypeError, ValueError) as exc:
            raise EvaluationError(f"{self.fis.source}: inputs must be numbers ({exc})") from None
        total = sum(xs)
        if total != total:  # a NaN somewhere (or +inf and -inf together)
            for name, v in zip(self.expected, xs):
                if v != v:
                    raise EvaluationError(f"{self.fis.source}: {name} is NaN")
        return xs

    def _memberships(self, xs: list[float]) -> tuple[list[float], int]:
        """The flat membership vector and the bitmask of rules that can fire."""
        m: list[float] = []
        fired = self.all_rules
        sparse = self.sparse
        for position, lo, hi, period, read, single, free, masks in self.readers:
            v = xs[position]
            if period is not None:
                if v - v != 0.0:
                    raise EvaluationError(circular_infinity(self.fis.source, self.expected[position], v))
                v = wrap_input(v, lo, period)
                xs[position] = v
            elif (v < lo or v > hi) and not self.extrapolate:
                v = self._clipped(position, v, lo, hi)
                xs[position] = v
            if single is not None:  # one term: no list to build
                mu = single(v)
                m.append(mu)
                if sparse:
                    fired &= free | masks[0] if mu > 0.0 else free
                continue
            degrees = read(v)
            if sparse:
                possible = free
                for mu, mask in zip(degrees, masks):
                    if mu > 0.0:
                        possible |= mask
                fired &= possible
            m.extend(degrees)
        m.append(1.0)
        if self.derive is not None:
            self.derive(m)
        return m, fired

    def _single_term_memberships(self, xs: list[float]) -> tuple[list[float], int]:
        n = len(self._bounds)
        used = xs[:n] if self.extrapolate else [lo if v < lo else (hi if v > hi else v) for v, (lo, hi) in zip(xs, self._bounds)]
        if used != xs[:n]:
            for position, (v, (lo, hi)) in enumerate(zip(xs, self._bounds)):
                if v < lo or v > hi:
                    self._clipped(position, v, lo, hi)  # raises if the file says error
            xs[:n] = used
        m = [kernel(v) for kernel, v in zip(self._kernels, used)]
        m.append(1.0)
        if self.derive is not None:
            self.derive(m)
        return m, self.all_rules

    def _clipped(self, position: int, v: float, lo: float, hi: float) -> float:
        if self.clip_error:
            name = self.expected[position]
            raise EvaluationError(f"{self.fis.source}: {name} = {v:g} is outside its range [{lo:g}, {hi:g}]")
        return lo if v < lo else hi


def wrap_input(v: float, lo: float, period: float) -> float:
    """A circular input read into [lo, lo + period): itself when already there (the
    remainder would round lo + (v − lo) a unit in the last place off, and just below the
    top of the range onto the bottom), else (v − lo) mod period + lo. The C is the same."""
    return v if lo <= v < lo + period else (v - lo) % period + lo


def _bits(mask: int) -> list[int]:
    """Positions of the set bits, ascending."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def _derived_function(derived, and_name: str, or_name: str) -> Callable[[list[float]], None] | None:
    """``m -> None`` appending every derived slot to ``m``, in order (None when there are none)."""
    if not derived:
        return None
    steps: list[Callable[[list[float]], float]] = []
    for kind, hedges, slots in derived:
        if kind == "hedge":
            steps.append(_hedge_step(hedged(hedges), slots[0]))  # type: ignore[arg-type]
        else:
            steps.append(_fold_step((T_NORMS[and_name] if kind == "and" else S_NORMS[or_name]), slots))

    def derive(m: list[float]) -> None:
        for step in steps:
            m.append(step(m))

    return derive


def _hedge_step(hedge: Callable[[float], float], slot: int) -> Callable[[list[float]], float]:
    return lambda m: hedge(m[slot])


def _fold_step(norm: Callable[[float, float], float], slots: tuple[int, ...]) -> Callable[[list[float]], float]:
    first, rest = slots[0], slots[1:]

    def fold(m: list[float]) -> float:
        degree = m[first]
        for s in rest:
            degree = norm(degree, m[s])
        return degree

    return fold


def _and(m: list[float], slots: tuple[int, ...], norm: Callable[[float, float], float]) -> float:
    w = m[slots[0]]
    for s in slots[1:]:
        w = norm(w, m[s])
    return w


# Strengths of the listed rules from rows padded with the 1.0 slot (exact for product and min).
_PADDED_AND: dict[tuple[int, bool], Callable[[list[float], list], list[float]]] = {
    (1, False): lambda m, rows: [m[a] for (a,) in rows],
    (2, False): lambda m, rows: [m[a] * m[b] for a, b in rows],
    (3, False): lambda m, rows: [m[a] * m[b] * m[c] for a, b, c in rows],
    (4, False): lambda m, rows: [m[a] * m[b] * m[c] * m[d] for a, b, c, d in rows],
    (1, True): lambda m, rows: [m[a] for (a,) in rows],
    (2, True): lambda m, rows: [min(m[a], m[b]) for a, b in rows],
    (3, True): lambda m, rows: [min(m[a], m[b], m[c]) for a, b, c in rows],
    (4, True): lambda m, rows: [min(m[a], m[b], m[c], m[d]) for a, b, c, d in rows],
}


def _strength_function(padded: list[tuple[int, ...]], and_name: str,
                       weights: list[float] | None) -> Callable[[list[float], list[int]], list[float]]:
    width = len(padded[0]) if padded else 1
    use_min = and_name == "min"
    kernel = _PADDED_AND.get((width, use_min)) if and_name in ("min", "product") else None
    pick = padded.__getitem__
    n = len(padded)
    if kernel is None:
        norm = T_NORMS[and_name]
        strengths = lambda m, rules: [_and(m, padded[k], norm) for k in rules]  # noqa: E731
    else:  # every rule in play (the dense case) needs no gathering of rows
        strengths = lambda m, rules: kernel(m, padded if len(rules) == n else map(pick, rules))  # noqa: E731
    if weights is None:
        return strengths
    weight = weights.__getitem__
    return lambda m, rules: list(map(mul, strengths(m, rules), map(weight, rules)))
