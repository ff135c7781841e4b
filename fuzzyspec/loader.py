"""Load a rule file: read → validate → check it as a whole → expand tables → compile.

Every problem is collected with its position and raised together as one
:class:`~fuzzyspec.errors.SpecError`, so a user fixes a file in one pass.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

from . import builtins, expressions
from .errors import Location, Problem, SpecError, did_you_mean, one_of
from .inference import FuzzySystem
from .conditions import ConditionError, Proposition, parse_condition, split_hedges
from .rules import Clause, Condition, Consequent, Rule, as_clauses
from .source import Document, PathKey, parse_document, read_document
from .spec import DONT_CARE, TAKAGI_SUGENO_METHODS, ConstantsOnly, RuleFile, TableSpec
from .exact_centroid import elementary_intervals
from .limits import MAX_EXACT_OVERLAP, MAX_MAMDANI_SAMPLES, MAX_RULES, shorten
from .terms import looks_numeric
from .validation import validate


def load(path: str | Path) -> FuzzySystem:
    """Load, validate and compile a rule file: a path, or ``builtin:NAME`` (a file a package ships)."""
    return compile_document(read_document(builtins.resolve_reference(path)))


def loads(text: str, file: str = "<string>") -> FuzzySystem:
    """Like :func:`load`, from YAML text (``file`` names it in error messages)."""
    return compile_document(parse_document(text, file))


def compile_document(doc: Document) -> FuzzySystem:
    if not isinstance(doc.data, dict):
        raise SpecError([doc.problem((), "a rule file must be a mapping of keys (schema_version, name, type, inputs, ...)")])
    constants = {name: c.value for name, c in validate(doc, ConstantsOnly).constants.items()}
    spec = validate(doc, RuleFile, context={"constants": constants})
    checker = _Checker(doc, spec, constants)
    rules = checker.rules()
    if checker.problems:
        raise SpecError(checker.problems)
    return FuzzySystem(spec, rules, constants=constants, source=doc.file)


class _Checker:
    """Whole-file checks, and the expansion of the list and table forms into rules."""

    def __init__(self, doc: Document, spec: RuleFile, constants: Mapping[str, float]):
        self.doc, self.spec, self.constants = doc, spec, dict(constants)
        self.problems: list[Problem] = []
        self.variables = frozenset(spec.inputs) | frozenset(spec.signals)

    def fail(self, path: PathKey, message: str, *, key: bool = False) -> None:
        problem = self.doc.problem(path, message, key=key)
        if problem not in self.problems:
            self.problems.append(problem)

    def fail_in_text(self, path: PathKey, text: str, offset: int, message: str) -> None:
        """A problem at character ``offset`` of the string at ``path``: pointed at that
        column when the file on disk shows the string on one line, else at the string."""
        where = self.doc.location(path)
        problem = Problem(_column_in(where, text, offset), message)
        if problem not in self.problems:
            self.problems.append(problem)

    def rules(self) -> list[Rule]:
        self._check_names()
        self._check_outputs()
        self._check_spans()
        rules: list[Rule] = []
        if len(self.spec.rules) > MAX_RULES:
            self.fail(("rules", MAX_RULES), self._too_many_rules())
            return rules
        for i, rule in enumerate(self.spec.rules):
            built = self._rule(("rules", i), rule.if_, rule.then, rule.weight, rule.name or f"rules[{i + 1}]")
            if built:
                rules.append(built)
        for t, table in enumerate(self.spec.tables):
            size = len(table.rows) * len(table.columns.terms)
            if len(rules) + size > MAX_RULES:
                self.fail(("tables", t), f"table '{table.name}' ({len(table.rows)} rows × {len(table.columns.terms)} columns) "
                          f"brings the file past {self._too_many_rules()}")
                return rules
            rules.extend(self._table(("tables", t), table))
        self._check_mamdani_size(rules)
        if not rules and not self.problems:
            self.fail((), "the file has no rules (give 'rules' or 'tables')")
        self._check_every_output_used(rules)
        self._check_surfaces()
        return rules

    @staticmethod
    def _too_many_rules() -> str:
        return f"{MAX_RULES:,} rules, the most a file may hold (docs/rule-files.md, Limits)"

    def _check_spans(self) -> None:
        """Every difference the membership arithmetic forms (x − a, b − a) stays a finite
        double: a term's parameters and its variable's range span less than ~1.8e308."""
        for section in ("inputs", "outputs"):
            for name, variable in getattr(self.spec, section).items():
                ends = [variable.range.min, variable.range.max] if variable.range is not None else []
                for label, term in (variable.terms or {}).items():
                    values = ends + list(term.parameters().values())
                    if values and not math.isfinite(max(values) - min(values)):
                        self.fail((section, name, "terms", label), f"term '{label}' ({shorten(term.text())}) and the range of "
                                  f"'{name}' span more than a double can hold (max − min overflows)")

    def _check_mamdani_size(self, rules: list[Rule]) -> None:
        """A Mamdani output is sampled (rules or terms) × resolution times: bounded memory."""
        if self.spec.type != "mamdani":
            return
        for name, out in self.spec.outputs.items():
            resolution = out.defuzzifier.resolution if out.defuzzifier else 1001
            count = max(len(out.terms or {}), sum(1 for r in rules if name in r.consequents))
            if count * resolution > MAX_MAMDANI_SAMPLES:
                where = ("outputs", name, "defuzzifier", "resolution") if out.defuzzifier else ("outputs", name)
                self.fail(where, f"output '{name}': {count} rules or terms × resolution {resolution} is more than "
                          f"{MAX_MAMDANI_SAMPLES:,} samples, the most an output may take (docs/rule-files.md, Limits); "
                          "lower the resolution")

    def _check_surfaces(self) -> None:
        for k, surface in enumerate(self.spec.surfaces):
            path = ("surfaces", k)
            if surface.output not in self.spec.outputs:
                self.fail(path + ("output",), f"unknown output '{surface.output}'{did_you_mean(surface.output, self.spec.outputs)}")
            for axis in ("x", "y"):
                name = getattr(surface, axis)
                if name not in self.spec.inputs and name not in self.spec.signals:
                    self.fail(path + (axis,), f"unknown input or signal '{name}'{did_you_mean(name, list(self.spec.inputs) + list(self.spec.signals))}")
            if surface.x == surface.y:
                self.fail(path + ("y",), "x and y must be different variables")
            for name in surface.fixed:
                if name not in self.spec.inputs and name not in self.spec.signals:
                    self.fail(path + ("fixed", name), f"unknown input or signal '{name}'", key=True)
                elif name in (surface.x, surface.y):
                    self.fail(path + ("fixed", name), f"'{name}' is an axis of this surface; it cannot also be fixed", key=True)

    # -- whole-file checks -------------------------------------------------------
    def _check_names(self) -> None:
        owners: dict[str, str] = {}
        for section in ("constants", "inputs", "signals", "outputs"):
            for name in getattr(self.spec, section):
                if name in expressions.FUNCTIONS:
                    self.fail((section, name), f"'{name}' is a function name and cannot name a {section[:-1]}", key=True)
                if name in owners:
                    self.fail((section, name), f"'{name}' is already used in {owners[name]}; names must be unique across constants, inputs, signals and outputs", key=True)
                owners.setdefault(name, section)

    def _check_outputs(self) -> None:
        mamdani = self.spec.type == "mamdani"
        for name, out in self.spec.outputs.items():
            path = ("outputs", name)
            if out.defuzzifier is not None:
                self._check_method(path + ("defuzzifier",), out)
            if mamdani:
                if out.range is None:
                    self.fail(path, f"Mamdani output '{name}' needs a 'range' (its universe)")
                if not out.terms:
                    self.fail(path, f"Mamdani output '{name}' needs 'terms'")
                if out.circular:
                    self.fail(path + ("circular",), "a circular output is only supported for takagi_sugeno files", key=True)
                if out.defuzzifier is not None and out.defuzzifier.exact:
                    self._check_exact_centroid(path, out)
                if out.range is not None:
                    self._check_universe(path, out)
            else:
                for key in ("terms",):
                    if getattr(out, key) is not None:
                        self.fail(path + (key,), f"'{key}' belongs to Mamdani outputs; a takagi_sugeno output takes its values from the rules", key=True)
                if out.circular and out.range is not None:
                    self.fail(path + ("range",), "a circular output is wrapped by its period; give no 'range'", key=True)

    def _check_method(self, path: PathKey, out: Any) -> None:
        """weighted_average / weighted_sum belong to T–S outputs, the rest to Mamdani ones."""
        method = out.defuzzifier.method
        if self.spec.type == "takagi_sugeno":
            if method not in TAKAGI_SUGENO_METHODS:
                self.fail(path + ("method",), f"a takagi_sugeno output combines its rules by {' or '.join(TAKAGI_SUGENO_METHODS)}, "
                          f"not '{method}' (a Mamdani defuzzifier)")
            for key in sorted(out.defuzzifier.model_fields_set - {"method"}):
                self.fail(path + (key,), f"'{key}' belongs to Mamdani defuzzifiers; a takagi_sugeno output has no universe to sample", key=True)
            if method == "weighted_sum" and out.circular is not None:
                self.fail(path + ("method",), "a circular output is a weighted circular mean; 'weighted_sum' has no meaning for it")
        elif method in TAKAGI_SUGENO_METHODS:
            self.fail(path + ("method",), f"'{method}' is for takagi_sugeno outputs; a Mamdani output is defuzzified by "
                      "centroid, bisector, mean_of_maximum, smallest_of_maximum or largest_of_maximum")

    def _check_universe(self, path: PathKey, out: Any) -> None:
        """The centroid's sums (Σ y·μ over the grid, or h·f·(2y₀ + y₁) exactly) stay finite."""
        resolution = out.defuzzifier.resolution if out.defuzzifier else 1001
        reach = max(abs(out.range.min), abs(out.range.max))
        if not math.isfinite(3.0 * resolution * reach) or not math.isfinite(3.0 * reach * (out.range.max - out.range.min)):
            self.fail(path + ("range",), f"range [{out.range.min:g}, {out.range.max:g}] is too wide to defuzzify in doubles "
                      "(the centroid's sums would overflow); rescale the output")

    def _check_exact_centroid(self, path: PathKey, out: Any) -> None:
        """The closed-form centroid needs straight-sided sets and max aggregation, and few
        overlapping terms (it sums over every subset of the terms active at a point)."""
        if self.spec.operators.aggregation != "max":
            self.fail(path + ("defuzzifier", "exact"), "the exact centroid needs 'aggregation: max' "
                      f"(this file aggregates with '{self.spec.operators.aggregation}'); remove 'exact' to integrate on the grid")
        curved = False
        for label, term in (out.terms or {}).items():
            if term.breakpoints() is None:
                curved = True
                self.fail(path + ("terms", label), f"term '{label}' ({term.text()}) is not piecewise linear, so the "
                          "exact centroid (defuzzifier 'exact: true') cannot be used; remove 'exact' to integrate on the grid")
        if curved or out.range is None or not out.terms:
            return
        overlap = max((len(iv.active) for iv in elementary_intervals(list(out.terms.values()), out.range.min, out.range.max)),
                      default=0)
        if overlap > MAX_EXACT_OVERLAP:
            self.fail(path + ("defuzzifier", "exact"), f"{overlap} terms of '{path[-1]}' overlap at one point; the exact "
                      f"centroid allows at most {MAX_EXACT_OVERLAP} (docs/rule-files.md, Limits); remove 'exact' to integrate on the grid")

    def _check_every_output_used(self, rules: list[Rule]) -> None:
        used = {name for rule in rules for name in rule.consequents}
        for name in self.spec.outputs:
            if name not in used and not self.problems:
                self.fail(("outputs", name), f"no rule gives output '{name}'", key=True)

    # -- antecedents -------------------------------------------------------------
    def _clauses(self, paths: Mapping[str, PathKey], antecedent: Mapping[str, Any]) -> tuple[Clause, ...] | None:
        """Check an antecedent; ``paths`` says where each variable's clause is written."""
        clauses, ok = [], True
        for variable, labels in antecedent.items():
            where = paths[variable]
            if variable not in self.spec.inputs:
                if variable in self.spec.signals:
                    self.fail(where, f"'{variable}' is a signal (a crisp value for consequents), not a fuzzified input", key=True)
                else:
                    self.fail(where, f"unknown input '{variable}'{did_you_mean(variable, self.spec.inputs)}", key=True)
                ok = False
                continue
            written = (labels,) if isinstance(labels, str) else tuple(labels)
            hedged = [split_hedges(text) for text in written]
            names = tuple(label for _, label in hedged)
            if DONT_CARE in names:
                if len(names) > 1 or hedged[0][0]:
                    self.fail(where, f"'{DONT_CARE}' cannot be combined with other labels or hedges")
                    ok = False
                continue
            terms = self.spec.inputs[variable].terms
            for k, label in enumerate(names):
                if label not in terms:
                    at = where if isinstance(labels, str) else where + (k,)
                    self.fail(at, f"unknown term '{label}' of input '{variable}'{did_you_mean(label, terms)}; terms are {one_of(terms)}")
                    ok = False
            hedges = tuple(h for h, _ in hedged)
            if len(set(hedged)) != len(hedged):
                self.fail(where, f"a label is repeated in {list(written)}")
                ok = False
            clauses.append(Clause(variable, names, hedges if any(hedges) else ()))
        return tuple(clauses) if ok else None

    # -- consequents -------------------------------------------------------------
    def _consequent(self, path: PathKey, output: str, value: Any) -> Consequent | None:
        if output not in self.spec.outputs:
            self.fail(path, f"unknown output '{output}'{did_you_mean(output, self.spec.outputs)}", key=True)
            return None
        if self.spec.type == "mamdani":
            terms = self.spec.outputs[output].terms or {}
            if not isinstance(value, str) or value not in terms:
                self.fail(path, f"a Mamdani consequent must name a term of '{output}': {one_of(terms)}; got {value!r}{did_you_mean(str(value), terms)}")
                return None
            return value
        if isinstance(value, str) and looks_numeric(value):
            if not math.isfinite(float(value)):
                self.fail(path, f"{shorten(repr(value))} is not a finite number (a consequent must be one)")
            else:
                self.fail(path, f"a number written as a string ({value!r}); write it without quotes")
            return None
        try:
            return expressions.bind(expressions.parse(value), self.constants, self.variables)
        except expressions.ExpressionError as exc:
            self.fail(path, f"in consequent {shorten(repr(value))}: {exc}")
            return None

    def _rule(self, path: PathKey, antecedent: Mapping[str, Any] | str, then: Mapping[str, Any], weight: float, origin: str) -> Rule | None:
        condition = None
        if isinstance(antecedent, str):
            written = self._condition(path + ("if",), antecedent)
            clauses = None if written is None else as_clauses(written)
            if written is not None and clauses is None:
                condition, clauses = written, ()
        else:
            clauses = self._clauses({v: path + ("if", v) for v in antecedent}, antecedent)
        consequents = {out: self._consequent(path + ("then", out), out, value) for out, value in then.items()}
        if clauses is None or any(c is None for c in consequents.values()):
            return None
        return Rule(clauses, consequents, weight, origin, self.doc.location(path), condition)  # type: ignore[arg-type]

    def _condition(self, path: PathKey, text: str) -> Condition | Clause | None:
        """The text form of an antecedent, checked against the inputs and their terms."""
        try:
            tree = parse_condition(text)
        except ConditionError as exc:
            self.fail_in_text(path, text, exc.offset, f"in condition {shorten(repr(text))}: {exc.message} (at character {exc.offset + 1})")
            return None
        before = len(self.problems)
        built = self._condition_tree(path, text, tree)
        return built if len(self.problems) == before else None

    def _condition_tree(self, path: PathKey, text: str, tree: Any) -> Condition | Clause:
        if not isinstance(tree, Proposition):
            return Condition(tree[0], tuple(self._condition_tree(path, text, part) for part in tree[1]))
        where = f"in condition {shorten(repr(text))}"
        if tree.variable not in self.spec.inputs:
            kind = "a signal (a crisp value for consequents), not a fuzzified input" if tree.variable in self.spec.signals \
                else f"not an input{did_you_mean(tree.variable, self.spec.inputs)}"
            self.fail_in_text(path, text, tree.offset, f"{where}: '{tree.variable}' is {kind} (at character {tree.offset + 1})")
        elif tree.label is not None and tree.label not in self.spec.inputs[tree.variable].terms:
            terms = self.spec.inputs[tree.variable].terms
            self.fail_in_text(path, text, tree.label_offset,
                              f"{where}: unknown term '{tree.label}' of input '{tree.variable}'{did_you_mean(tree.label, terms)}; "
                              f"terms are {one_of(terms)} (at character {tree.label_offset + 1})")
        if tree.label is None:
            return Clause(tree.variable, ())
        return Clause(tree.variable, (tree.label,), (tree.hedges,) if tree.hedges else ())

    # -- tables ------------------------------------------------------------------
    def _table(self, path: PathKey, table: TableSpec) -> list[Rule]:
        column_input = table.columns.input
        if column_input not in self.spec.inputs:
            self.fail(path + ("columns", "input"), f"unknown input '{column_input}'{did_you_mean(column_input, self.spec.inputs)}")
            return []
        if table.output not in self.spec.outputs:
            self.fail(path + ("output",), f"unknown output '{table.output}'{did_you_mean(table.output, self.spec.outputs)}")
            return []
        columns = table.columns.terms
        known = self.spec.inputs[column_input].terms
        bad = [k for k, term in enumerate(columns) if term not in known]
        for k in bad:
            self.fail(path + ("columns", "terms", k), f"unknown term '{columns[k]}' of input '{column_input}'{did_you_mean(columns[k], known)}; terms are {one_of(known)}")
        if len(set(columns)) != len(columns):
            self.fail(path + ("columns", "terms"), f"a column is repeated in {columns}")
            return []
        if column_input in table.given:
            self.fail(path + ("given", column_input), f"'{column_input}' is the column input; it cannot also be in 'given'", key=True)
            return []
        if bad:
            return []
        rules = []
        for j, row in enumerate(table.rows):
            rules.extend(self._table_row(path, table, j, row.when, row.cells))
        return rules

    def _table_row(self, table_path: PathKey, table: TableSpec, j: int, when: Mapping[str, Any], cells: Mapping[str, Any]) -> list[Rule]:
        row_path = table_path + ("rows", j)
        columns = table.columns.terms
        column_input = table.columns.input
        for variable in when:
            if variable == column_input or variable in table.given:
                self.fail(row_path + ("when", variable), f"'{variable}' is already fixed by the table's {'columns' if variable == column_input else 'given'}", key=True)
                return []
        missing = [c for c in columns if c not in cells]
        extra = [c for c in cells if c not in columns]
        for c in extra:
            self.fail(row_path + ("cells", c), f"cell '{c}' is not a column of table '{table.name}'{did_you_mean(c, columns)}; columns are {one_of(columns)}", key=True)
        if missing:
            self.fail(row_path + ("cells",), f"row {j + 1} of table '{table.name}' has no cell for column(s) {', '.join(missing)}")
        if missing or extra:
            return []
        paths = {v: table_path + ("given", v) for v in table.given} | {v: row_path + ("when", v) for v in when}
        shared = self._clauses(paths, {**table.given, **when})
        if shared is None:
            return []
        row_text = ", ".join(f"{k}={v if isinstance(v, str) else '|'.join(v)}" for k, v in when.items()) or "all"
        rules = []
        for column in columns:
            consequent = self._consequent(row_path + ("cells", column), table.output, cells[column])
            if consequent is None:
                continue
            clauses = shared + (Clause(column_input, (column,)),)
            origin = f"{table.name} row {j + 1} ({row_text}), column {column}"
            rules.append(Rule(clauses, {table.output: consequent}, table.weight, origin, self.doc.location(row_path + ("cells", column))))
        return rules


def _column_in(where: Location, text: str, offset: int) -> Location:
    """``where`` moved ``offset`` characters into ``text``, if the line there holds it
    plainly or in quotes (no escapes before the offset); else ``where`` unchanged."""
    if where.line is None or where.column is None or not Path(where.file).is_file():
        return where
    try:
        line = Path(where.file).read_text(encoding="utf-8").splitlines()[where.line - 1]
    except (OSError, UnicodeDecodeError, IndexError):
        return where
    start = where.column - 1
    if line[start:start + len(text)] == text:
        return Location(where.file, where.line, where.column + offset)
    if line[start:start + 1] in ("'", '"') and line[start + 1:start + 1 + len(text)] == text:
        return Location(where.file, where.line, where.column + 1 + offset)
    return where
