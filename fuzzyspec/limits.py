"""The limits of the rule-file language (docs/rule-files.md, "Limits").

Each is far above what a real file needs (the shipped files stay below a hundredth of
every one) and low enough that a hostile file is refused, with its place, in
milliseconds and a bounded amount of memory — before the part that would be costly is
built. The YAML limits hold for every file read through :mod:`fuzzyspec.source`
(rule files, hierarchies, scenarios, worlds).
"""

from __future__ import annotations

# -- any YAML file -------------------------------------------------------------------
MAX_FILE_BYTES = 2 * 1024 * 1024     # read no further; a rule file is a few kB
MAX_YAML_DEPTH = 64                  # mappings and lists nested inside one another
MAX_YAML_VALUES = 200_000            # values and collections, counted after aliases expand

# -- rule files --------------------------------------------------------------------------
MAX_TERMS = 100                      # terms of one input or output
MAX_RULES = 50_000                   # rules, after the tables are expanded (a test grid of 3⁸ cells is 6,561)
MAX_EXPRESSION_DEPTH = 100           # brackets, signs, calls and operators inside one another
MAX_EXPRESSION_NODES = 1_000         # numbers, names, operators and calls in one consequent
MAX_CONDITION_DEPTH = 100            # brackets and 'not'/'and'/'or' inside one another
MAX_EXACT_OVERLAP = 8                # terms of a Mamdani output overlapping at one point (exact centroid)
MAX_MAMDANI_SAMPLES = 10_000_000     # (rules or terms) × resolution of one Mamdani output


def shorten(text: str, width: int = 60) -> str:
    """``text`` cut to ``width`` characters with an ellipsis, for quoting in a message."""
    return text if len(text) <= width else text[: width - 1] + "…"
