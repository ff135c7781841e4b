"""Defuzzifiers of a Mamdani output in C, chosen as the engine chooses its own.

* ``exact: true``, min implication: the inclusion–exclusion pieces of
  :mod:`fuzzyspec.exact_centroid`, one table row per piece (:class:`ExactPieces`).
* ``exact: true``, product implication: the sorted-kinks integral (:class:`ExactSorted`).
* the gridded centroid with min implication, max aggregation and straight-sided terms:
  the trapezoid sum over the grid *in closed form* (:class:`GridPieces`, below) — the
  numbers of :mod:`fuzzyspec.grid_centroid` without a pass over the grid and without
  its tables (a 1001-point grid would cost kilobytes of flash per subset of terms);
* everything else: a pass (two for bisector and the maxima) over the grid, computing
  the aggregated set point by point (:class:`GridLoop`), any defuzzifier, any shape.

Closed-form grid sums. On grid indices m..n (c points, midpoint y_m, step h) a straight
profile s·y + i sums to c·(s·y_m + i), and y·(s·y + i) to c·y_m·(s·y_m + i) + s·h²·c(c² − 1)/12
— centred sums, with no cancellation, so they hold in float too. Each piece of the
inclusion–exclusion (a subset S of terms, its straight lower envelope on a stretch of
grid points) contributes min(α_S, s·y + i): the line up to the index where it meets
α_S, the level after (or the reverse for a falling line). Grid points on a term's
corner (the range ends among them) are summed one by one, with their trapezoid weight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..exact_centroid import elementary_intervals, inclusion_exclusion_pieces
from ..terms import Term
from .c_text import Code
from .context import Context
from .errors import refuse
from .shapes import membership

# Closed-form grid sums stop paying (and the table grows) beyond this many pieces.
MAX_GRID_PIECES = 512
IMPLICATIONS = ("min", "product")
_AT_MAXIMUM = 1e-12  # as fuzzyspec.defuzzifiers


@dataclass
class Defuzzifier:
    ctx: Context
    output: str
    terms: list[Term]
    term_names: list[str]
    by_rule: bool

    @property
    def function(self) -> str:
        return f"{self.ctx.prefix}_defuzzify_{self.output}"

    @property
    def empty(self) -> str:
        """What the function returns when rules fired but the set is empty: -1 (an error,
        as the engine's) in double; 0 (no rule fired) in float, whose set can underflow
        to zero where the engine's double one is only tiny."""
        return "-1" if self.ctx.real == "double" else "0"

    @property
    def spec(self):
        return self.ctx.layout.fis.spec.outputs[self.output]

    @property
    def lo_hi(self) -> tuple[float, float]:
        return self.spec.range.min, self.spec.range.max

    @property
    def resolution(self) -> int:
        return self.spec.defuzzifier.resolution if self.spec.defuzzifier else 1001

    @property
    def description(self) -> str:  # pragma: no cover - every kind overrides
        raise NotImplementedError

    def emit(self) -> None:  # pragma: no cover
        raise NotImplementedError

    def _subset_levels(self, code: Code, subsets: list[tuple[int, ...]]) -> None:
        """lv[k] = the smallest level over subset k (the engine's order of min)."""
        h = self.ctx.helpers
        for k, s in enumerate(subsets):
            text = f"level[{s[0]}]"
            for t in s[1:]:
                text = f"{h('min2')}({text}, level[{t}])"
            labels = list(self.spec.terms)
            code(f"lv[{k}] = {text};  /* {' & '.join(labels[t] for t in s)} */")


def choose_defuzzifier(ctx: Context, output: str, terms: list[Term], term_names: list[str], by_rule: bool) -> Defuzzifier:
    spec = ctx.layout.fis.spec
    d = spec.outputs[output].defuzzifier
    method = d.method if d else "centroid"
    implication = spec.operators.implication
    if implication not in IMPLICATIONS:
        refuse(ctx.locate("operators", "implication"), f"codegen cannot emit implication '{implication}' yet")
    args = (ctx, output, terms, term_names, by_rule)
    if d is not None and d.exact:
        return ExactSorted(*args) if implication == "product" else ExactPieces(*args)
    if method == "centroid" and implication == "min" and not by_rule and all(t.breakpoints() for t in terms):
        grid = GridPieces(*args)
        if len(grid.pieces) <= MAX_GRID_PIECES:
            return grid
    if method not in GRID_METHODS:
        refuse(ctx.locate("outputs", output, "defuzzifier", "method"), f"codegen cannot emit defuzzifier '{method}' yet")
    return GridLoop(*args)


def _exact_pieces(terms: list[Term], lo: float, hi: float):
    pieces = inclusion_exclusion_pieces(elementary_intervals(terms, lo, hi))
    subsets = list(dict.fromkeys(p.subset for p in pieces))
    return pieces, subsets


class ExactPieces(Defuzzifier):
    description = "exact centroid (closed form, exact_centroid.py)"

    def emit(self) -> None:
        ctx, n = self.ctx, self.ctx.numbers
        lo, hi = self.lo_hi
        pieces, subsets = _exact_pieces(self.terms, lo, hi)
        r = ctx.real
        piece = ctx.helpers("exact_piece")
        body = Code(level=1)
        body(f"{r} lv[{len(subsets)}], area = {n.literal(0)}, moment = {n.literal(0)};")
        self._subset_levels(body, subsets)
        body("/* Each piece: sign * integral over [lo, hi] of min(level of its subset, slope*y + intercept);",
             " * arguments: level, sign, lo, hi, slope, intercept, the line at lo and at hi. */")
        for p in pieces:
            k = subsets.index(p.subset)
            args = [p.sign, p.lo, p.hi, p.slope, p.intercept, p.slope * p.lo + p.intercept, p.slope * p.hi + p.intercept]
            body(f"if (lv[{k}] > 0) {piece}(lv[{k}], {', '.join(n.literal(v) for v in args)}, &area, &moment);")
        body(f"if (!(area > 0)) return {self.empty};  /* rules fired (the caller checked), but the set is empty */", f"*value = (moment / {n.literal(6.0)}) / (area / {n.literal(2.0)});",
             "return 1;")
        self._function(body)

    def _function(self, body: Code) -> None:
        r = self.ctx.real
        self.ctx.functions.append("\n".join([f"static int {self.function}(const {r} *level, {r} *value)", "{"]
                                            + body.lines + ["}"]))


class ExactSorted(ExactPieces):
    description = "exact centroid (closed form, product implication: sorted kinks)"

    def emit(self) -> None:
        ctx, n = self.ctx, self.ctx.numbers
        lo, hi = self.lo_hi
        intervals = elementary_intervals(self.terms, lo, hi)
        k = max([len(iv.active) for iv in intervals] + [1])
        r = ctx.real
        table = f"{ctx.prefix}_{self.output}_intervals"
        code = Code()
        code(f"/* {self.output}: elementary intervals (every term is one line on each): lo, hi, number of",
             f" * active terms, then per active term its index, slope and intercept (padded to {k}). */")
        code.open(f"static const {r} {table}[{len(intervals)}][{3 + 3 * k}] =")
        for iv in intervals:
            cells = [iv.lo, iv.hi, len(iv.active)]
            for j in range(k):
                cells += ([iv.active[j], iv.slopes[j], iv.intercepts[j]] if j < len(iv.active) else [0, 0, 0])
            code("{ " + ", ".join(n.literal(v) for v in cells) + " },")
        ctx.data.append("\n".join(code.close(";").lines))
        most = 2 + k * (k - 1) // 2
        two = n.literal(2.0)
        body = Code(level=1)
        body(f"{r} la[{k}], ls[{k}], li[{k}], ys[{most}], fs[{most}];",
             f"{r} area = {n.literal(0)}, moment = {n.literal(0)}, d, y, v, best, h;", "int j, i, a, b, nl, ny;")
        body.open(f"for (j = 0; j < {len(intervals)}; j++)")
        body(f"const {r} *iv = {table}[j];", "nl = 0;")
        body.open("for (i = 0; i < (int)iv[2]; i++)")
        body("v = level[(int)iv[3 + 3 * i]];")
        body.open("if (v > 0)")
        body("la[nl] = v;", "ls[nl] = iv[4 + 3 * i];", "li[nl] = iv[5 + 3 * i];", "nl++;").close().close()
        body("if (!nl) continue;", "ys[0] = iv[0];", "ys[1] = iv[1];", "ny = 2;")
        body.open("for (a = 0; a < nl; a++)").open("for (b = a + 1; b < nl; b++)")
        body("d = la[a] * ls[a] - la[b] * ls[b];")
        body.open("if (d != 0)")
        body("y = (la[b] * li[b] - la[a] * li[a]) / d;", "if (iv[0] < y && y < iv[1]) ys[ny++] = y;")
        body.close().close().close()
        body("/* sort the kinks (insertion sort: a handful of values) */")
        body.open("for (i = 1; i < ny; i++)")
        body("y = ys[i];", "for (a = i - 1; a >= 0 && ys[a] > y; a--) ys[a + 1] = ys[a];", "ys[a + 1] = y;").close()
        body.open("for (i = 0; i < ny; i++)")
        body(f"best = {n.literal(0)};")
        body.open("for (a = 0; a < nl; a++)")
        body("v = la[a] * (ls[a] * ys[i] + li[a]);", "if (v > best) best = v;").close()
        body("fs[i] = best;").close()
        body.open("for (i = 0; i + 1 < ny; i++)")
        body("h = ys[i + 1] - ys[i];", "area += h * (fs[i] + fs[i + 1]);",
             f"moment += h * (fs[i] * ({two} * ys[i] + ys[i + 1]) + fs[i + 1] * (ys[i] + {two} * ys[i + 1]));")
        body.close().close()
        body(f"if (!(area > 0)) return {self.empty};  /* rules fired (the caller checked), but the set is empty */", f"*value = (moment / {n.literal(6.0)}) / (area / {two});", "return 1;")
        self._function(body)


def linspace(lo: float, hi: float, n: int) -> np.ndarray:
    """The engine's universe (np.linspace: k·step + lo, the last point exactly hi)."""
    return np.linspace(lo, hi, n)


class GridPieces(Defuzzifier):
    """The gridded centroid in closed form (see the module docstring)."""

    def __init__(self, *args):
        super().__init__(*args)
        lo, hi = self.lo_hi
        self.y = linspace(lo, hi, self.resolution)
        intervals = elementary_intervals(self.terms, lo, hi)
        cuts = sorted({iv.lo for iv in intervals} | {iv.hi for iv in intervals})
        self.corners = [k for c in cuts for k in [int(np.searchsorted(self.y, c, "left"))]
                        if k < self.y.size and self.y[k] == c]
        pieces = inclusion_exclusion_pieces(intervals)
        self.subsets = list(dict.fromkeys(p.subset for p in pieces))
        self.pieces = []
        for p in pieces:
            start = "right" if p.lo in cuts else "left"   # a corner is summed on its own
            first = int(np.searchsorted(self.y, p.lo, start))
            last = int(np.searchsorted(self.y, p.hi, "left")) - 1
            if first <= last:
                self.pieces.append((self.subsets.index(p.subset), p.sign, first, last, p.slope, p.intercept))

    @property
    def description(self) -> str:
        return f"centroid on {self.resolution} points (trapezoid rule, summed in closed form)"

    def emit(self) -> None:
        ctx, n = self.ctx, self.ctx.numbers
        r, h = ctx.real, ctx.helpers
        lo, hi = self.lo_hi
        step = (hi - lo) / (self.resolution - 1)
        corners = f"{ctx.prefix}_{self.output}_grid_corners"
        code = Code()
        code(f"/* {self.output}: grid points on a corner of a term: y, trapezoid weight, then each term's",
             " * membership there. */")
        code.open(f"static const {r} {corners}[{len(self.corners)}][{2 + len(self.terms)}] =")
        for k in self.corners:
            weight = 0.5 if k in (0, self.resolution - 1) else 1.0
            mus = [t.mu(float(self.y[k])) for t in self.terms]
            code("{ " + ", ".join(n.literal(v) for v in [self.y[k], weight] + mus) + " },")
        ctx.data.append("\n".join(code.close(";").lines))
        body = Code(level=1)
        body(f"{r} lv[{len(self.subsets)}], area = {n.literal(0)}, moment = {n.literal(0)}, f;", "int k, j;")
        self._subset_levels(body, self.subsets)
        body.open(f"for (k = 0; k < {len(self.corners)}; k++)")
        body(f"const {r} *c = {corners}[k];", f"f = {n.literal(0)};")
        body(f"for (j = 0; j < {len(self.terms)}; j++) f = {h('max2')}(f, {h('min2')}(level[j], c[2 + j]));")
        body("area += c[1] * f;", "moment += c[1] * f * c[0];").close()
        piece = h("grid_piece")
        body(f"/* Each piece: on grid points first..last (y = k * {step:.6g} + {lo:g}) the profile min over its",
             " * subset's terms is slope*y + intercept; arguments: level, sign, first, last, slope, intercept. */")
        for s_, sign, first, last, slope, intercept in self.pieces:
            args = f"{n.literal(sign)}, {first}, {last}, {n.literal(slope)}, {n.literal(intercept)}"
            body(f"if (lv[{s_}] > 0) {piece}(lv[{s_}], {args}, {n.literal(lo)}, {n.literal(step)}, &area, &moment);")
        body(f"if (!(area > 0)) return {self.empty};  /* rules fired (the caller checked), but the set is empty */", "*value = moment / area;", "return 1;")
        self.ctx.functions.append("\n".join([f"static int {self.function}(const {r} *level, {r} *value)", "{"]
                                            + body.lines + ["}"]))


# -- a pass over the grid ------------------------------------------------------------------------
GRID_METHODS = ("centroid", "bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum")


class GridLoop(Defuzzifier):
    @property
    def description(self) -> str:
        method = self.spec.defuzzifier.method if self.spec.defuzzifier else "centroid"
        return f"{method.replace('_', ' ')} on {self.resolution} points"

    def emit(self) -> None:
        self._set_function()
        method = self.spec.defuzzifier.method if self.spec.defuzzifier else "centroid"
        body = Code(level=1)
        getattr(self, f"_{method}")(body)
        r = self.ctx.real
        self.ctx.functions.append("\n".join([f"static int {self.function}(const {r} *level, {self._params}{r} *value)", "{"]
                                            + body.lines + ["}"]))

    @property
    def _args(self) -> str:
        return "term, " if self.by_rule else ""

    def _point(self, k: str) -> str:
        lo, hi = self.lo_hi
        n = self.ctx.numbers
        step = (hi - lo) / (self.resolution - 1)
        return f"({k} == {self.resolution - 1} ? {n.literal(hi)} : ({self.ctx.real}){k} * {n.literal(step)} + {n.literal(lo)})"

    def _set_function(self) -> None:
        """``PFX_set_OUT(level, y)``: the aggregated membership at y."""
        ctx, n, h = self.ctx, self.ctx.numbers, self.ctx.helpers
        r = ctx.real
        spec = ctx.layout.fis.spec
        implied = ((lambda a, m: f"{h('min2')}({a}, {m})") if spec.operators.implication == "min"
                   else (lambda a, m: f"{a} * {m}"))
        where = lambda k: ctx.locate("outputs", self.output, "terms", list(self.spec.terms)[k])  # noqa: E731
        body = Code(level=1)
        if self.by_rule:
            body(f"{r} m[{len(self.terms)}], s = {n.literal(1.0 if self._probor else 0.0)};", "int j;")
            for k, t in enumerate(self.terms):
                body(f"m[{k}] = {membership(t, 'y', h, n, where(k))};")
            if self._probor:  # the engine's 1 - prod(1 - set of each rule)
                body(f"for (j = 0; j < {self._n_rules()}; j++) s *= {n.literal(1.0)} - {implied('level[j]', 'm[term[j]]')};",
                     f"return {n.literal(1.0)} - s;")
            else:  # bounded sum
                body(f"for (j = 0; j < {self._n_rules()}; j++) s += {implied('level[j]', 'm[term[j]]')};",
                     f"return s > {n.literal(1.0)} ? {n.literal(1.0)} : s;")
        else:
            body(f"{r} f = {n.literal(0)};")
            for k, t in enumerate(self.terms):
                body(f"f = {h('max2')}(f, {implied(f'level[{k}]', membership(t, 'y', h, n, where(k)))});")
            body("return f;")
        ctx.functions.append("\n".join([f"/* {self.output}: the aggregated set at y. */",
                                        f"static {r} {self._set}(const {r} *level, {self._params}{r} y)", "{"] + body.lines + ["}"]))

    @property
    def _probor(self) -> bool:
        return self.ctx.layout.fis.spec.operators.aggregation == "probor"

    @property
    def _set(self) -> str:
        return f"{self.ctx.prefix}_set_{self.output}"

    def _n_rules(self) -> int:
        lists, tables = self.ctx.layout.rules_of_output(self.output)
        return len(lists) + sum(len(t.row_slots) * len(t.column_slots) for t in tables)

    @property
    def _params(self) -> str:
        """The per-rule terms travel with the per-rule firings under sum aggregation."""
        return "const unsigned char *term, " if self.by_rule else ""

    def _loop(self, body: Code, statements: list[str], first: int = 0) -> None:
        body.open(f"for (k = {first}; k < {self.resolution}; k++)")
        body(f"y = {self._point('k')};", f"f = {self._set}(level, {self._args}y);", *statements)
        body.close()

    def _centroid(self, body: Code) -> None:
        n = self.ctx.numbers
        body(f"{self.ctx.real} area = {n.literal(0)}, moment = {n.literal(0)}, y, f;", "long k;")
        self._loop(body, [f"if (k == 0 || k == {self.resolution - 1}) f = {n.literal(0.5)} * f;",
                          "area += f;", "moment += f * y;"])
        body(f"if (!(area > 0)) return {self.empty};  /* rules fired (the caller checked), but the set is empty */", "*value = moment / area;", "return 1;")

    def _bisector(self, body: Code) -> None:
        n = self.ctx.numbers
        lo, hi = self.lo_hi
        y = linspace(lo, hi, self.resolution)
        step = n.literal(float(y[1] - y[0]))
        half = n.literal(0.5)
        body(f"{self.ctx.real} total = {n.literal(0)}, cum = {n.literal(0)}, before = {n.literal(0)}, f0, y, f, half;", "long k;")
        body(f"f0 = {self._set}(level, {self._args}{n.literal(lo)});")
        self._loop(body, [f"total += {half} * (f + f0) * {step};", "f0 = f;"], first=1)
        body(f"if (!(total > 0)) return {self.empty};  /* rules fired, but the set is empty */", f"half = {half} * total;", f"f0 = {self._set}(level, {self._args}{n.literal(lo)});")
        self._loop(body, ["before = cum;", f"cum += {half} * (f + f0) * {step};", "if (cum >= half) break;", "f0 = f;"],
                   first=1)
        body(f"if (k == {self.resolution}) k = {self.resolution - 1};  /* (cannot happen: the last sum is the total) */",
             f"*value = {self._point('(k - 1)')} + (cum > before ? (half - before) / (cum - before) : {n.literal(0)}) * {step};",
             "return 1;")

    def _peak(self, body: Code) -> None:
        n = self.ctx.numbers
        body(f"{self.ctx.real} peak = {n.literal(0)}, y, f;", "long k;")
        self._loop(body, ["if (f > peak) peak = f;"])
        body(f"if (!(peak > 0)) return {self.empty};  /* rules fired, but the set is empty */", f"peak -= {n.literal(_AT_MAXIMUM)} * peak;  /* at the maximum, to rounding (relative) */")

    def _mean_of_maximum(self, body: Code) -> None:
        n = self.ctx.numbers
        self._peak(body)
        body(f"{self.ctx.real} sum = {n.literal(0)}, count = {n.literal(0)};")
        self._loop(body, [f"if (f >= peak) {{ sum += y; count += {n.literal(1)}; }}"])
        body("*value = sum / count;", "return 1;")

    def _smallest_of_maximum(self, body: Code) -> None:
        self._peak(body)
        self._loop(body, ["if (f >= peak) break;"])
        body("*value = y;", "return 1;")

    def _largest_of_maximum(self, body: Code) -> None:
        self._peak(body)
        body.open(f"for (k = {self.resolution - 1}; k >= 0; k--)")
        body(f"y = {self._point('k')};", f"f = {self._set}(level, {self._args}y);", "if (f >= peak) break;").close()
        body("*value = y;", "return 1;")
