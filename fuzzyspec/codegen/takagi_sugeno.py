"""A Takagi–Sugeno output in C: its consequent tables and the weighted (circular) mean.

The sums run rule after rule in the engine's order (list-form rules, then the tables in
file order, each row by row), so for constant consequents the C gives the bits of
:class:`fuzzyspec.output_plans.TakagiSugenoPlan` (the engine's sparse path only leaves
out exact zeros).
"""

from __future__ import annotations

import math

from ..rules import Rule
from .c_text import Code, ascii_text
from .context import Context, aligned_rows, text_table
from .layout import ListRule, TableBlock
from .errors import refuse
from .rule_walk import RuleWalk

# How the rules' consequents combine: sum / total (the default), or the sum alone
# (fuzzylite's WeightedSum, MATLAB's wtsum); a circular output is always the circular mean.
METHODS = {"weighted_average": "weighted mean", "weighted_sum": "weighted sum"}


class TakagiSugenoOutput(RuleWalk):
    def __init__(self, ctx: Context, name: str):
        super().__init__(ctx, name)
        spec = ctx.layout.fis.spec.outputs[name]
        self.spec = spec
        self.turn = 2.0 * math.pi / spec.circular.period if spec.circular else None
        self.function = f"{ctx.prefix}_output_{name}"
        self.uses_expressions = False
        self.method = getattr(spec.defuzzifier, "method", None) or "weighted_average"
        if self.method not in METHODS:  # the language may give T-S outputs other means
            refuse(ctx.locate("outputs", name, "defuzzifier", "method"), f"codegen cannot emit the Takagi-Sugeno "
                                                                         f"method '{self.method}' yet")

    # -- consequent data ----------------------------------------------------------------------
    def _value(self, rule: Rule) -> tuple[float, int]:
        """(constant value, -1) or (0, expression id) of ``rule``'s consequent for this output."""
        consequent = rule.consequents[self.name]
        if consequent.constant_value is not None:  # type: ignore[union-attr]
            return float(consequent.constant_value), -1  # type: ignore[union-attr]
        self.uses_expressions = True
        return 0.0, self.ctx.expression_id(consequent, self.ctx.rule_where(rule))  # type: ignore[arg-type]

    def _cell_text(self, value: float, expr: int) -> str:
        return self.ctx.lit(value) if expr < 0 else f"{self.ctx.lit(0.0)} /* e[{expr}] */"

    def _list_data(self) -> list[str]:
        ctx = self.ctx
        values = [self._value(r.rule) for r in self.list_rules]
        lines = [f"/* Consequents of {self.name} in the list-form rules ('rules:' in the file). */"]
        lines += self.list_index_array()
        self._emit_values(lines, self.list_base, [v for v, _ in values], [e for _, e in values],
                          [ctx.rule_note(r.index, r.rule) for r in self.list_rules])
        return lines

    def _emit_values(self, lines: list[str], base: str, values: list[float], exprs: list[int], notes: list[str]) -> None:
        ctx = self.ctx
        for suffix, transform in self._columns():
            code = Code().open(f"static const {ctx.real} {base}{suffix}[{len(values)}] =")
            for v, e, note in zip(values, exprs, notes):
                code(f"{self._cell_text(transform(v), e)},  /* {ascii_text(note)} */")
            lines += code.close(";").lines
        if any(e >= 0 for e in exprs):
            code = Code().open(f"static const {self._index_type} {base}_expr[{len(values)}] =")
            code(", ".join(str(e) for e in exprs))
            lines += code.close(";").lines

    @property
    def _index_type(self) -> str:
        """Holds -1 and every expression's number (a table may have hundreds)."""
        return "signed char" if len(self.ctx.expressions) <= 127 else ("short" if len(self.ctx.expressions) <= 32767 else "int")

    def _columns(self):
        """The arrays kept per consequent: the value, or its sine and cosine (circular; the
        angles themselves are then written in a comment above them)."""
        if self.turn is None:
            return [("", lambda v: v)]
        turn = self.turn
        return [("_sin", lambda v: math.sin(v * turn)), ("_cos", lambda v: math.cos(v * turn))]

    def _table_data(self, table: TableBlock) -> list[str]:
        ctx = self.ctx
        name = ctx.table_name(table)
        spec = table.spec
        columns = spec.columns
        unit = f" [{self.spec.unit}]" if self.spec.unit else ""
        lines = [f"/* {spec.name} ({ctx.table_where(table)}) -> {self.name}{unit}.",
                 f" * Rule (row r, column c): (row antecedent r) AND ({columns.input} is column c), "
                 f"weight {spec.weight:g}; cell = its consequent. */"]
        lines += self.antecedent_data(table)
        cells = [[self._value(rule) for rule in row] for row in table.rules]
        if self.turn is not None:
            rows = [[ctx.lit(v) if e < 0 else f"e[{e}]" for v, e in row] for row in cells]
            lines.append(f"/* {spec.name}, the angles{unit} (the arrays below keep their sine and cosine):")
            lines += [" * " + line for line in text_table(list(columns.terms), rows, list(table.row_texts))]
            lines.append(" */")
        for suffix, transform in self._columns():
            rows = [[self._cell_text(transform(v), e) for v, e in row] for row in cells]
            lines.append(f"static const {ctx.real} {name}{suffix}[{len(rows)}][{len(columns.terms)}] = {{")
            lines += aligned_rows(list(columns.terms), rows, list(table.row_texts))
            lines.append("};")
        if any(e >= 0 for row in cells for _, e in row):
            lines.append(f"static const {self._index_type} {name}_expr[{len(cells)}][{len(columns.terms)}] = {{")
            lines += aligned_rows(list(columns.terms), [[str(e) for _, e in row] for row in cells], list(table.row_texts))
            lines.append("};")
        return lines

    # -- the function -----------------------------------------------------------------------
    def emit(self) -> None:
        ctx = self.ctx
        for part in ([self._list_data()] if self.uses_list else []) + [self._table_data(t) for t in self.tables]:
            ctx.data.append("\n".join(part))
        body = Code(level=1)
        r, z = ctx.real, ctx.lit(0.0)
        sums = ["total", "ys", "xs"] if self.turn is not None else ["total", "sum"]
        body(f"{r} {', '.join(f'{s} = {z}' for s in sums)};")
        body(f"{r} w;")
        self.declarations(body)
        if self._expression_cells():
            body("int x;")
        self.walk(body)
        self._tail(body)
        params = ([f"const {r} *mu"] if self.uses_mu else [])
        if self.uses_list:
            params.append(f"const {r} *w_rule")
        if self.uses_expressions:
            params += [f"const {r} *e_sin", f"const {r} *e_cos"] if self.turn is not None else [f"const {r} *e"]
        params.append(f"{r} *value")
        kind = "weighted circular mean" if self.turn is not None else METHODS[self.method]
        clip = f", clipped to [{self.spec.range.min:g}, {self.spec.range.max:g}]" if self.spec.range else ""
        head = [f"/* {self.name}{' [' + self.spec.unit + ']' if self.spec.unit else ''}: the {kind} of the "
                f"consequents{clip}; 0 when no rule fired, -1 when it is not a finite number, else 1. */",
                f"static int {self.function}({', '.join(params)})", "{"]
        ctx.functions.append("\n".join(head + body.lines + ["}"]))

    def _accumulate(self, code: Code, value: str, sine: str, cosine: str) -> None:
        # A rule that does not fire adds nothing (its consequent may be inf or NaN there, as
        # 1/x at x = 0); skipping it changes no bit of the sums (they only gain exact zeros).
        guard = "if (w != 0) " if self.uses_expressions else ""
        if self.turn is None:
            code(f"{guard}{{ total += w; sum += w * {value}; }}" if guard else "total += w;", *([] if guard else [f"sum += w * {value};"]))
        else:
            code(f"{guard}{{ total += w; ys += w * {sine}; xs += w * {cosine}; }}" if guard else "total += w;",
                 *([] if guard else [f"ys += w * {sine};", f"xs += w * {cosine};"]))

    def _pick(self, base: str, index: str, has_expr: bool) -> tuple[str, str, str]:
        """C for the consequent (and its sine, cosine) at ``base[index]``."""
        if not has_expr:
            return f"{base}{index}", f"{base}_sin{index}", f"{base}_cos{index}"
        pick = lambda arr, e: f"((x = {base}_expr{index}) < 0 ? {arr}{index} : {e}[x])"  # noqa: E731
        return pick(base, "e"), pick(f"{base}_sin", "e_sin"), pick(f"{base}_cos", "e_cos")

    def _expression_cells(self) -> bool:
        """Whether an array of this output holds an expression cell (read through ``x``)."""
        lists = self.uses_list and any(r.rule.consequents[self.name].constant_value is None  # type: ignore[union-attr]
                                       for r in self.list_rules)
        return lists or any(c.constant_value is None for t in self.tables for row in t.cells for c in row)  # type: ignore[union-attr]

    def straight_rule(self, code: Code, rule: ListRule, j: int) -> None:
        value, expr = self._value(rule.rule)
        if expr >= 0:
            self._accumulate(code, f"e[{expr}]", f"e_sin[{expr}]", f"e_cos[{expr}]")
        elif self.turn is not None:
            n = self.ctx.numbers
            self._accumulate(code, "", n.operand(math.sin(value * self.turn)), n.operand(math.cos(value * self.turn)))
        else:
            self._accumulate(code, self.ctx.numbers.operand(value), "", "")

    def list_rule(self, code: Code) -> None:
        has_expr = any(r.rule.consequents[self.name].constant_value is None for r in self.list_rules)  # type: ignore[union-attr]
        self._accumulate(code, *self._pick(self.list_base, "[j]", has_expr))

    def cell(self, code: Code, table: TableBlock, offset: int) -> None:
        has_expr = any(c.constant_value is None for row in table.cells for c in row)  # type: ignore[union-attr]
        self._accumulate(code, *self._pick(self.ctx.table_name(table), "[r][c]", has_expr))

    def _tail(self, code: Code) -> None:
        ctx = self.ctx
        code("if (total != total) return -1;  /* a NaN firing strength */", "if (!(total > 0)) return 0;")
        if self.turn is None:
            code("w = sum / total;" if self.method == "weighted_average" else "w = sum;  /* weighted_sum: no division */")
        else:
            code(f"w = {ctx.helpers.need_math('atan2')}(ys, xs) / {ctx.lit(self.turn)};")
        code("if (w - w != 0) return -1;  /* a rule fired with a consequent that is not finite, or the sum overflowed */")
        if self.spec.range is not None:
            lo, hi = ctx.lit(self.spec.range.min), ctx.lit(self.spec.range.max)
            code(f"w = w < {lo} ? {lo} : (w > {hi} ? {hi} : w);")
        code("*value = w;", "return 1;")
