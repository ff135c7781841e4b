"""Flat index tables of a rule base, shared by the scalar and the batch fast paths.

Every term of every input gets one slot in a flat membership vector, in input order.
An antecedent clause with several labels (their OR) gets a derived slot after those,
computed once per evaluation however many rules use it. One more slot holds 1.0, so
that rules with fewer clauses can be padded to a rectangular index table (1.0 is
neutral for both product and min).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RuleTables:
    n_term_slots: int
    or_slots: tuple[tuple[int, ...], ...]     # term slots OR-ed into each derived slot
    rule_slots: tuple[tuple[int, ...], ...]   # per rule: the slots AND-ed (no padding)
    padded: np.ndarray                        # (n_rules, max clauses), padded with `one_slot`
    weights: tuple[float, ...]
    # Bitmasks over rules (bit k = rule k), for finding the rules that can fire:
    slot_rules: tuple[int, ...]               # per term slot: rules with a clause that includes the term
    free_rules: tuple[int, ...]               # per input: rules with no clause on it
    term_offsets: tuple[int, ...]             # first term slot of each input

    @property
    def one_slot(self) -> int:
        return self.n_term_slots + len(self.or_slots)

    @property
    def n_slots(self) -> int:
        return self.one_slot + 1

    @property
    def unweighted(self) -> bool:
        return all(w == 1.0 for w in self.weights)


def build_rule_tables(term_counts: list[int], clauses: list[tuple[tuple[int, tuple[int, ...]], ...]],
                      weights: list[float]) -> RuleTables:
    """``clauses[k]`` lists rule k's (input position, term positions) pairs."""
    offsets = [0]
    for n in term_counts:
        offsets.append(offsets[-1] + n)
    or_index: dict[tuple[int, ...], int] = {}
    rule_slots = []
    for rule in clauses:
        slots = []
        for position, terms in rule:
            flat = tuple(offsets[position] + t for t in terms)
            if len(flat) == 1:
                slots.append(flat[0])
            else:
                slots.append(offsets[-1] + or_index.setdefault(flat, len(or_index)))
        rule_slots.append(tuple(slots))
    slot_rules = [0] * offsets[-1]
    free_rules = [(1 << len(clauses)) - 1] * len(term_counts)
    for k, rule in enumerate(clauses):
        for position, terms in rule:
            free_rules[position] &= ~(1 << k)
            for t in terms:
                slot_rules[offsets[position] + t] |= 1 << k
    one = offsets[-1] + len(or_index)
    width = max([len(s) for s in rule_slots] + [1])
    padded = np.full((len(rule_slots), width), one, dtype=np.intp)
    for k, slots in enumerate(rule_slots):
        padded[k, :len(slots)] = slots
    return RuleTables(offsets[-1], tuple(or_index), tuple(rule_slots), padded, tuple(float(w) for w in weights),
                      tuple(slot_rules), tuple(free_rules), tuple(offsets[:-1]))
