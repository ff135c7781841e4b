"""The paper's rule tables restated as plain Python data, for the fidelity tests.

Transcribed from /work/shared/paper/TABLES.md (checked against the source text of
Mu et al., Sensors 2025, 25, 6127), NOT from the rule files, so that a typo in a rule
file's table makes a test fail. Cells are written in the paper's notation:

* ``"0"`` — no steering;
* ``"+L2"``, ``"-L1"`` — a steering level with its sign (+ = left);
* ``"P5"``, ``"N1"`` — a traction level (P forward, N braking);
* ``"sgn(fault)*L3"`` — sgn(theta_fault) * L3;  ``"-sgn(boundary)*L3"`` — -sgn(theta_boundary) * L3;
* Mamdani tables: the output label (``"Low"``, ``"Med"``, ...).

Rows whose label list the paper prints as "F, M" or "L/M/S" are kept as tuples.
"""

from __future__ import annotations

import math

THETA7 = ("Z", "SP", "SN", "MP", "MN", "HP", "HN")          # column order of Tables 1-4
SECTORS = ("F", "B", "FL", "L", "BL", "FR", "R", "BR")      # column order of Tables 5 and 7
D_BOUNDARY = ("F", "M", "N", "VN")
DELTA = ("S", "M", "L")

# Where each label sits (robot frame, degrees, + = left), from the paper's text: seven sets
# over the front 180 deg with HP covering L..B and HN covering R..BSR (Section 3.3.1), the
# eight 45-degree sectors (Section 4.2.1, Fig. 15).
THETA7_SIDE = {"Z": 0, "SP": +1, "MP": +1, "HP": +1, "SN": -1, "MN": -1, "HN": -1}
SECTOR_ANGLE = {"F": 0.0, "FL": 45.0, "L": 90.0, "BL": 135.0, "B": 180.0, "BR": -135.0, "R": -90.0, "FR": -45.0}

# ---- Table 1: navigation steering (rows delta_theta, columns theta_fault) ---------------
TABLE1 = {
    "L": {"Z": "0", "SP": "+L1", "SN": "-L1", "MP": "+L2", "MN": "-L2", "HP": "+L3", "HN": "-L3"},
    "M": {"Z": "0", "SP": "+L3", "SN": "-L3", "MP": "+L4", "MN": "-L4", "HP": "+L5", "HN": "-L5"},
    "S": {"Z": "0", "SP": "+L4", "SN": "-L4", "MP": "+L5", "MN": "-L5", "HP": "+L6", "HN": "-L6"},
}

# ---- Table 2: navigation traction (rows (d_boundary, delta_theta labels)) ---------------
TABLE2 = [
    (("F",), ("L", "M", "S"), {"Z": "P6", "SP": "P5", "SN": "P5", "MP": "P4", "MN": "P4", "HP": "P3", "HN": "P3"}),
    (("M",), ("L", "M", "S"), {"Z": "P5", "SP": "P4", "SN": "P4", "MP": "P3", "MN": "P3", "HP": "P2", "HN": "P2"}),
    (("N",), ("L",), {"Z": "P2", "SP": "P2", "SN": "P2", "MP": "P2", "MN": "P2", "HP": "P2", "HN": "P2"}),
    (("N",), ("M", "S"), {"Z": "P4", "SP": "P3", "SN": "P3", "MP": "P2", "MN": "P2", "HP": "P1", "HN": "P1"}),
    (("VN",), ("L",), {"Z": "P1", "SP": "P1", "SN": "P1", "MP": "P1", "MN": "P1", "HP": "P1", "HN": "P1"}),
    (("VN",), ("M", "S"), {"Z": "N4", "SP": "N3", "SN": "N3", "MP": "N2", "MN": "N2", "HP": "N1", "HN": "N1"}),
]

# ---- Table 3: static avoidance steering, PC level (rows d_boundary, columns theta_sta_obs)
TABLE3 = [
    (("F", "M"), {"Z": "sgn(fault)*L3", "SP": "-L2", "SN": "+L2", "MP": "-L1", "MN": "+L1", "HP": "0", "HN": "0"}),
    (("N", "VN"), {"Z": "-sgn(boundary)*L3", "SP": "-L2", "SN": "+L2", "MP": "-L1", "MN": "+L1", "HP": "0", "HN": "0"}),
]
TABLE3_S_LEVEL = "0"

# ---- Table 4: static avoidance traction, PC level (rows (d_boundary, delta_theta)) ------
TABLE4 = [
    (("F", "M"), ("S", "M", "L"), {"Z": "P2", "SP": "P3", "SN": "P3", "MP": "P4", "MN": "P4", "HP": "P5", "HN": "P5"}),
    (("N",), ("S", "M", "L"), {"Z": "P1", "SP": "P2", "SN": "P2", "MP": "P3", "MN": "P3", "HP": "P4", "HN": "P4"}),
    (("VN",), ("S", "M"), {"Z": "N1", "SP": "N1", "SN": "N1", "MP": "N1", "MN": "N1", "HP": "N1", "HN": "N1"}),
    (("VN",), ("L",), {"Z": "P1", "SP": "P2", "SN": "P2", "MP": "P3", "MN": "P3", "HP": "P4", "HN": "P4"}),
]
TABLE4_S_LEVEL = "P5"

# ---- Table 5: dynamic avoidance steering, PC level, d_boundary F or M -------------------
# rows theta_dyn_obs, columns theta_obs_v (order F B FL L BL FR R BR as printed)
TABLE5_D = ("F", "M")
TABLE5 = [
    (("F", "B"), ["sgn(fault)*L3", "sgn(fault)*L3", "-L3", "0", "+L3", "+L3", "0", "-L3"]),
    (("FL",), ["0", "0", "0", "0", "0", "+L2", "0", "-L2"]),
    (("BL",), ["0", "0", "0", "0", "0", "+L2", "0", "0"]),
    (("L",), ["0", "0", "0", "0", "0", "+L1", "0", "0"]),
    (("FR",), ["0", "0", "-L2", "0", "+L2", "0", "0", "0"]),
    (("BR",), ["0", "0", "-L2", "0", "0", "0", "0", "0"]),
    (("R",), ["0", "0", "-L1", "0", "0", "0", "0", "0"]),
]
TABLE5_S_LEVEL = "0"

# ---- Table 6: dynamic steering under equipment protection, d_boundary N or VN -----------
TABLE6_D = ("N", "VN")
TABLE6 = {
    ("F", "B"): "-sgn(boundary)*L1",
    ("FL", "BL", "FR", "BR"): "-sgn(boundary)*L2",
    ("L", "R"): "-sgn(boundary)*L3",
}

# ---- Table 7: LOST in the source; the principles it must follow (Section 4.2.2 (2)) -----
# Stated here as geometry so that the rule file's 64 PC cells are checked against the
# principles rather than against themselves. This is our design (rulebases/
# dynamic_avoidance.yaml explains it), not the paper's table.
TABLE7_LEVELS = {"moderate": "P2", "significant": "P1", "normal": "P3", "braking": "N1"}
TABLE7_S_LEVEL = "P5"
TABLE7_EQUIPMENT = {"PC": "P2", "E": "P1"}   # d_boundary N or VN (stated in the paper)


def _wrap(angle: float) -> float:
    return (angle + 180.0) % 360.0 - 180.0


def table7_design(obs: str, vel: str) -> str:
    """The PC-level traction level for an obstacle in sector ``obs`` moving toward ``vel``.

    * lateral velocity (L or R) of an obstacle ahead of or abeam the robot moving toward
      or across its axis -> braking (principle "extreme left/right -> braking");
    * moving straight at the robot -> significant reduction;
    * closing obliquely with a path that meets the axis ahead of the robot (or runs on /
      parallel to it), or tangential with a path crossing the axis ahead -> moderate
      reduction ("toward the robot's front");
    * anything else (moving away, passing clear, crossing behind) -> normal traction.
    """
    to, tv = math.radians(SECTOR_ANGLE[obs]), math.radians(SECTOR_ANGLE[vel])
    diff = abs(_wrap(SECTOR_ANGLE[vel] - SECTOR_ANGLE[obs]))
    ahead_or_abeam = math.cos(to) > -1e-9
    lateral = abs(abs(SECTOR_ANGLE[vel]) - 90.0) < 1e-9
    toward_axis = math.sin(to) * math.sin(tv) < 1e-9
    if lateral and ahead_or_abeam and toward_axis:
        return TABLE7_LEVELS["braking"]
    if abs(diff - 180.0) < 1e-9:
        return TABLE7_LEVELS["significant"]
    # where the obstacle's straight path meets the robot's longitudinal axis
    px, py = math.cos(to), math.sin(to)
    ux, uy = math.cos(tv), math.sin(tv)
    if abs(py) < 1e-9:
        meets = "on"
    elif abs(uy) < 1e-9:
        meets = "parallel"
    else:
        t = -py / uy
        meets = "never" if t < 0 else ("ahead" if px + t * ux > 0 else "behind")
    if abs(diff - 135.0) < 1e-9 and meets != "behind":
        return TABLE7_LEVELS["moderate"]
    if abs(diff - 90.0) < 1e-9 and meets == "ahead":
        return TABLE7_LEVELS["moderate"]
    return TABLE7_LEVELS["normal"]


# Anchor cells from the paper's own scenario descriptions (Section 6.3), independent of
# the geometric reading above: (theta_obs, theta_obs_v) -> what the text says happened.
TABLE7_ANCHORS = {
    ("FL", "R"): "braking",        # dyn-3: crosses from the front-left, "braking is applied"
    ("BL", "FR"): "reduction",     # dyn-5: from the rear-left, "a left turn combined with braking"
    ("F", "B"): "reduction",       # dyn-1: head-on, moving toward the robot
    ("FL", "BR"): "reduction",     # dyn-2: from the front-left toward the robot
}

# ---- Table 8: avoidance necessity (Mamdani) ----------------------------------------------
TABLE8 = [
    ("S", "any", "any", "Low"),
    ("PC", "Approach", "Block", "High"),
    ("PC", "Approach", "NoBlock", "Med"),
    ("PC", "Recede", "Block", "Med"),
    ("PC", "Recede", "NoBlock", "Low"),
    ("E", "Approach", "Block", "VeryHigh"),
    ("E", "Approach", "NoBlock", "High"),
    ("E", "Recede", "Block", "Med"),
    ("E", "Recede", "NoBlock", "Low"),
]
NECESSITY_ORDER = ("Low", "Med", "High", "VeryHigh")
T_AVOID = 0.5

# ---- Table 9: obstacle urgency (Mamdani) -------------------------------------------------
TABLE9 = [
    ("S", "any", "Low"),
    ("PC", "Approach", "Med"),
    ("PC", "Recede", "Low"),
    ("E", "Approach", "High"),
    ("E", "Recede", "Med"),
]
URGENCY_ORDER = ("Low", "Med", "High")

# ---- Section 3.2: the microphone ring ------------------------------------------------------
MICROPHONES = ("F", "SL", "ML", "BL", "L", "BBL", "BML", "BSL", "B", "BSR", "BMR", "BBR", "R", "BR", "MR", "SR")
MIC_SPACING_DEG = 22.5   # microphone j (0-based, in the order above) points at j * 22.5 deg, wrapped
