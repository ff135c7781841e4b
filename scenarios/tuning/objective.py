"""The closed-loop objective: contacts first, then weighted terms from the run metrics.

Each run is reduced to a :class:`Record` (the few metrics the objective reads). Over a
suite of n worlds the objective is

    J = H · (S_max / w_min + 1) + S,

* H = Σ over worlds and contact kinds of weight × [that contact happened] (``collisions``);
* S = the mean over worlds of Σ weight × term, every term in [0, 1] per world, so
  0 ≤ S ≤ S_max = Σ of the term weights;
* w_min the smallest contact weight.

One more contact raises H by at least w_min, and so J by more than S_max, while no change
in the terms can lower S by more than S_max: a candidate with fewer (weighted) contacts
always wins, whatever it loses in distance, time or clearance. That is the lexicographic
order (contacts, then terms) as one number an evolutionary optimiser can rank. (A fixed
"large penalty" would have to be larger than any achievable term total anyway; this one is
exactly that bound.)

Terms (per world, each in [0, 1]; docs/tune.md): ``not_arrived``, ``not_clean`` (0 or 1);
``final_distance`` = min(d, cap_m) / cap_m; ``time`` = duration / time limit if arrived,
else 1; ``equipment_clearance`` / ``obstacle_clearance`` = how far the closest approach fell
short of ``margin_m``, as a fraction of it; ``mode_switches`` = min(n, cap) / cap;
``waiting`` = time stood for a moving obstacle / time limit.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Sequence

from ..world import World
from .tune_file import ObjectiveSpec, TermSpec


@dataclass(frozen=True)
class Record:
    """What the objective and the report read of one run (from its metrics.json)."""

    outcome: str
    clean_success: bool
    equipment_contact: bool
    obstacle_contact: bool
    final_fault_distance_m: float
    min_equipment_clearance_m: float
    min_obstacle_clearance_m: float | None
    duration_s: float
    time_limit_s: float
    mode_switches: int
    time_waiting_s: float

    @classmethod
    def of(cls, metrics: dict, world: World) -> "Record":
        return cls(metrics["outcome"], bool(metrics["clean_success"]), bool(metrics["equipment_contact"]),
                   bool(metrics["obstacle_contact"]), float(metrics["final_fault_distance_m"]),
                   float(metrics["min_equipment_clearance_m"]), metrics["min_obstacle_clearance_m"]["overall"],
                   float(metrics["duration_s"]), float(world.time_limit), int(metrics["mode_switches"]),
                   float(metrics["time_waiting_s"]))

    def as_dict(self) -> dict:
        return asdict(self)

    @property
    def arrived(self) -> bool:
        return self.outcome == "arrived"

    @property
    def collision(self) -> bool:
        return self.outcome == "collision"


def contact(record: Record, name: str) -> float:
    return float({"collision": record.collision, "equipment_contact": record.equipment_contact,
                  "obstacle_contact": record.obstacle_contact}[name])


def term_value(record: Record, term: TermSpec) -> float:
    """One term for one run, in [0, 1]."""
    m = term.metric
    if m == "not_arrived":
        return 0.0 if record.arrived else 1.0
    if m == "not_clean":
        return 0.0 if record.clean_success else 1.0
    if m == "final_distance":
        cap = term.option("cap_m")
        return min(record.final_fault_distance_m, cap) / cap
    if m == "time":
        return min(record.duration_s / record.time_limit_s, 1.0) if record.arrived else 1.0
    if m in ("equipment_clearance", "obstacle_clearance"):
        gap = record.min_equipment_clearance_m if m == "equipment_clearance" else record.min_obstacle_clearance_m
        margin = term.option("margin_m")
        return 0.0 if gap is None else min(max(margin - gap, 0.0) / margin, 1.0)
    if m == "mode_switches":
        cap = term.option("cap")
        return min(record.mode_switches, cap) / cap
    if m == "waiting":
        return min(record.time_waiting_s / record.time_limit_s, 1.0)
    raise ValueError(f"unknown metric {m}")  # pragma: no cover - the schema refuses it


@dataclass(frozen=True)
class Score:
    objective: float
    contacts: float     # H
    terms: float        # S

    def as_dict(self) -> dict:
        return asdict(self)


def contact_scale(spec: ObjectiveSpec) -> float:
    """What one unit of H costs: more than the whole term total can ever change."""
    s_max = sum(t.weight for t in spec.terms)
    return s_max / min(spec.collisions.values()) + 1.0


def score(records: Sequence[Record], spec: ObjectiveSpec) -> Score:
    if not records:
        raise ValueError("no runs to score")
    hard = sum(w * contact(r, name) for r in records for name, w in spec.collisions.items())
    soft = sum(t.weight * term_value(r, t) for r in records for t in spec.terms) / len(records)
    return Score(hard * contact_scale(spec) + soft, hard, soft)


def failed_score(n_worlds: int, spec: ObjectiveSpec) -> Score:
    """The objective of a candidate that cannot run: worse than every candidate that can."""
    worst_hard = n_worlds * sum(spec.collisions.values()) + 1.0
    s_max = sum(t.weight for t in spec.terms)
    return Score(worst_hard * contact_scale(spec) + s_max, worst_hard, s_max)
