"""The two reference systems of issue 7, written once for every engine.

* ``TS_21``: a 21-rule zero-order Takagi–Sugeno table of the shape of the paper's
  Table 1 (7 azimuth terms × 3 angle-difference terms, constant consequents).
* ``MAMDANI_9``: a 9-rule Mamdani system of the shape of Table 8 (breached level ×
  trend × block → necessity, four triangular output terms), min AND, min implication,
  max aggregation. Trend and block are absolute angles in [0, 180] here so that the
  peers, which have no circular inputs, compute exactly the same system.

``ts21(exact=...)`` and ``mamdani9(resolution=..., exact=...)`` give the fuzzy-diag
versions; the peers build theirs from :data:`TS_TERMS`, :data:`TS_TABLE`,
:data:`MAMDANI_INPUTS`, :data:`MAMDANI_OUTPUT` and :data:`MAMDANI_RULES`, so that all
engines run the same numbers.
"""

from __future__ import annotations

import numpy as np

import fuzzyspec

# name -> (shape, parameters); shapes: triangle (a, b, c), left (a, b), right (a, b)
TS_TERMS = {
    "theta": ((-180.0, 180.0), {
        "HN": ("left", (-60.0, -40.0)), "MN": ("triangle", (-60.0, -40.0, -20.0)),
        "SN": ("triangle", (-40.0, -20.0, 0.0)), "Z": ("triangle", (-20.0, 0.0, 20.0)),
        "SP": ("triangle", (0.0, 20.0, 40.0)), "MP": ("triangle", (20.0, 40.0, 60.0)),
        "HP": ("right", (40.0, 60.0)),
    }),
    "delta": ((0.0, 180.0), {
        "S": ("left", (20.0, 45.0)), "M": ("triangle", (20.0, 45.0, 90.0)), "L": ("right", (45.0, 90.0)),
    }),
}
# (delta term, theta term) -> steering, deg
_L = {"L1": 2.0, "L2": 4.0, "L3": 7.0, "L4": 10.0, "L5": 14.0, "L6": 20.0}
_ROWS = {"L": ("L1", "L2", "L3"), "M": ("L3", "L4", "L5"), "S": ("L4", "L5", "L6")}
TS_TABLE = {
    (d, t): value
    for d, (small, medium, high) in _ROWS.items()
    for t, value in {"Z": 0.0, "SP": _L[small], "SN": -_L[small], "MP": _L[medium], "MN": -_L[medium],
                     "HP": _L[high], "HN": -_L[high]}.items()
}

MAMDANI_INPUTS = {
    "breached": ((0.0, 1.5), {"E": ("left", (0.3, 0.6)), "PC": ("triangle", (0.3, 0.6, 1.0)), "S": ("right", (0.6, 1.0))}),
    "trend": ((0.0, 180.0), {"Recede": ("left", (60.0, 120.0)), "Approach": ("right", (60.0, 120.0))}),
    "block": ((0.0, 180.0), {"Block": ("left", (15.0, 75.0)), "NoBlock": ("right", (15.0, 75.0))}),
}
MAMDANI_OUTPUT = ((0.0, 1.0), {
    "Low": ("triangle", (0.0, 0.0, 0.35)), "Med": ("triangle", (0.15, 0.4, 0.65)),
    "High": ("triangle", (0.4, 0.65, 0.9)), "VeryHigh": ("triangle", (0.65, 1.0, 1.0)),
})
# ({input: term}, output term)
MAMDANI_RULES = [
    ({"breached": "S"}, "Low"),
    ({"breached": "PC", "trend": "Approach", "block": "Block"}, "High"),
    ({"breached": "PC", "trend": "Approach", "block": "NoBlock"}, "Med"),
    ({"breached": "PC", "trend": "Recede", "block": "Block"}, "Med"),
    ({"breached": "PC", "trend": "Recede", "block": "NoBlock"}, "Low"),
    ({"breached": "E", "trend": "Approach", "block": "Block"}, "VeryHigh"),
    ({"breached": "E", "trend": "Approach", "block": "NoBlock"}, "High"),
    ({"breached": "E", "trend": "Recede", "block": "Block"}, "Med"),
    ({"breached": "E", "trend": "Recede", "block": "NoBlock"}, "Low"),
]


def _yaml_term(shape: str, p: tuple[float, ...]) -> str:
    if shape == "triangle":
        return f"{{shape: triangle, a: {p[0]}, b: {p[1]}, c: {p[2]}}}"
    return f"{{shape: {'left_shoulder' if shape == 'left' else 'right_shoulder'}, a: {p[0]}, b: {p[1]}}}"


def _yaml_inputs(inputs: dict, circular: tuple[str, ...] = ()) -> str:
    lines = ["inputs:"]
    for name, ((lo, hi), terms) in inputs.items():
        lines.append(f"  {name}:")
        lines.append(f"    range: {{min: {lo}, max: {hi}}}")
        if name in circular:
            lines.append(f"    circular: {{period: {hi - lo}}}")
        lines.append("    terms:")
        lines.extend(f"      {label}: {_yaml_term(*term)}" for label, term in terms.items())
    return "\n".join(lines)


def ts21() -> fuzzyspec.FuzzySystem:
    rules = "\n".join(f"  - {{if: {{theta: {t}, delta: {d}}}, then: {{steering: {v}}}}}" for (d, t), v in TS_TABLE.items())
    text = f"""schema_version: 1
name: ts21
type: takagi_sugeno
{_yaml_inputs(TS_TERMS, circular=("theta",))}
outputs:
  steering: {{}}
rules:
{rules}
"""
    return fuzzyspec.loads(text, "ts21")


def mamdani9(*, resolution: int = 101, exact: bool = True) -> fuzzyspec.FuzzySystem:
    (lo, hi), terms = MAMDANI_OUTPUT
    out_terms = "\n".join(f"      {label}: {_yaml_term(*term)}" for label, term in terms.items())
    rules = "\n".join(
        "  - {if: {" + ", ".join(f"{k}: {v}" for k, v in antecedent.items()) + f"}}, then: {{necessity: {term}}}}}"
        for antecedent, term in MAMDANI_RULES
    )
    text = f"""schema_version: 1
name: mamdani9
type: mamdani
on_no_rule_fired: {{action: default, value: 0}}
{_yaml_inputs(MAMDANI_INPUTS)}
outputs:
  necessity:
    range: {{min: {lo}, max: {hi}}}
    terms:
{out_terms}
    defuzzifier: {{method: centroid, resolution: {resolution}, exact: {str(exact).lower()}}}
rules:
{rules}
"""
    return fuzzyspec.loads(text, "mamdani9")


def samples(inputs: dict, n: int, seed: int = 0) -> dict[str, np.ndarray]:
    """``n`` points drawn uniformly over every input's range."""
    rng = np.random.default_rng(seed)
    return {name: rng.uniform(lo, hi, n) for name, ((lo, hi), _) in inputs.items()}
