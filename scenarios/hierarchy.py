"""The hierarchy file (``rulebases/diagnostic_robot.yaml``): which rule files, which constants.

Shape in docs/controller-contract.md. Rule-file paths are relative to the hierarchy
file, or ``builtin:NAME`` for a shipped one. Loading validates the file (``file:line:col``
errors), loads and compiles the six rule files through :mod:`fuzzyspec`, and checks that
each one asks only for inputs the controller computes and gives the outputs the
controller reads.

A caller may replace single rule files (``rule_files``, a scenario's ``controller.rules``)
and change values inside the hierarchy or a rule file before it is validated
(``overrides``, the ``--set hierarchy.…`` and ``--set rules.ROLE.…`` items of
scenarios/prepare.py); a problem a change causes is reported against the ``--set``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Mapping, Sequence

from pydantic import BaseModel, ConfigDict, Field, create_model, model_validator

from fuzzyspec import builtins, compile_document
from fuzzyspec.errors import Location, Problem, SpecError, did_you_mean
from fuzzyspec.validation import validate

from .overrides import read_with_overrides

HIERARCHY_PREFIX = "hierarchy."   # --set hierarchy.switching.avoid_threshold=0.6
RULES_PREFIX = "rules."           # --set rules.navigation.constants.L3=18

ROLES = ("fault_azimuth", "navigation", "static_avoidance", "dynamic_avoidance", "necessity", "urgency",
         "equipment_protection")

# The names the controller can supply to each role, and the outputs it reads from it.
SUPPLIED: dict[str, set[str]] = {
    "fault_azimuth": {"I_" + m for m in
                      ("F SL ML BL L BBL BML BSL B BSR BMR BBR R BR MR SR".split())},
    "navigation": {"theta_fault", "delta_theta", "d_boundary", "theta_boundary",
                   "steering_prev",  # issue 10: the previous step's steering command (deg)
                   "give_way"},      # issue 10 (eighth round): as static_avoidance's
    "static_avoidance": {"breached", "theta_obs", "d_boundary", "delta_theta", "theta_fault", "theta_boundary",
                         # issue 10: pass_side +1/-1, the side to pass the obstacle on (preprocessing.static_pass_side);
                         # turn_clearance (swept_turn_clearance_m); give_way 1 when a moving obstacle should be let by
                         # (controller.py ObstacleAssessment.give_way)
                         "pass_side", "turn_clearance", "give_way"},
    "dynamic_avoidance": {"breached", "theta_obs", "theta_obs_v", "theta_dodge", "d_boundary", "delta_theta",
                          "theta_fault", "theta_boundary"},
    "necessity": {"breached", "trend", "block"},
    "urgency": {"breached", "trend", "block"},
    # The last stage: the active controller's command comes in as steering_in, traction_in.
    "equipment_protection": {"d_boundary", "theta_boundary", "delta_theta", "theta_fault",
                             "steering_in", "traction_in", "theta_obs"},  # the active mode's command; the avoided obstacle's bearing (180: none)
}
READ: dict[str, set[str]] = {
    "fault_azimuth": {"theta_fault"},
    "navigation": {"steering", "traction"},
    "static_avoidance": {"steering", "traction"},
    "dynamic_avoidance": {"steering", "traction"},
    "necessity": {"necessity"},
    "urgency": {"urgency"},
    "equipment_protection": {"steering", "traction"},
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)  # "0.5" is not a number


class RulebasePaths(_Strict):
    fault_azimuth: str
    navigation: str
    static_avoidance: str
    dynamic_avoidance: str
    necessity: str
    urgency: str
    equipment_protection: str


class _RuleFileChoice(_Strict):
    def chosen(self) -> dict[str, str]:
        return {role: getattr(self, role) for role in ROLES if getattr(self, role) is not None}


# A scenario's ``controller.rules``: rule files replacing the hierarchy's for single roles,
# one optional field per role (made from ROLES, so that a new role is never forgotten here).
RuleFileChoice = create_model("RuleFileChoice", __base__=_RuleFileChoice,
                              **{role: (str | None, Field(default=None, min_length=1)) for role in ROLES})


class SwitchingSpec(_Strict):
    avoid_threshold: float = Field(ge=0, le=1, allow_inf_nan=False)
    # Hysteresis (issue 10, failure 7: the mode flipped every step while the necessity sat
    # on T_avoid): once avoiding, the robot goes back to navigation only when the
    # necessity falls below release_threshold, and no mode is left before min_dwell_s.
    release_threshold: float = Field(ge=0, le=1, allow_inf_nan=False)
    min_dwell_s: float = Field(ge=0, allow_inf_nan=False)
    moving_speed_threshold_mps: float = Field(ge=0, allow_inf_nan=False)
    # Issue 10: avoid a still obstacle ahead, whatever the necessity, once the better of the
    # two full-lock turns past it (turn_check) would leave less than this (0: off).
    escape_margin_m: float = Field(ge=0, allow_inf_nan=False)
    # Issue 10: avoid a moving obstacle, whatever the necessity, once carrying straight on (at
    # v_max or at the current velocity) would pass it within this over the dodge horizon
    # (moving_obstacles; 0: off).
    course_margin_m: float = Field(ge=0, allow_inf_nan=False)

    @model_validator(mode="after")
    def _release_below_avoid(self) -> "SwitchingSpec":
        if self.release_threshold > self.avoid_threshold:
            raise ValueError(f"release_threshold ({self.release_threshold}) must not exceed avoid_threshold "
                             f"({self.avoid_threshold}): the robot would leave avoidance while still above the entry level")
        return self


class MovingObstaclesSpec(_Strict):
    """How a moving obstacle is judged and passed (scenarios/preprocessing.py)."""

    # necessity's block input for a moving obstacle: the paper's fault direction, or
    # whether its relative motion is a collision course (collision_course_deg).
    block: Literal["fault_direction", "collision_course"]
    # whose motion the obstacle's relative motion is taken against for trend, block and
    # dodge: the robot's velocity now (the paper's v_rel), or the motion it intends (its
    # heading at v_max): "will it hit me if I carry on" does not change when the robot
    # brakes to let the obstacle pass.
    relative_to: Literal["current_motion", "intended_motion"]
    # dodge_direction_deg: carry on unless that leaves less than dodge_clearance_m between
    # footprint and obstacle within dodge_horizon_s (straight ahead at v_max); then stop if
    # that leaves enough. Within dodge_tie_m of the obstacle's relative path the side is
    # chosen (away from equipment closer than dodge_wall_near_m, else forward, else the
    # fault's side, else left).
    dodge_clearance_m: float = Field(ge=0, allow_inf_nan=False)
    dodge_horizon_s: float = Field(gt=0, allow_inf_nan=False)
    dodge_tie_m: float = Field(ge=0, allow_inf_nan=False)
    dodge_wall_near_m: float = Field(ge=0, allow_inf_nan=False)


class TurnCheckSpec(_Strict):
    """The full-lock turn the controller checks against the avoided still obstacle
    (preprocessing.swept_turn_clearance_m): the robot's own kinematics and how far to look."""

    turning_radius_m: float = Field(gt=0, allow_inf_nan=False)
    rear_axle_behind_centre_m: float = Field(ge=0, allow_inf_nan=False)
    max_turn_deg: float = Field(gt=0, le=360, allow_inf_nan=False)
    step_deg: float = Field(gt=0, le=45, allow_inf_nan=False)


class SafetyBoundarySpec(_Strict):
    v_max_mps: float = Field(gt=0, allow_inf_nan=False)
    a_max_mps2: float = Field(gt=0, allow_inf_nan=False)
    t_delay_s: float = Field(ge=0, allow_inf_nan=False)
    sensor_error_m: float = Field(ge=0, allow_inf_nan=False)
    k_s: float = Field(ge=0, allow_inf_nan=False)
    distance: Literal["clearance", "centre"]


class EquipmentSpec(_Strict):
    protection_margin_m: float = Field(ge=0, allow_inf_nan=False)
    # theta_boundary across a corner (scenarios/preprocessing.py equipment_bearing_deg);
    # 0 = the paper's single nearest point.
    bearing_blend_m: float = Field(ge=0, allow_inf_nan=False)


class HierarchyFile(_Strict):
    schema_version: Literal[1]
    name: str
    description: str
    rulebases: RulebasePaths
    switching: SwitchingSpec
    moving_obstacles: MovingObstaclesSpec
    safety_boundary: SafetyBoundarySpec
    equipment: EquipmentSpec
    turn_check: TurnCheckSpec
    notes: Any = None  # free-form design notes; the controller ignores them


@dataclass(frozen=True)
class FileUse:
    """One file a controller was built from, for provenance (metrics.json)."""

    path: Path
    sha256: str
    chosen_by: str = "hierarchy"   # or "scenario": a world file's controller.rules replaced it

    def record(self) -> dict[str, str]:
        return {"path": str(Path(self.path).resolve()), "builtin": builtins.describe(self.path), "sha256": self.sha256,
                "chosen_by": self.chosen_by}


@dataclass
class Hierarchy:
    """A loaded hierarchy: its settings and the six compiled rule files by role."""

    spec: HierarchyFile
    source: Path
    systems: dict[str, Any]  # role -> fuzzyspec.FuzzySystem
    files: dict[str, FileUse] = field(default_factory=dict)  # "hierarchy" and every role
    overrides: tuple[str, ...] = ()  # the --set items applied (hierarchy.… and rules.…)

    @property
    def switching(self) -> SwitchingSpec:
        return self.spec.switching

    @property
    def safety(self) -> SafetyBoundarySpec:
        return self.spec.safety_boundary


def load_hierarchy(path: str | Path, *, rule_files: Mapping[str, Path] | None = None,
                   overrides: Sequence[str] = ()) -> Hierarchy:
    """Load a hierarchy and its rule files.

    ``rule_files`` (role → file) replaces the hierarchy's choice for those roles;
    ``overrides`` are ``hierarchy.PATH=VALUE`` and ``rules.ROLE.PATH=VALUE`` items.
    """
    path = builtins.resolve_reference(path)
    hierarchy_items, rule_items = split_controller_overrides(overrides)
    doc = read_with_overrides(path, hierarchy_items, HIERARCHY_PREFIX)
    spec = validate(doc, HierarchyFile)
    replaced = dict(rule_files or {})
    problems: list[Problem] = []
    systems: dict[str, Any] = {}
    files = {"hierarchy": FileUse(path, sha256_of(path))}
    for role in ROLES:
        rel = str(replaced.get(role, getattr(spec.rulebases, role)))
        where = ("rulebases", role)
        try:  # a replacement was resolved by its caller (relative to the scenario)
            target = Path(replaced[role]) if role in replaced else builtins.resolve_reference(rel, path.parent)
        except builtins.BuiltinNotFound as exc:
            problems.append(doc.problem(where, f"rule file for '{role}': {exc.problems[0].message}"))
            continue
        if not target.is_file():
            problems.append(doc.problem(where, f"rule file for '{role}' not found: {target}"))
            continue
        items = rule_items.get(role, ())
        system = compile_document(read_with_overrides(target, items, f"{RULES_PREFIX}{role}."))  # errors: its file:line
        files[role] = FileUse(target, sha256_of(target), "scenario" if role in replaced else "hierarchy")
        asked = set(system.input_names) | set(system.signal_names)
        unknown = sorted(asked - SUPPLIED[role])
        if unknown:
            problems.append(doc.problem(where, f"{rel} asks for {', '.join(unknown)}, which the controller does "
                                               f"not compute for '{role}' (it supplies {', '.join(sorted(SUPPLIED[role]))})"))
        lacking = sorted(READ[role] - set(system.output_names))
        if lacking:
            problems.append(doc.problem(where, f"{rel} has no output {', '.join(lacking)}, which the controller reads"))
        systems[role] = system
    if problems:
        raise SpecError(problems)
    return Hierarchy(spec, path, systems, files, tuple(overrides))


def split_controller_overrides(items: Sequence[str]) -> tuple[list[str], dict[str, list[str]]]:
    """``hierarchy.X=v`` → the hierarchy's items; ``rules.ROLE.X=v`` → ROLE's (prefixes removed)."""
    hierarchy_items: list[str] = []
    rule_items: dict[str, list[str]] = {}
    for item in items:
        if item.startswith(HIERARCHY_PREFIX):
            hierarchy_items.append(item[len(HIERARCHY_PREFIX):])
            continue
        if not item.startswith(RULES_PREFIX):
            raise SpecError.at(Location(f"--set {item}"), "not a controller override (hierarchy.… or rules.ROLE.…)")
        role = item[len(RULES_PREFIX):].partition("=")[0].split(".")[0].strip()
        rest = item[len(RULES_PREFIX) + len(role) + 1:] if item[len(RULES_PREFIX) + len(role):].startswith(".") else ""
        if role not in ROLES:
            raise SpecError.at(Location(f"--set {item}"), f"unknown role '{role}'{did_you_mean(role, ROLES)}; "
                                                          f"rules.ROLE.… takes one of {', '.join(ROLES)}")
        if not rest:
            raise SpecError.at(Location(f"--set {item}"), f"say what to change in the {role} rule file, "
                                                          f"e.g. rules.{role}.constants.NAME=VALUE")
        rule_items.setdefault(role, []).append(rest)
    return hierarchy_items, rule_items


def sha256_of(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()
