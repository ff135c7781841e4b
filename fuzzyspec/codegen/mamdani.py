"""A Mamdani output in C: each rule's firing into its output term, then a defuzzifier.

With ``aggregation: max`` only the strongest firing of each output term matters (the
level α_t); with ``sum`` and ``probor`` every rule's firing is kept (the engine's
MamdaniPlan does the same). The defuzzifier is chosen as the engine chooses it (:mod:`.defuzzify_c`).
"""

from __future__ import annotations

from ..terms import Term
from .c_text import Code, ascii_text
from .context import Context, aligned_rows
from .defuzzify_c import Defuzzifier, choose_defuzzifier
from .errors import refuse
from .layout import ListRule, TableBlock
from .rule_walk import RuleWalk

AGGREGATIONS = ("max", "sum", "probor")


class MamdaniOutput(RuleWalk):
    def __init__(self, ctx: Context, name: str):
        super().__init__(ctx, name)
        fis = ctx.layout.fis
        self.spec = fis.spec.outputs[name]
        self.labels = list(self.spec.terms or {})
        self.terms: list[Term] = list((self.spec.terms or {}).values())
        self.function = f"{ctx.prefix}_output_{name}"
        aggregation = fis.spec.operators.aggregation
        if aggregation not in AGGREGATIONS:
            refuse(ctx.locate("operators", "aggregation"), f"codegen cannot emit aggregation '{aggregation}' yet")
        self.by_rule = aggregation != "max"
        self.term_names = [self._term_name(label) for label in self.labels]
        self.n_rules = len(self.list_rules) + sum(len(t.row_slots) * len(t.column_slots) for t in self.tables)

    def _term_name(self, label: str) -> str:
        names = set(self.ctx.layout.slot_names)
        wanted = f"{self.ctx.prefix.upper()}_{self.name}_{label}"
        name, n = wanted, 2
        while name in names:
            name, n = f"{wanted}_{n}", n + 1
        return name

    # -- data ---------------------------------------------------------------------------------
    def _enum(self) -> str:
        code = Code()(f"/* The terms of output {self.name}. */").open("enum")
        code.extend(f"{n},  /* {ascii_text(t.text())} */" for n, t in zip(self.term_names, self.terms))
        code(f"{self.ctx.prefix.upper()}_{self.name}_TERMS")
        return "\n".join(code.close(";").lines)

    def _list_data(self) -> list[str]:
        ctx = self.ctx
        lines = [f"/* Output terms of {self.name} in the list-form rules ('rules:' in the file). */"]
        lines += self.list_index_array()
        code = Code().open(f"static const unsigned char {self.list_base}[{len(self.list_rules)}] =")
        for r in self.list_rules:
            term = self.term_names[self.labels.index(r.rule.consequents[self.name])]  # type: ignore[arg-type]
            code(f"{term},  /* {ascii_text(ctx.rule_note(r.index, r.rule))} */")
        lines += code.close(";").lines
        return lines

    def _table_data(self, table: TableBlock) -> list[str]:
        ctx = self.ctx
        name = ctx.table_name(table)
        columns = table.spec.columns
        lines = [f"/* {table.spec.name} ({ctx.table_where(table)}) -> {self.name}.",
                 f" * Rule (row r, column c): (row antecedent r) AND ({columns.input} is column c), "
                 f"weight {table.spec.weight:g}; cell = the output term it concludes. */"]
        lines += self.antecedent_data(table)
        rows = [[self.term_names[self.labels.index(c)] for c in row] for row in table.cells]  # type: ignore[arg-type]
        lines.append(f"static const unsigned char {name}[{len(rows)}][{len(columns.terms)}] = {{")
        lines += aligned_rows(list(columns.terms), rows, list(table.row_texts))
        lines.append("};")
        return lines

    # -- the function ---------------------------------------------------------------------------
    def emit(self) -> None:
        ctx = self.ctx
        ctx.data.append(self._enum())
        for part in ([self._list_data()] if self.uses_list else []) + [self._table_data(t) for t in self.tables]:
            ctx.data.append("\n".join(part))
        defuzzifier: Defuzzifier = choose_defuzzifier(ctx, self.name, self.terms, self.term_names, self.by_rule)
        defuzzifier.emit()
        r, z = ctx.real, ctx.lit(0.0)
        body = Code(level=1)
        n = self.n_rules if self.by_rule else len(self.terms)
        what = "firing of each of its rules" if self.by_rule else "strongest firing of the rules concluding each term"
        body(f"{r} level[{n}] = {{ {', '.join([z] * n)} }};  /* the {what} */")
        if self.by_rule:
            body(f"unsigned char term[{n}] = {{ 0 }};  /* the output term of each rule */")
        body(f"{r} w;")
        self.declarations(body)
        self.walk(body)
        if self.by_rule:
            body(f"w = {z};", "{", "    int k;", f"    for (k = 0; k < {n}; k++) w += level[k];", "}",
                 "if (w != w) return -1;  /* a NaN firing strength */", "if (!(w > 0)) return 0;")
        else:
            body("if (" + " || ".join(f"level[{t}] != level[{t}]" for t in range(n)) + ") return -1;  /* a NaN firing strength */",
                 "if (!(" + " || ".join(f"level[{t}] > 0" for t in range(n)) + ")) return 0;")
        body(f"return {defuzzifier.function}(level, {'term, ' if self.by_rule else ''}value);")
        params = ([f"const {r} *mu"] if self.uses_mu else []) + ([f"const {r} *w_rule"] if self.uses_list else []) + [f"{r} *value"]
        head = [f"/* {self.name}{' [' + self.spec.unit + ']' if self.spec.unit else ''}: Mamdani, "
                f"{defuzzifier.description}; 0 when no rule fired, -1 when rules fired but leave nothing to defuzzify, else 1. */",
                f"static int {self.function}({', '.join(params)})", "{"]
        ctx.functions.append("\n".join(head + body.lines + ["}"]))

    def _conclude(self, code: Code, term: str, slot: str) -> None:
        """Record firing ``w`` of a rule concluding ``term`` (by-rule: at position ``slot``)."""
        if self.by_rule:
            code(f"level[{slot}] = w;", f"term[{slot}] = {term};")
        else:
            code(f"if (w > level[{term}]) level[{term}] = w;")

    def straight_rule(self, code: Code, rule: ListRule, j: int) -> None:
        self._conclude(code, self.term_names[self.labels.index(rule.rule.consequents[self.name])], str(j))  # type: ignore[arg-type]

    def list_rule(self, code: Code) -> None:
        self._conclude(code, f"{self.list_base}[j]", "j")

    def cell(self, code: Code, table: TableBlock, offset: int) -> None:
        name = self.ctx.table_name(table)
        self._conclude(code, f"{name}[r][c]", f"{offset} + r * {len(table.column_slots)} + c")
