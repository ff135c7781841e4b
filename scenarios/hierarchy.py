"""The hierarchy file (``rulebases/diagnostic_robot.yaml``): which rule files, which constants.

Shape in docs/controller-contract.md. Rule-file paths are relative to the hierarchy
file. Loading validates the file (``file:line:col`` errors), loads and compiles the six
rule files through :mod:`fuzzyspec`, and checks that each one asks only for inputs the
controller computes and gives the outputs the controller reads.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from fuzzyspec.errors import Problem, SpecError
from fuzzyspec.source import read_document
from fuzzyspec.validation import validate

from fuzzyspec import load as load_rule_file

ROLES = ("fault_azimuth", "navigation", "static_avoidance", "dynamic_avoidance", "necessity", "urgency")

# The names the controller can supply to each role, and the outputs it reads from it.
SUPPLIED: dict[str, set[str]] = {
    "fault_azimuth": {"I_" + m for m in
                      ("F SL ML BL L BBL BML BSL B BSR BMR BBR R BR MR SR".split())},
    "navigation": {"theta_fault", "delta_theta", "d_boundary", "theta_boundary"},
    "static_avoidance": {"breached", "theta_obs", "d_boundary", "delta_theta", "theta_fault", "theta_boundary"},
    "dynamic_avoidance": {"breached", "theta_obs", "theta_obs_v", "d_boundary", "delta_theta",
                          "theta_fault", "theta_boundary"},
    "necessity": {"breached", "trend", "block"},
    "urgency": {"breached", "trend", "block"},
}
READ: dict[str, set[str]] = {
    "fault_azimuth": {"theta_fault"},
    "navigation": {"steering", "traction"},
    "static_avoidance": {"steering", "traction"},
    "dynamic_avoidance": {"steering", "traction"},
    "necessity": {"necessity"},
    "urgency": {"urgency"},
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RulebasePaths(_Strict):
    fault_azimuth: str
    navigation: str
    static_avoidance: str
    dynamic_avoidance: str
    necessity: str
    urgency: str


class SwitchingSpec(_Strict):
    avoid_threshold: float = Field(ge=0, le=1, allow_inf_nan=False)
    moving_speed_threshold_mps: float = Field(ge=0, allow_inf_nan=False)


class SafetyBoundarySpec(_Strict):
    v_max_mps: float = Field(gt=0, allow_inf_nan=False)
    a_max_mps2: float = Field(gt=0, allow_inf_nan=False)
    t_delay_s: float = Field(ge=0, allow_inf_nan=False)
    sensor_error_m: float = Field(ge=0, allow_inf_nan=False)
    k_s: float = Field(ge=0, allow_inf_nan=False)
    distance: Literal["clearance", "centre"]


class EquipmentSpec(_Strict):
    protection_margin_m: float = Field(ge=0, allow_inf_nan=False)


class HierarchyFile(_Strict):
    schema_version: Literal[1]
    name: str
    description: str
    rulebases: RulebasePaths
    switching: SwitchingSpec
    safety_boundary: SafetyBoundarySpec
    equipment: EquipmentSpec
    notes: Any = None  # free-form design notes; the controller ignores them


@dataclass
class Hierarchy:
    """A loaded hierarchy: its settings and the six compiled rule files by role."""

    spec: HierarchyFile
    source: Path
    systems: dict[str, Any]  # role -> fuzzyspec.FuzzySystem

    @property
    def switching(self) -> SwitchingSpec:
        return self.spec.switching

    @property
    def safety(self) -> SafetyBoundarySpec:
        return self.spec.safety_boundary


def load_hierarchy(path: str | Path) -> Hierarchy:
    path = Path(path)
    doc = read_document(path)
    spec = validate(doc, HierarchyFile)
    problems: list[Problem] = []
    systems: dict[str, Any] = {}
    for role in ROLES:
        rel = getattr(spec.rulebases, role)
        target = path.parent / rel
        where = ("rulebases", role)
        if not target.is_file():
            problems.append(doc.problem(where, f"rule file for '{role}' not found: {target}"))
            continue
        system = load_rule_file(target)  # its own SpecError names its own file:line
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
    return Hierarchy(spec, path, systems)
