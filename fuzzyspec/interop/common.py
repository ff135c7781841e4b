"""What the FLL and FIS exporters and importers share.

Export works on a loaded :class:`~fuzzyspec.FuzzySystem` (tables already expanded to
rules, constants folded) and collects every refusal as a located
:class:`~fuzzyspec.SpecError`, so the user sees each rule the target format cannot
say, with its place in the rule file. Import builds a plain rule-file mapping, checks
it with :func:`fuzzyspec.loads` and dumps it as readable YAML.
"""

from __future__ import annotations

import math
import re
import struct
from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

from ..errors import Location, Problem, SpecError
from ..inference import FuzzySystem
from ..rule_yaml import plain, rule_file_yaml, term_data  # noqa: F401 (term_data: part of this module's API)
from ..rules import Rule
from ..scalar_path import wrap_input
from ..spec import InputSpec
from ..points_term import Points
from ..smooth_terms import Cosine
from ..terms import Constant, Power, RightShoulder, Term

# Written into exported files so that our own importer can restore what the target
# format has no word for (a circular input, a Mamdani resolution for FIS).
ANNOTATION = "fuzzy-diag:"
WRAP_SUFFIX = "_wrap"


def number(value: float) -> str:
    """Shortest text that reads back as the same float, never in exponent form.

    fuzzylite's Function parser reads ``1e-3`` as a variable name, so every number we
    write is positional; ``repr`` round-trips, and so does this.
    """
    value = float(value)
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return np.format_float_positional(value, unique=True, trim="-")


class Refusals:
    """Everything a target format cannot say, each at the place in the rule file."""

    def __init__(self, fis: FuzzySystem, target: str):
        self.fis, self.target = fis, target
        self.problems: list[Problem] = []
        self._document = None

    def add(self, message: str, where: Location | None = None) -> None:
        problem = Problem(where or Location(self.fis.source), f"cannot export to {self.target}: {message}")
        if problem not in self.problems:
            self.problems.append(problem)

    def at(self, *path: Any) -> Location:
        """Where ``path`` (e.g. inputs → x → terms → A) stands in the rule file, if it is a file."""
        from pathlib import Path

        from ..source import read_document

        if self._document is None and Path(self.fis.source).is_file():
            try:
                self._document = read_document(self.fis.source)
            except SpecError:
                pass
        return self._document.location(path) if self._document is not None else Location(self.fis.source)

    def add_at(self, path: tuple[Any, ...], message: str) -> None:
        self.add(message, self.at(*path))

    def rule(self, rule: Rule, message: str) -> None:
        self.add(f"{rule.origin}: {message}", rule.location)

    def raise_any(self) -> None:
        if self.problems:
            raise SpecError(self.problems)


# -- terms as a target sees them ---------------------------------------------------------
def exportable_term(term: Term, target: str = "FLL") -> Term | None:
    """The term itself, or an exact rewrite; None when it has no counterpart.

    ``power`` with exponent 1 is a ramp, i.e. a right shoulder; any other exponent is a
    curve neither format has. MATLAB has no cosine and no polyline (``points``) shape.
    """
    if target == "FIS" and isinstance(term, (Cosine, Points)):
        return None
    if target == "FIS" and isinstance(term, Constant) and term.level != 1.0:
        return None
    if isinstance(term, Power):
        if term.exponent == 1.0:
            return RightShoulder(a=term.zero, b=term.one)
        return None
    return term


# Parameters that say how wide or steep a shape is, not where it stands.
SCALE_PARAMETERS = frozenset({"sigma", "level", "exponent", "slope", "width", "rising", "falling", "left_sigma", "right_sigma"})


# The role of each corner of the straight shapes, in parameter order.
_CORNER_ROLES: dict[str, tuple[str, ...]] = {
    "triangle": ("rise", "peak", "fall"),
    "trapezoid": ("rise", "top", "top_end", "fall"),
    "left_shoulder": ("top_end", "fall"),
    "right_shoulder": ("rise", "top"),
}


def _corner_sides(roles: tuple[str, ...], values: list[float]) -> list[str]:
    """Which float each corner must sit on: "below" — the last x whose reading is at most
    the corner (the 0 before a rise, the end of a plateau); "above" — the first x whose
    reading is at least it (the start of a plateau, the 0 after a fall). A vertical side
    (a rise or fall of zero width) holds the top at its corner, so it takes the top's side."""
    sides = []
    for k, role in enumerate(roles):
        vertical_before = k > 0 and values[k - 1] == values[k]
        vertical_after = k + 1 < len(values) and values[k + 1] == values[k]
        if role == "rise":
            sides.append("above" if vertical_after else "below")
        elif role == "peak":
            sides.append("above" if vertical_before else "below")
        elif role == "fall":
            sides.append("below" if vertical_before else "above")
        else:
            sides.append("above" if role == "top" else "below")
    return sides


def wrapped_piece(term: Term, offset: float, lo: float, period: float) -> Term:
    """``term`` moved by ``offset`` (± one period), its corners placed where the engine's
    reading of an input x has them: the engine reads the piece at fl(x − offset), x in
    [lo, lo + period). A corner goes on the float x at which that reading crosses it —
    fl(corner + offset) or a unit in the last place away — so at every input the
    exported piece is 0 or 1 exactly where the engine's is."""
    roles = _CORNER_ROLES.get(term.shape)
    if roles is None:
        return shifted(term, offset)
    sides = _corner_sides(roles, list(term.parameters().values()))

    def reading(x: float) -> float:
        return wrap_input(x, lo, period) - offset

    hi = lo + period  # (outside [lo, hi) no input is read, and the reading is not monotone)
    moved = {name: engine_corner(value, value + offset, reading, side) if lo <= value + offset <= hi else value + offset
             for (name, value), side in zip(term.parameters().items(), sides)}
    return term.model_copy(update=moved)


def engine_corner(corner: float, guess: float, reading, side: str) -> float:
    """The last float x near ``guess`` with reading(x) ≤ ``corner`` ("below"), or the first
    with reading(x) ≥ ``corner`` ("above"); ``reading`` is monotone. By bisection over the
    floats themselves: many x can share one reading when |x| ≪ the period."""
    reach = 8.0 * math.ulp(max(abs(corner), abs(guess), abs(corner - guess)))
    low, high = _ordered(guess - reach), _ordered(guess + reach)
    if side == "below":   # largest x with reading(x) <= corner
        while low < high:
            middle = (low + high + 1) // 2
            if reading(_float(middle)) <= corner:
                low = middle
            else:
                high = middle - 1
        return _float(low)
    while low < high:     # smallest x with reading(x) >= corner
        middle = (low + high) // 2
        if reading(_float(middle)) >= corner:
            high = middle
        else:
            low = middle + 1
    return _float(low)


def _ordered(x: float) -> int:
    """A float's place among all floats, as an integer (monotone in x)."""
    bits = struct.unpack("<q", struct.pack("<d", x))[0]
    return bits if bits >= 0 else -(bits & 0x7FFFFFFFFFFFFFFF)


def _float(n: int) -> float:
    return struct.unpack("<d", struct.pack("<q", n if n >= 0 else (-n) | -0x8000000000000000))[0]


def shifted(term: Term, offset: float) -> Term:
    """The same shape moved by ``offset`` along x."""
    if isinstance(term, Points):
        return term.model_copy(update={"points": tuple(p.model_copy(update={"x": p.x + offset}) for p in term.points)})
    moved = {name: value + offset for name, value in term.parameters().items() if name not in SCALE_PARAMETERS}
    return term.model_copy(update=moved)


@dataclass
class ExportInput:
    """An input as exported: its terms, with each label's pieces (its own name first).

    A circular input has no counterpart in fuzzylite or MATLAB; we export it as a plain
    input over its range, and a term that reaches past one end of the range gets a
    second piece, shifted by one period, that covers what wraps round to the other end
    (``Approach`` and ``Approach_wrap``). The membership of a label is the OR (max) of
    its pieces. Exact for values already wrapped into the range, which the caller of the
    exported system must do.
    """

    name: str
    spec: InputSpec
    terms: dict[str, Term] = field(default_factory=dict)
    pieces: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def notes(self) -> list[str]:
        """Annotations that let our importer restore the circular input exactly."""
        if self.spec.circular is None:
            return []
        lo, hi = number(self.spec.range.min), number(self.spec.range.max)
        notes = [f"circular period {number(self.spec.circular.period)}: wrap values into [{lo}, {hi}) before evaluating"]
        notes += [f"wrapped {piece} = {label}" for label, names in self.pieces.items() for piece in names[1:]]
        return notes

    def pieces_overlap(self, labels: Iterable[str]) -> bool:
        """Whether two pieces of these labels can both be non-zero at one point of the range."""
        names = [p for label in labels for p in self.pieces[label]]
        return any(_overlap(self.terms[a], self.terms[b], self.spec) for i, a in enumerate(names) for b in names[i + 1:])


def _overlap(first: Term, second: Term, spec: InputSpec) -> bool:
    lo1, hi1 = first.support()
    lo2, hi2 = second.support()
    lo, hi = max(lo1, lo2, spec.range.min), min(hi1, hi2, spec.range.max)
    if lo < hi:
        return True
    # Supports that only touch: both non-zero there only if a side is vertical.
    return lo == hi and first.mu(lo) > 0 and second.mu(lo) > 0


def export_input(name: str, spec: InputSpec, refusals: Refusals) -> ExportInput:
    result = ExportInput(name, spec)
    for label, original in spec.terms.items():
        term = exportable_term(original, refusals.target)
        if term is None:
            refusals.add(f"input '{name}', term '{label}': {original.text()} has no counterpart in {refusals.target} "
                         "in this format", refusals.at("inputs", name, "terms", label))
            continue
        result.terms[label] = term
        result.pieces[label] = (label,)
    if spec.circular is not None:
        _split_wrapping_terms(result)
    return result


def _split_wrapping_terms(exported: ExportInput) -> None:
    period = exported.spec.circular.period  # type: ignore[union-attr]
    lo, hi = exported.spec.range.min, exported.spec.range.max
    for label, term in list(exported.terms.items()):
        start, end = term.support()
        open_left, open_right = term.open_ended
        offsets = ([-period] if end > hi and not open_right else []) + ([period] if start < lo and not open_left else [])
        names = [label]
        for k, offset in enumerate(offsets):
            piece = fresh_name(f"{label}{WRAP_SUFFIX}{k + 1 if len(offsets) > 1 else ''}", exported.terms)
            exported.terms[piece] = wrapped_piece(term, offset, lo, period)
            names.append(piece)
        exported.pieces[label] = tuple(names)


def fresh_name(base: str, taken: Iterable[str]) -> str:
    taken = set(taken)
    name, n = base, 1
    while name in taken:
        n += 1
        name = f"{base}{n}"
    return name


def always_fires(fis: FuzzySystem, inputs: dict[str, ExportInput], output: str) -> bool:
    """Whether some rule for ``output`` fires at every point of the input ranges.

    Then the "no rule fired" choice can never matter. Sufficient test: every input's
    terms cover its range (positive somewhere on each point), and every combination of
    one label per input is accepted by some rule of positive weight.
    """
    # Rules with a tree condition or a hedge prove nothing here (a hedge may lower a degree to 0).
    rules = [r for r in fis.rules if output in r.consequents and r.weight > 0 and r.condition is None
             and all(c.plain for c in r.clauses)]
    if not rules or not all(_covers_range(inputs[n]) for n in inputs):
        return False
    labels = [list(fis.spec.inputs[n].terms) for n in inputs]
    if math.prod(len(l) for l in labels) > 200_000:
        return False
    names = list(inputs)
    accepted = [{c.input: set(c.labels) for c in r.clauses} for r in rules]
    import itertools

    for combination in itertools.product(*labels):
        point = dict(zip(names, combination))
        if not any(all(point[i] in allowed for i, allowed in clauses.items()) for clauses in accepted):
            return False
    return True


def _covers_range(exported: ExportInput) -> bool:
    """Every point of the range has a term (piece) with positive membership.

    Between consecutive corners every shape is linear (or a gaussian, positive
    everywhere), so testing the corners and the midpoints between them is exact.
    """
    lo, hi = exported.spec.range.min, exported.spec.range.max
    corners = {lo, hi}
    for term in exported.terms.values():
        corners.update(x for x, _ in (term.breakpoints() or []) if lo <= x <= hi)
    points = sorted(corners)
    probes = points + [0.5 * (a + b) for a, b in zip(points, points[1:])]
    if exported.spec.circular is not None:
        probes = [p for p in probes if p < hi]  # hi is lo on a circle
    return all(any(t.mu(x) > 0 for t in exported.terms.values()) for x in probes)


# -- import: build, check and write a rule file ------------------------------------------
IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def check_identifier(name: str, where: Location, what: str) -> str:
    if not IDENTIFIER.match(name) or name == "any":
        raise SpecError.at(where, f"{what} {name!r} is not usable as a name in a rule file (letters, digits, _; not 'any')")
    return name


def _plain(value: float) -> float | int:
    return plain(value)


def dump_rule_file(data: dict[str, Any], source: str) -> str:
    """YAML text of an imported rule file, checked by the engine's own loader."""
    text = rule_file_yaml(data)
    text = f"# Imported by fuzzy-diag from {source}\n" + text
    from ..loader import loads

    loads(text, f"{source} (as imported)")
    return text


# -- import: restore a circular input ----------------------------------------------------
def circular_period(notes: list[str]) -> float | None:
    for note in notes:
        match = re.match(r"circular period ([^\s:]+)", note)
        if match:
            return float(match[1])
    return None


def wrapped_pieces(notes: list[str]) -> dict[str, str]:
    """{piece: label} from ``wrapped HP_wrap = HP`` annotations."""
    return {m[1]: m[2] for m in (re.match(r"wrapped (\w+) = (\w+)$", n) for n in notes) if m}


def restore_circular(data: dict[str, Any], name: str, period: float, pieces: dict[str, str], where: Location) -> None:
    """Make input ``name`` circular again and fold its wrapped pieces back into their terms.

    On a circular input the engine itself adds the shifted copies, so a piece kept as a
    term of its own would count twice. Rules that differed only by piece (how FIS says
    an OR) collapse back into one.
    """
    spec = data["inputs"][name]
    terms_last = spec.pop("terms")
    spec["circular"] = {"period": _plain(period)}
    spec["terms"] = terms_last
    terms = spec["terms"]
    for piece, label in pieces.items():
        if piece not in terms or label not in terms or not _is_shift(terms[piece], terms[label], period):
            raise SpecError.at(where, f"'{piece}' is noted as the wrapped part of '{label}' of '{name}', but it is not '{label}' moved by one period")
        del terms[piece]
    seen: list[Any] = []
    kept = []
    for rule in data["rules"]:
        if isinstance(rule["if"], str):
            rule["if"] = fold_pieces_in_condition(rule["if"], name, pieces)
        labels = rule["if"].get(name) if isinstance(rule["if"], dict) else None
        if labels is None:
            kept.append(rule)
            seen.append(rule)
            continue
        listed = [labels] if isinstance(labels, str) else list(labels)
        mapped = list(dict.fromkeys(pieces.get(l, l) for l in listed))
        folded = {**rule, "if": {**rule["if"], name: mapped[0] if len(mapped) == 1 else mapped}}
        if any(l in pieces for l in listed) and folded in seen:
            continue  # the other half of a rule that FIS had to split
        kept.append(folded)
        seen.append(folded)
    data["rules"] = kept


def fold_pieces_in_condition(text: str, name: str, pieces: dict[str, str]) -> str:
    """A text condition with input ``name``'s wrapped pieces read as their labels, and an
    OR of a label with its own piece (``(x is HP or x is HP_wrap)``) folded to the label."""
    from ..conditions import Proposition, parse_condition

    def fold(node: Any) -> Any:
        if isinstance(node, Proposition):
            if node.variable == name and node.label in pieces:
                return Proposition(node.variable, node.hedges, pieces[node.label], node.offset, node.label_offset)
            return node
        parts = [fold(part) for part in node[1]]
        if node[0] == "or":
            seen, kept = set(), []
            for part in parts:
                key = (part.variable, part.hedges, part.label) if isinstance(part, Proposition) else None
                if key is None or key not in seen:
                    kept.append(part)
                if key is not None:
                    seen.add(key)
            parts = kept
        return parts[0] if len(parts) == 1 else (node[0], tuple(parts))

    return _condition_text(fold(parse_condition(text)), top=True)


def _condition_text(node: Any, top: bool = False) -> str:
    from ..conditions import Proposition

    if isinstance(node, Proposition):
        return f"{node.variable} is {' '.join(node.hedges + ((node.label,) if node.label else ('any',)))}"
    text = f" {node[0]} ".join(_condition_text(part) for part in node[1])
    return text if top else f"({text})"


def _is_shift(piece: dict[str, Any], term: dict[str, Any], period: float) -> bool:
    if piece.get("shape") != term.get("shape") or piece.keys() != term.keys():
        return False
    if term.get("shape") == "points":
        xs = [(float(a["x"]) - float(b["x"]), a["mu"] == b["mu"]) for a, b in zip(term["points"], piece["points"])]
        offsets = {d for d, same in xs} if all(same for _, same in xs) and len(xs) == len(piece["points"]) else set()
        return len(offsets) == 1 and math.isclose(abs(offsets.pop()), period)
    # (the export places each corner where the engine's wrapped reading has it, a few units
    # in the last place from corner ± period: wrapped_piece)
    offsets = [float(term[k]) - float(piece[k]) for k in term if k != "shape" and k not in SCALE_PARAMETERS]
    return bool(offsets) and all(math.isclose(o, offsets[0]) for o in offsets) and math.isclose(abs(offsets[0]), period)


def constant_label(fis: FuzzySystem, value: float) -> str:
    """A constant's name for a consequent value (``L3``, ``neg_L3``), else ``c_<value>``."""
    for name, v in fis.constants.items():
        if v == value:
            return name
    for name, v in fis.constants.items():
        if v == -value and value != 0:
            return f"neg_{name}"
    text = number(value).replace("-", "neg_").replace(".", "_")
    return f"c_{text}"
