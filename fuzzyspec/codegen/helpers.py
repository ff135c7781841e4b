"""Small static C functions the generated code calls, each the twin of a Python one.

An emitter asks a :class:`Helpers` collector for a helper by name; the module then
writes exactly the helpers that were asked for (``-Wunused-function`` stays quiet),
dependencies first. In the templates ``{p}`` is the file's prefix with ``_``, ``{R}``
the real type, ``{0}``/``{1}``/``{h}``/``{2}`` the literals 0, 1, 0.5 and 2 (``{n:709}``
any other), ``{m:fmod}`` a <math.h> function in the right precision. Modules that emit a
feature keep its helpers beside them and add them with :func:`define`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .c_text import Numbers


@dataclass(frozen=True)
class Helper:
    template: str
    needs: tuple[str, ...] = ()       # other helpers it calls
    math: tuple[str, ...] = ()        # <math.h> functions it calls


HELPERS: dict[str, Helper] = {
    "rise": Helper("""\
/* 0 up to a, linear to 1 at b, 1 after; a vertical step when a == b (terms.py _rise1). */
static {R} {p}rise({R} x, {R} a, {R} b)
{
    {R} r;
    if (!(b > a)) return x >= a ? {1} : {0};
    r = (x - a) / (b - a);
    return r < {0} ? {0} : (r > {1} ? {1} : r);
}"""),
    "fall": Helper("""\
/* 1 up to c, linear to 0 at d, 0 after; a vertical step when c == d (terms.py _fall1). */
static {R} {p}fall({R} x, {R} c, {R} d)
{
    {R} r;
    if (!(d > c)) return x <= d ? {1} : {0};
    r = (d - x) / (d - c);
    return r < {0} ? {0} : (r > {1} ? {1} : r);
}"""),
    "triangle": Helper("""\
/* A triangle with a < b < c, one division (membership_kernels.py _scalar_triangle). */
static {R} {p}triangle({R} x, {R} a, {R} b, {R} c)
{
    if (x <= a || x >= c) return {0};
    return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}"""),
    "trapezoid": Helper("""\
/* A trapezoid with a < b <= c < d, one division (membership_kernels.py _scalar_trapezoid). */
static {R} {p}trapezoid({R} x, {R} a, {R} b, {R} c, {R} d)
{
    if (x <= a || x >= d) return {0};
    if (x < b) return (x - a) / (b - a);
    return x <= c ? {1} : (d - x) / (d - c);
}"""),
    "left_shoulder": Helper("""\
/* 1 up to a, linear to 0 at b (a < b). */
static {R} {p}left_shoulder({R} x, {R} a, {R} b)
{
    if (x <= a) return {1};
    return x >= b ? {0} : (b - x) / (b - a);
}"""),
    "right_shoulder": Helper("""\
/* 0 up to a, linear to 1 at b (a < b). */
static {R} {p}right_shoulder({R} x, {R} a, {R} b)
{
    if (x >= b) return {1};
    return x <= a ? {0} : (x - a) / (b - a);
}"""),
    "min2": Helper("""\
/* Python's min(a, b): a unless b is smaller. */
static {R} {p}min2({R} a, {R} b) { return b < a ? b : a; }"""),
    "max2": Helper("""\
/* Python's max(a, b): a unless b is larger. */
static {R} {p}max2({R} a, {R} b) { return b > a ? b : a; }"""),
    "pymod": Helper("""\
/* Python's a % b for floats: the result takes the sign of b. */
static {R} {p}pymod({R} a, {R} b)
{
    {R} m = {m:fmod}(a, b);
    if (m != {0}) {
        if ((b < {0}) != (m < {0})) m += b;
    } else {
        m = b < {0} ? -{0} : {0};
    }
    return m;
}""", math=("fmod",)),
    "wrap_input": Helper("""\
/* A circular input read into [lo, lo + period): x itself when already there, else
 * (x - lo) % period + lo (scalar_path.wrap_input). */
static {R} {p}wrap_input({R} x, {R} lo, {R} period)
{
    if (x >= lo && x < lo + period) return x;
    return {p}pymod(x - lo, period) + lo;
}""", needs=("pymod",)),
    "power": Helper("""\
/* ((x - zero) / (one - zero)) ^ exponent, the base clipped to [0, 1] (terms.py Power). */
static {R} {p}power({R} x, {R} zero, {R} one, {R} exponent)
{
    {R} r = (x - zero) / (one - zero);
    r = r < {0} ? {0} : (r > {1} ? {1} : r);
    return {m:pow}(r, exponent);
}""", math=("pow",)),
    "power2": Helper("""\
/* ((x - zero) / (one - zero)) ^ 2, the base clipped to [0, 1] (the paper's mu(I) = I^2). */
static {R} {p}power2({R} x, {R} zero, {R} one)
{
    {R} r = (x - zero) / (one - zero);
    r = r < {0} ? {0} : (r > {1} ? {1} : r);
    return r * r;
}"""),
    "power1": Helper("""\
/* (x - zero) / (one - zero) clipped to [0, 1]: a power term with exponent 1. */
static {R} {p}power1({R} x, {R} zero, {R} one)
{
    {R} r = (x - zero) / (one - zero);
    return r < {0} ? {0} : (r > {1} ? {1} : r);
}"""),
    "gaussian": Helper("""\
/* exp(-(x - mean)^2 / (2 sigma^2)) (terms.py Gaussian). */
static {R} {p}gaussian({R} x, {R} mean, {R} sigma)
{
    {R} z = (x - mean) / sigma;
    return {m:exp}(-{h} * (z * z));
}""", math=("exp",)),
    "grid_line": Helper("""\
/* Over grid points first..last (y_k = k*step + lo, weight 1): add sign * the sums of
 * slope*y + intercept and of y*(slope*y + intercept), in closed (centred) form. */
static void {p}grid_line({R} *area, {R} *moment, long first, long last, {R} slope, {R} intercept,
                         {R} sign, {R} lo, {R} step)
{
    {R} c, y, f;
    if (last < first) return;
    c = ({R})(last - first + 1);
    y = ({R})(first + last) * (step / {2}) + lo;
    f = slope * y + intercept;
    *area += sign * (c * f);
    *moment += sign * (c * y * f + slope * step * step * c * (c * c - {1}) / {12});
}"""),
    "grid_level": Helper("""\
/* Over grid points first..last: add sign * the sums of the level a and of y*a. */
static void {p}grid_level({R} *area, {R} *moment, long first, long last, {R} a, {R} sign, {R} lo, {R} step)
{
    {R} c, y;
    if (last < first) return;
    c = ({R})(last - first + 1);
    y = ({R})(first + last) * (step / {2}) + lo;
    *area += sign * (c * a);
    *moment += sign * (c * a * y);
}"""),
    "exact_piece": Helper("""\
/* sign * the integral over [lo, hi] of min(a, slope*y + intercept), added to the area and
 * moment sums as two trapezoids with the kink where the line meets a (exact_centroid.py). */
static void {p}exact_piece({R} a, {R} sign, {R} lo, {R} hi, {R} slope, {R} intercept, {R} at_lo, {R} at_hi,
                           {R} *area, {R} *moment)
{
    {R} y = slope != {0} ? (a - intercept) / slope : lo, fy, f0, f1, h0, h1;
    y = y < lo ? lo : (y > hi ? hi : y);
    fy = slope * y + intercept;
    fy = fy > a ? a : fy;
    f0 = at_lo > a ? a : at_lo;
    f1 = at_hi > a ? a : at_hi;
    h0 = y - lo;
    h1 = hi - y;
    *area += sign * (h0 * (f0 + fy) + h1 * (fy + f1));
    *moment += sign * (h0 * (f0 * ({2} * lo + y) + fy * (lo + {2} * y)) + h1 * (fy * ({2} * y + hi) + f1 * (y + {2} * hi)));
}"""),
    "grid_piece": Helper("""\
/* One piece of the closed-form grid centroid: min(a, slope*y + intercept) summed over grid
 * points first..last, the line up to where it meets a and a after (or the reverse). */
static void {p}grid_piece({R} a, {R} sign, long first, long last, {R} slope, {R} intercept, {R} lo, {R} step,
                          {R} *area, {R} *moment)
{
    {R} t;
    long split;
    if (slope == {0}) {
        if (intercept <= a) {p}grid_line(area, moment, first, last, slope, intercept, sign, lo, step);
        else {p}grid_level(area, moment, first, last, a, sign, lo, step);
        return;
    }
    t = ((a - intercept) / slope - lo) / step;  /* the grid index where the line meets a */
    split = t < ({R})first ? first - 1 : (t >= ({R})last ? last : (long)t);
    if (slope > {0}) {
        {p}grid_line(area, moment, first, split, slope, intercept, sign, lo, step);
        {p}grid_level(area, moment, split + 1, last, a, sign, lo, step);
    } else {
        {p}grid_level(area, moment, first, split, a, sign, lo, step);
        {p}grid_line(area, moment, split + 1, last, slope, intercept, sign, lo, step);
    }
}""", needs=("grid_line", "grid_level")),
    # -- consequent expressions (expression_kernels.py) ------------------------------------
    "sgn": Helper("""\
/* sgn(x): -1, 0 or +1; NaN stays NaN. */
static {R} {p}sgn({R} x) { return x > {0} ? {1} : (x < {0} ? -{1} : (x == x ? {0} : x)); }"""),
    "side": Helper("""\
/* side(x): +1 for x >= 0, else -1 (a sign that never vanishes). */
static {R} {p}side({R} x) { return x >= {0} ? {1} : -{1}; }"""),
    "abs": Helper("""\
/* abs(x), with abs(-0) = +0 as in Python. */
static {R} {p}abs({R} x) { return x < {0} ? -x : (x == {0} ? {0} : x); }"""),
    "nanmin2": Helper("""\
/* min(a, b) of a consequent: NaN if either is NaN. */
static {R} {p}nanmin2({R} a, {R} b) { return (a != a || b != b) ? a + b : (b < a ? b : a); }"""),
    "nanmax2": Helper("""\
/* max(a, b) of a consequent: NaN if either is NaN. */
static {R} {p}nanmax2({R} a, {R} b) { return (a != a || b != b) ? a + b : (b > a ? b : a); }"""),
    "wrap": Helper("""\
/* wrap(x, period): (x + period/2) % period - period/2, into [-period/2, period/2). */
static {R} {p}wrap({R} x, {R} period)
{
    {R} half = period / {2};
    return {p}pymod(x + half, period) - half;
}""", needs=("pymod",)),
}





# Float mode writes these instead (same name, same contract).
FLOAT_HELPERS: dict[str, Helper] = {
    "wrap_input": Helper("""\
/* A circular input read into [lo, lo + period) as x - k*period: exact whenever the result is
 * representable (float mode: (x - lo) % period + lo would first round x - lo, which near the
 * seam of a 360-degree input costs a float's last bits of the angle). */
static {R} {p}wrap_input({R} x, {R} lo, {R} period)
{
    if (x >= lo && x < lo + period) return x;
    x -= {m:floor}((x - lo) / period) * period;
    if (x < lo) x += period; else if (x >= lo + period) x -= period;
    return x;
}""", math=("floor",)),
}

def define(name: str, template: str, *, needs: tuple[str, ...] = (), math: tuple[str, ...] = (),
           float_template: str | None = None, float_math: tuple[str, ...] | None = None) -> None:
    """Add a helper (a module that emits a feature keeps that feature's C beside it);
    ``float_template`` is written instead in float mode."""
    if name in HELPERS and HELPERS[name].template != template:
        raise ValueError(f"two different C helpers named '{name}'")
    HELPERS[name] = Helper(template, needs, math)
    if float_template is not None:
        FLOAT_HELPERS[name] = Helper(float_template, needs, math if float_math is None else float_math)


_MATH = re.compile(r"\{m:([a-z0-9]+)\}")
_NUMBER = re.compile(r"\{n:([0-9.e+-]+)\}")  # any other literal: {n:709} -> 709.0 (709.0f in float)


@dataclass
class Helpers:
    """The helpers one generated file uses, in the order they must be written."""

    prefix: str
    numbers: Numbers
    used: list[str] = field(default_factory=list)
    math_functions: set[str] = field(default_factory=set)
    tables: dict[str, str] = field(default_factory=dict)   # const data a helper reads: name -> definition

    def table(self, stem: str, note: str, element: str, rows: list[list[float]]) -> str:
        """``static const element NAME[len(rows)][len(row)]`` with ``rows`` (the same rows are
        written once), under a comment; returns its name, ``PREFIX_stem_N``."""
        cells = ",\n".join("    { " + ", ".join(self.numbers.literal(v) for v in row) + " }" for row in rows)
        for name, text in self.tables.items():
            if text.endswith(f"= {{\n{cells}\n}};"):
                return name
        name = f"{self.prefix}_{stem}_{sum(1 for t in self.tables if t.startswith(f'{self.prefix}_{stem}_')) + 1}"
        self.tables[name] = (f"/* {note} */\nstatic const {element} {name}[{len(rows)}][{len(rows[0])}] = {{\n"
                             f"{cells}\n}};")
        return name

    def helper(self, name: str) -> Helper:
        if self.numbers.precision == "float" and name in FLOAT_HELPERS:
            return FLOAT_HELPERS[name]
        return HELPERS[name]

    def __call__(self, name: str) -> str:
        """Mark ``name`` (and what it needs) as used; return its C name."""
        helper = self.helper(name)
        for dependency in helper.needs:
            self(dependency)
        if name not in self.used:
            self.used.append(name)
            self.math_functions.update(helper.math)
        return f"{self.prefix}_{name}"

    def need_math(self, function: str) -> str:
        """A <math.h> function called directly by emitted code; returns its C name."""
        self.math_functions.add(function)
        return self.numbers.math(function)

    def definitions(self) -> list[str]:
        n = self.numbers
        out = []
        for name in self.used:
            text = self.helper(name).template
            text = _MATH.sub(lambda m: n.math(m.group(1)), text)
            text = _NUMBER.sub(lambda m: n.literal(float(m.group(1))), text)
            text = (text.replace("{p}", self.prefix + "_").replace("{R}", f"{self.prefix}_real")
                    .replace("{0}", n.literal(0.0)).replace("{1}", n.literal(1.0))
                    .replace("{h}", n.literal(0.5)).replace("{2}", n.literal(2.0))
                    .replace("{12}", n.literal(12.0)))
            out.append(text)
        return out
