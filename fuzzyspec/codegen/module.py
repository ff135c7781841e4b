"""One rule file → ``PREFIX.h`` and ``PREFIX.c``: dependency-free C99.

The source holds, in order: the banner (file, sha256, fuzzy-diag version), the
membership slots, the file's tables as commented const arrays, the helpers it uses,
one function per output, then ``PREFIX_evaluate``. No heap, no static state, no libc
beyond <math.h>, and that only where a term, a circular output or ``wrap`` needs it.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from ..inference import FuzzySystem
from ..spec import InputSpec
from .c_text import IDENTIFIER, Code, Numbers, Precision, ascii_text, block_comment, c_name, C_KEYWORDS
from .context import Context
from .errors import Locator, refuse
from .helpers import Helpers
from .layout import build_layout
from . import curved_shapes  # noqa: F401 - registers the curved shapes and points with .shapes
from .mamdani import MamdaniOutput
from .norms_c import S_NORMS, T_NORMS, hedged
from .shapes import membership
from .takagi_sugeno import TakagiSugenoOutput
# Error codes: kind in the low 4 bits, the input/signal (or output) index above.
ERROR_KINDS = {
    "NAN": (1, "an input or signal is NaN, or a circular input is infinite"),
    "OUT_OF_RANGE": (2, "an input is outside its range and the file says on_out_of_range: error"),
    "NO_RULE_FIRED": (3, "no rule fired for an output whose on_no_rule_fired is error"),
    "NOT_FINITE": (4, "a rule fired with a consequent that is not a finite number, an output overflowed, or rules fired but left an empty set"),
}


@dataclass(frozen=True)
class GeneratedC:
    prefix: str
    precision: Precision
    header_name: str
    header: str
    source_name: str
    source: str
    inputs: tuple[str, ...]      # rule-file names of the fields of PREFIX_inputs (inputs, then signals)
    outputs: tuple[str, ...]     # fields of PREFIX_outputs
    math_functions: frozenset[str]


def package_version() -> str:
    try:
        from importlib.metadata import version

        return version("fuzzy-diag")
    except Exception:  # noqa: BLE001 - not installed: the source tree's own number
        from .. import __version__

        return __version__


def file_digest(source: str) -> str | None:
    path = Path(source)
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else None


def check_prefix(prefix: str) -> str:
    if not IDENTIFIER.match(prefix) or prefix in C_KEYWORDS:
        raise ValueError(f"--prefix '{prefix}' is not a C identifier (letters, digits, _; not a keyword)")
    return prefix


def generate_c(fis: FuzzySystem, *, prefix: str | None = None, precision: Precision = "double") -> GeneratedC:
    """Generate C for one compiled rule file; a refusal names the place in the file."""
    prefix = check_prefix(prefix or fis.name)
    locate = Locator(fis.source)
    _check_operators(fis, locate)
    numbers = Numbers(precision)
    helpers = Helpers(prefix, numbers)
    layout = build_layout(fis, prefix, locate)
    variables = {name: f"x_{c_name(name)}" for name in fis.input_names}
    variables.update({name: f"in->{c_name(name)}" for name in fis.signal_names})
    ctx = Context(prefix, numbers, helpers, layout, locate, variables)
    outputs = [(TakagiSugenoOutput if fis.type == "takagi_sugeno" else MamdaniOutput)(ctx, o) for o in fis.output_names]
    for output in outputs:
        output.emit()
    evaluate = _evaluate(ctx, outputs)
    header = _header(ctx)
    source = _source(ctx, evaluate)
    return GeneratedC(prefix, precision, f"{prefix}.h", header, f"{prefix}.c", source,
                      fis.input_names + fis.signal_names, fis.output_names, frozenset(helpers.math_functions))


def _check_operators(fis: FuzzySystem, locate: Locator) -> None:
    ops = fis.spec.operators
    if fis.spec.and_operator not in T_NORMS:
        refuse(locate("operators", "and"), f"codegen cannot emit the AND operator '{fis.spec.and_operator}' yet; "
                                           f"it knows {', '.join(T_NORMS)}")
    if ops.or_ not in S_NORMS:
        refuse(locate("operators", "or"), f"codegen cannot emit the OR operator '{ops.or_}' yet; it knows {', '.join(S_NORMS)}")
    if fis.spec.on_out_of_range not in OUT_OF_RANGE:
        refuse(locate("on_out_of_range"), f"codegen cannot emit on_out_of_range '{fis.spec.on_out_of_range}' yet")
    for name in fis.output_names:
        action = fis.spec.no_rule_fired(name).action
        if action not in NO_RULE_FIRED:
            refuse(locate("outputs", name), f"codegen cannot emit on_no_rule_fired '{action}' yet")
    _check_known_fields(fis, locate)


# The schema fields the generator knows: any other field set to something other than its
# default is a feature of the language it has not learnt, refused rather than ignored.
OUT_OF_RANGE = ("clip", "error", "extrapolate")
NO_RULE_FIRED = ("default", "hold", "error")
_KNOWN_FIELDS = {
    "RuleFile": {"schema_version", "name", "description", "type", "operators", "on_no_rule_fired", "on_out_of_range",
                 "constants", "inputs", "signals", "outputs", "rules", "tables", "surfaces"},
    "Operators": {"and_", "or_", "implication", "aggregation"},
    "InputSpec": {"description", "unit", "range", "circular", "terms"},
    "OutputSpec": {"description", "unit", "range", "circular", "on_no_rule_fired", "terms", "defuzzifier"},
    "Defuzzifier": {"method", "resolution", "exact"},
}


def _check_known_fields(fis: FuzzySystem, locate: Locator) -> None:
    spec = fis.spec
    models = [((), spec), (("operators",), spec.operators)]
    models += [(("inputs", n), i) for n, i in spec.inputs.items()]
    models += [(("outputs", n), o) for n, o in spec.outputs.items()]
    models += [(("outputs", n, "defuzzifier"), o.defuzzifier) for n, o in spec.outputs.items() if o.defuzzifier]
    for path, model in models:
        known = _KNOWN_FIELDS.get(type(model).__name__, set())
        for name, info in type(model).model_fields.items():
            if name not in known and getattr(model, name) != info.get_default(call_default_factory=True):
                refuse(locate(*path, info.alias or name), f"codegen cannot emit '{info.alias or name}' yet")


# -- the header ----------------------------------------------------------------------------------
def _banner(ctx: Context) -> list[str]:
    fis = ctx.layout.fis
    digest = file_digest(fis.source)
    kind = "Takagi-Sugeno" if fis.type == "takagi_sugeno" else "Mamdani"
    lines = [f"{fis.name}: {kind}, {len(fis.input_names)} inputs, {len(fis.signal_names)} signals, "
             f"{len(fis.output_names)} outputs, {len(fis.rules)} rules.",
             f"Generated by fuzzy-diag {package_version()} (fuzzy-diag codegen --to c, {ctx.numbers.precision}) from "
             f"{Path(fis.source).name}, sha256 {digest or '(not a file)'}. Regenerate rather than edit.",
             ""]
    if fis.spec.description:
        lines += [fis.spec.description.strip(), ""]
    return lines


def _header(ctx: Context) -> str:
    fis, p = ctx.layout.fis, ctx.prefix
    guard = f"{p.upper()}_H"
    code = Code()
    code.extend(block_comment(_banner(ctx) + [
        f"Call {p}_evaluate(&in, &out): it returns {p.upper()}_OK (0) and fills out, or an error code.",
        f"An output whose file says on_no_rule_fired: hold keeps the value out already holds: give the "
        f"same out to every call and set it up once with {p}_reset(&out).",
    ]))
    code(f"#ifndef {guard}", f"#define {guard}", "", "#ifdef __cplusplus", 'extern "C" {', "#endif", "")
    code(f"typedef {ctx.numbers.real} {p}_real;", "")
    code("/* Inputs (fuzzified; clipped or wrapped into their range) and signals (crisp values the",
         " * consequents use), in the order of the rule file. */")
    code.open("typedef struct")
    for name, spec in fis.spec.inputs.items():
        code(f"{p}_real {c_name(name)};  /* {ascii_text(_describe_input(spec))} */")
    for name, spec in fis.spec.signals.items():
        code(f"{p}_real {c_name(name)};  /* signal{', ' + ascii_text(spec.unit) if spec.unit else ''} */")
    code.close(f" {p}_inputs;")
    code("")
    code.open("typedef struct")
    for name in fis.output_names:
        code(f"{p}_real {c_name(name)};  /* {ascii_text(_describe_output(fis, name))} */")
    code.close(f" {p}_outputs;")
    code("", f"/* Return codes: {p.upper()}_OK, or an error kind (low 4 bits) with the index of the input",
         f" * or signal (kinds 1, 2) or output (kind 3) above it: kind | (index << 4). */", f"#define {p.upper()}_OK 0")
    for kind, (number, meaning) in ERROR_KINDS.items():
        code(f"#define {p.upper()}_ERR_{kind} {number}  /* {meaning} */")
    code(f"#define {p.upper()}_ERROR_KIND(code) ((code) & 15)", f"#define {p.upper()}_ERROR_INDEX(code) ((code) >> 4)")
    for k, name in enumerate(fis.input_names + fis.signal_names):
        code(f"#define {p.upper()}_INDEX_{c_name(name)} {k}")
    for k, name in enumerate(fis.output_names):
        code(f"#define {p.upper()}_OUTPUT_{c_name(name)} {k}")
    code("", f"int {p}_evaluate(const {p}_inputs *in, {p}_outputs *out);",
         f"/* Every output to the value it has before the first evaluation (hold starts from it). */",
         f"void {p}_reset({p}_outputs *out);", "", "#ifdef __cplusplus", "}", "#endif", "", f"#endif /* {guard} */")
    return code.text()


def _describe_input(spec: InputSpec) -> str:
    unit = f"{spec.unit}, " if spec.unit else ""
    circular = f", circular (period {spec.circular.period:g})" if spec.circular else ""
    return f"input, {unit}[{spec.range.min:g}, {spec.range.max:g}]{circular}"


def _describe_output(fis: FuzzySystem, name: str) -> str:
    spec = fis.spec.outputs[name]
    policy = fis.spec.no_rule_fired(name)
    parts = [spec.unit] if spec.unit else []
    if spec.range is not None:
        parts.append(f"[{spec.range.min:g}, {spec.range.max:g}]")
    if spec.circular:
        parts.append(f"circular (period {spec.circular.period:g})")
    fallback = {"default": f"{policy.fallback:g}", "hold": "keeps its value", "error": "error"}[policy.action]
    parts.append(f"no rule fired: {fallback}")
    return ", ".join(parts)


# -- the source ----------------------------------------------------------------------------------
def _source(ctx: Context, evaluate: str) -> str:
    layout, p = ctx.layout, ctx.prefix
    code = Code()
    code.extend(block_comment(_banner(ctx)[:2]))
    code(f'#include "{p}.h"')
    if ctx.helpers.math_functions:
        code(f"#include <math.h>  /* {', '.join(sorted(ctx.numbers.math(f) for f in ctx.helpers.math_functions))} */")
    code("", "/* The membership array: one slot per term of every input, a slot holding 1, then one per",
         " * hedged label, OR of labels and node of a condition tree that a rule uses. */")
    code.open("enum")
    for name, note in zip(layout.slot_names, layout.slot_comments):
        code(f"{name},  /* {ascii_text(note)} */")
    code(f"{p.upper()}_SLOTS")
    code.close(";")
    if layout.list_rules and not ctx.straight_list:
        code("", *_list_rule_data(ctx))
    for part in ctx.data:
        code("", *part.split("\n"))
    for table in ctx.helpers.tables.values():
        code("", *table.split("\n"))
    for helper in ctx.helpers.definitions():
        code("", *helper.split("\n"))
    for function in ctx.functions:
        code("", *function.split("\n"))
    code("", *evaluate.split("\n"))
    code("", f"void {p}_reset({p}_outputs *out)", "{")
    for name in layout.fis.output_names:
        code(f"    out->{c_name(name)} = {ctx.lit(layout.fis.spec.no_rule_fired(name).fallback)};")
    code("}")
    return code.text()


def _list_rule_data(ctx: Context) -> list[str]:
    layout, p = ctx.layout, ctx.prefix
    lines = ["/* The list-form rules ('rules:' in the file): the slots their clauses AND together. */"]
    notes = [ctx.rule_note(r.index, r.rule) for r in layout.list_rules]
    lines += ctx.slot_array(f"{p}_rules", [r.slots for r in layout.list_rules], notes, ctx.padded_width)
    if any(r.rule.weight != 1.0 for r in layout.list_rules):
        code = Code().open(f"static const {ctx.real} {p}_rule_weights[{len(layout.list_rules)}] =")
        code(", ".join(ctx.lit(r.rule.weight) for r in layout.list_rules))
        lines += code.close(";").lines
    return lines


def _evaluate(ctx: Context, outputs: list) -> str:
    fis, layout, p, n = ctx.layout.fis, ctx.layout, ctx.prefix, ctx.numbers
    P = p.upper()
    r = ctx.real
    body = Code(level=1)
    body(f"{r} mu[{P}_SLOTS];", f"{r} value;", "int fired;")
    body(f"{r} {', '.join(ctx.variables[i] for i in fis.input_names)};")
    circular_expr = [o for o in outputs if getattr(o, "turn", None) and o.uses_expressions]
    table_lists = bool(layout.list_rules) and not ctx.straight_list
    if table_lists:
        body(f"{r} w_rule[{len(layout.list_rules)}];")
    if table_lists or (ctx.expressions and circular_expr):
        body("int k;")
    if ctx.expressions:
        body(f"{r} e[{len(ctx.expressions)}];")
        for o in circular_expr:
            body(f"{r} e_sin_{o.name}[{len(ctx.expressions)}], e_cos_{o.name}[{len(ctx.expressions)}];")
    names = fis.input_names + fis.signal_names
    body("", "/* Every input and signal must be a number (NaN is refused, as by the engine). */")
    for k, name in enumerate(names):
        field = f"in->{c_name(name)}"
        body(f"if ({field} != {field}) return {P}_ERR_NAN | ({k} << 4);")
    for k, spec_input in enumerate(layout.inputs):
        body("")
        _read_input(ctx, body, k, spec_input)
    body(f"mu[{P}_ONE] = {n.literal(1.0)};")
    if layout.derived:
        body("", "/* Hedged labels, ORs of labels and the nodes of conditions written as trees, each once. */")
    for k, item in enumerate(layout.derived):
        slot = layout.one_slot + 1 + k
        body(f"mu[{layout.slot_names[slot]}] = {_derived(ctx, item)};  /* {ascii_text(layout.slot_comments[slot])} */")
    if table_lists:
        weight = f" * {p}_rule_weights[k]" if any(x.rule.weight != 1.0 for x in layout.list_rules) else ""
        body("", "/* The list-form rules: strength = AND of the clauses (times the weight). */")
        body(f"for (k = 0; k < {len(layout.list_rules)}; k++) w_rule[k] = "
             f"{ctx.and_of([f'mu[{p}_rules[k][{j}]]' for j in range(ctx.padded_width)])}{weight};")
    if ctx.expressions:
        body("", "/* Consequent expressions, each distinct one once. */")
        for k, node in enumerate(ctx.expressions):
            body(f"e[{k}] = {ctx.expression_code(k)};  /* {ascii_text(node.text())} */")
        for o in circular_expr:
            sin, cos = ctx.helpers.need_math("sin"), ctx.helpers.need_math("cos")
            turn = n.literal(o.turn)
            body(f"for (k = 0; k < {len(ctx.expressions)}; k++) "
                 f"{{ e_sin_{o.name}[k] = {sin}(e[k] * {turn}); e_cos_{o.name}[k] = {cos}(e[k] * {turn}); }}")
    body("", "/* The outputs, in the order of the file. */")
    for k, o in enumerate(outputs):
        args = (["mu"] if o.uses_mu else []) + (["w_rule"] if o.uses_list else [])
        if getattr(o, "uses_expressions", False):
            args += [f"e_sin_{o.name}", f"e_cos_{o.name}"] if o in circular_expr else ["e"]
        _store_output(ctx, body, k, o.name, f"{o.function}({', '.join(args + ['&value'])})")
    body(f"return {P}_OK;")
    head = [f"int {p}_evaluate(const {p}_inputs *in, {p}_outputs *out)", "{"]
    return "\n".join(head + body.lines + ["}"])


def _read_input(ctx: Context, body: Code, k: int, i) -> None:
    n, P = ctx.numbers, ctx.prefix.upper()
    spec = i.spec
    x = ctx.variables[i.name]
    field = f"in->{c_name(i.name)}"
    lo, hi = n.literal(spec.range.min), n.literal(spec.range.max)
    unit = f" [{spec.unit}]" if spec.unit else ""
    if spec.circular is not None:
        period = n.literal(spec.circular.period)
        body(f"/* {ascii_text(i.name)}{ascii_text(unit)}: circular, read into [{spec.range.min:g}, "
             f"{spec.range.min + spec.circular.period:g}) */")
        body(f"if ({field} - {field} != 0) return {P}_ERR_NAN | ({k} << 4);  /* infinite */")
        body(f"{x} = {ctx.helpers('wrap_input')}({field}, {lo}, {period});")
    else:
        policy = ctx.layout.fis.spec.on_out_of_range
        outside = {"clip": "clipped", "error": "outside is an error", "extrapolate": "read as it is beyond"}[policy]
        body(f"/* {ascii_text(i.name)}{ascii_text(unit)}: range [{spec.range.min:g}, {spec.range.max:g}], {outside} */")
        body(f"{x} = {field};")
        if policy == "clip":
            body(f"if ({x} < {lo}) {x} = {lo}; else if ({x} > {hi}) {x} = {hi};")
        elif policy == "error":
            body(f"if ({x} < {lo} || {x} > {hi}) return {P}_ERR_OUT_OF_RANGE | ({k} << 4);")
    for s, (label, term, copies) in enumerate(zip(i.labels, i.terms, i.copies)):
        where = ctx.locate("inputs", i.name, "terms", label)
        text = membership(term, x, ctx.helpers, n, where)
        if spec.circular is not None:
            period = n.operand(spec.circular.period)
            for shifted, wanted in ((f"{x} + {period}", copies[0]), (f"{x} - {period}", copies[1])):
                if wanted:
                    text = f"{ctx.helpers('max2')}({text}, {membership(term, f'({shifted})', ctx.helpers, n, where)})"
        body(f"mu[{ctx.layout.slot_names[i.first_slot + s]}] = {text};")


def _derived(ctx: Context, item) -> str:
    kind, hedges, slots = item
    parts = [f"mu[{ctx.layout.slot_names[s]}]" for s in slots]
    if kind == "hedge":
        return hedged(hedges, parts[0], ctx.helpers)
    return ctx.and_of(parts) if kind == "and" else ctx.or_of(parts)


def _store_output(ctx: Context, body: Code, k: int, name: str, call: str) -> None:
    fis = ctx.layout.fis
    policy = fis.spec.no_rule_fired(name)
    field = f"out->{c_name(name)}"
    P = ctx.prefix.upper()
    # -1: not a finite number, or rules fired but their set is empty (fuzzyspec/finite.py): never a default
    body(f"fired = {call};", f"if (fired < 0) return {P}_ERR_NOT_FINITE | ({k} << 4);")
    call = "fired"
    if policy.action == "default":
        body(f"{field} = {call} ? value : {ctx.lit(policy.fallback)};")
    elif policy.action == "hold":
        body(f"if ({call}) {field} = value;  /* else hold: keep the last value */")
    else:
        body(f"if (!{call}) return {P}_ERR_NO_RULE_FIRED | ({k} << 4);", f"{field} = value;")

