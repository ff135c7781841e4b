schema_version: 1
name: navigation
description: >-
  Fault-point search navigation (paper Section 3.3), zero-order Takagi-Sugeno.
  steering = Table 1 (theta_fault x delta_theta), traction = Table 2
  (theta_fault x delta_theta x d_boundary). steering is the commanded front-wheel angle
  in degrees (+ = left), traction the commanded longitudinal acceleration in m/s^2
  (docs/controller-contract.md: a constant traction a cruises at a * 1 s, so P6 = 0.10
  cruises at the desired 0.1 m/s). The paper gives no numbers for L1-L6, P1-P6, N1-N4 or
  for any breakpoint (its Figs. 7, 8, 10); the values below are our choices, each with
  its reason, to be tuned against simulations.
type: takagi_sugeno

operators: {and: product, or: max}
# Every input is covered by a complete partition, so some rule always fires; if none
# does (it cannot, short of a bug) go straight and coast.
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- steering levels (deg, commanded front-wheel angle; + = left, - = right) ----------
  # A ladder up to just under the steering lock atan(0.25/0.5) = 26.57 deg.
  # Turning radius R = 0.25 m / tan(level) is given in each note.
  L1: {value: 5.0, unit: deg, note: "gentle correction, R = 2.9 m: fault slightly off-axis while the nearest equipment lies elsewhere (Table 1 row L)"}
  L2: {value: 10.0, unit: deg, note: "R = 1.42 m: mild turn; with 6 deg the robot could not turn toward a fault at -60 deg along a wall (static scenario, fault behind the obstacle)"}
  L3: {value: 15.0, unit: deg, note: "R = 0.93 m: moderate turn; the largest turn allowed when delta_theta is Large (suppressed steering)"}
  L4: {value: 18.0, unit: deg, note: "R = 0.77 m: firm turn"}
  L5: {value: 22.0, unit: deg, note: "R = 0.62 m: strong turn"}
  L6: {value: 25.0, unit: deg, note: "R = 0.54 m: near full lock (26.57 deg), 1.6 deg margin so the command stays holdable"}
  # --- traction levels (m/s^2, commanded acceleration; cruise speed = level * 1 s) -----
  P6: {value: 0.100, unit: m/s^2, note: "cruises at the desired 0.1 m/s (paper Section 6); also a_max of the safety boundary"}
  P5: {value: 0.085, unit: m/s^2, note: "cruise 0.085 m/s: 15% under the desired speed"}
  P4: {value: 0.070, unit: m/s^2, note: "cruise 0.07 m/s"}
  P3: {value: 0.055, unit: m/s^2, note: "cruise 0.055 m/s: roughly half speed while turning hard (HP/HN)"}
  P2: {value: 0.040, unit: m/s^2, note: "cruise 0.04 m/s: slow, near equipment"}
  P1: {value: 0.025, unit: m/s^2, note: "cruise 0.025 m/s: creep along the protection boundary"}
  N1: {value: -0.050, unit: m/s^2, note: "lightest braking (with the 1 s drag about -0.15 m/s^2 total at 0.1 m/s)"}
  N2: {value: -0.100, unit: m/s^2, note: "braking"}
  N3: {value: -0.150, unit: m/s^2, note: "firm braking"}
  N4: {value: -0.200, unit: m/s^2, note: "hardest braking: stop at the protection boundary with the fault dead ahead; from 0.1 m/s about 2 cm"}
  # --- d_boundary breakpoints (m, robot centre of mass to the nearest protection boundary,
  # which itself is 0.3 m in front of the equipment; 0 when on/inside it) --------------
  D_VN: {value: 0.02, unit: m, note: "VN fully true below 2 cm: the centre of mass stops about on the boundary, i.e. the front (0.21 m ahead of it) about 8 cm from the equipment, as in the paper's results (6-11 cm)"}
  D_N: {value: 0.08, unit: m, note: "N peak: 8 cm before the boundary, where N4 braking must already dominate for M/S"}
  D_M: {value: 0.20, unit: m, note: "M peak: 0.2 m, two seconds of travel at 0.1 m/s, time for the 1 s speed lag to settle"}
  D_F: {value: 0.40, unit: m, note: "F fully true beyond 0.4 m: free space, full speed"}
  # --- delta_theta breakpoints (deg, |wrap(theta_fault - theta_boundary)|, 0..180) ------
  DT_S: {value: 20.0, unit: deg, note: "S fully true below 20 deg: the fault is almost in the direction of the nearest equipment, turn freely to face it"}
  DT_M: {value: 50.0, unit: deg, note: "M peak: fault probably on the nearest equipment but still some way along it: suppress early turning"}
  DT_L: {value: 90.0, unit: deg, note: "L fully true from 90 deg: the paper's criterion for 'the fault is not on the nearest equipment'"}

inputs:
  theta_fault:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Seven sets over the front 180 deg, 30 deg apart, a Ruspini partition (neighbours
    # sum to 1; each set's peak has membership 0 in every other set). HP covers L..B
    # (90..180) and HN covers R..BSR (-90..-180) as in the paper.
    # HP/HN are trapezoids, not shoulders, so that what happens at the +-180 seam is
    # written here explicitly rather than left to how the engine wraps open-ended sides.
    # Tie at the back: with HP and HN both full at +-180 a T-S mean would cancel +L6 and
    # -L6 to no steering for a fault exactly behind, and the robot would drive away from
    # it for ever. Instead HP is fully true on 90..180 inclusive and reaches 1 deg past
    # +180 (to 181, i.e. -179 once wrapped), while HN starts at -180 and is full from
    # -179: the two cross in a 1-degree band (-180, -179). A fault exactly behind turns
    # the robot LEFT at full HP steering (the left-hand tie-break the paper uses for a
    # head-on obstacle, Section 6.3). Steering is zero only at -179.5, an unstable point:
    # any deviation grows into a full turn toward the fault. The partition still sums to
    # 1 everywhere.
    terms:
      HN: {shape: trapezoid, a: -180, b: -179, c: -90, d: -60}   # full R..BSR from -179; 0 exactly at -180 (tie-break above)
      MN: {shape: triangle, a: -90, b: -60, c: -30}              # peak -60 deg
      SN: {shape: triangle, a: -60, b: -30, c: 0}                # peak -30 deg
      Z:  {shape: triangle, a: -30, b: 0, c: 30}                 # peak 0: fault dead ahead; +-30 deg where SP/SN take over
      SP: {shape: triangle, a: 0, b: 30, c: 60}                  # peak +30 deg
      MP: {shape: triangle, a: 30, b: 60, c: 90}                 # peak +60 deg
      HP: {shape: trapezoid, a: 60, b: 90, c: 180, d: 181}       # full L..B (90..180), the back itself included; 0 from 181 = -179
  delta_theta:
    unit: deg
    range: {min: 0, max: 180}
    terms:
      S: {shape: left_shoulder, a: DT_S, b: DT_M}              # 1 below 20, 0 from 50
      M: {shape: triangle, a: DT_S, b: DT_M, c: DT_L}          # 20 / 50 / 90
      L: {shape: right_shoulder, a: DT_M, b: DT_L}             # 0 below 50, 1 from 90
  d_boundary:
    unit: m
    range: {min: 0, max: 5}
    terms:
      VN: {shape: left_shoulder, a: D_VN, b: D_N}              # 1 up to 0.02 m, 0 from 0.08 m
      N:  {shape: triangle, a: D_VN, b: D_N, c: D_M}           # 0.02 / 0.08 / 0.20 m
      M:  {shape: triangle, a: D_N, b: D_M, c: D_F}            # 0.08 / 0.20 / 0.40 m
      F:  {shape: right_shoulder, a: D_M, b: D_F}              # 0 below 0.2 m, 1 from 0.4 m

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}   # the steering lock; the levels stay inside it anyway
  traction:
    unit: m/s^2
    range: {min: -0.2, max: 0.1}       # N4 .. P6

tables:
  - name: Table 1
    output: steering
    columns: {input: theta_fault, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {delta_theta: L}
        cells: {Z: 0, SP: +L1, SN: -L1, MP: +L2, MN: -L2, HP: +L3, HN: -L3}
      - when: {delta_theta: M}
        cells: {Z: 0, SP: +L3, SN: -L3, MP: +L4, MN: -L4, HP: +L5, HN: -L5}
      - when: {delta_theta: S}
        cells: {Z: 0, SP: +L4, SN: -L4, MP: +L5, MN: -L5, HP: +L6, HN: -L6}

  # The paper's rows "N, M/S" and "VN, M/S" are written as one row per label with the
  # same cells: with OR = max, a row [M, S] fires at only 0.5 where S and M cross
  # (delta_theta = 35 deg) while the "any" rows above fire at full strength, which would
  # bias the weighted mean; separate rows add up to exactly the N (or VN) membership.
  - name: Table 2
    output: traction
    columns: {input: theta_fault, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {d_boundary: F, delta_theta: any}
        cells: {Z: P6, SP: P5, SN: P5, MP: P4, MN: P4, HP: P3, HN: P3}
      - when: {d_boundary: M, delta_theta: any}
        cells: {Z: P5, SP: P4, SN: P4, MP: P3, MN: P3, HP: P2, HN: P2}
      - when: {d_boundary: N, delta_theta: L}
        cells: {Z: P2, SP: P2, SN: P2, MP: P2, MN: P2, HP: P2, HN: P2}
      - when: {d_boundary: N, delta_theta: M}
        cells: {Z: P4, SP: P3, SN: P3, MP: P2, MN: P2, HP: P1, HN: P1}
      - when: {d_boundary: N, delta_theta: S}
        cells: {Z: P4, SP: P3, SN: P3, MP: P2, MN: P2, HP: P1, HN: P1}
      - when: {d_boundary: VN, delta_theta: L}
        cells: {Z: P1, SP: P1, SN: P1, MP: P1, MN: P1, HP: P1, HN: P1}
      - when: {d_boundary: VN, delta_theta: M}
        cells: {Z: N4, SP: N3, SN: N3, MP: N2, MN: N2, HP: N1, HN: N1}
      - when: {d_boundary: VN, delta_theta: S}
        cells: {Z: N4, SP: N3, SN: N3, MP: N2, MN: N2, HP: N1, HN: N1}

# Control surfaces for `fuzzy-diag plot surfaces` (compare with the paper's design
# principles, Section 3.3.2): steering grows with the fault angle and is damped when
# delta_theta is Large; traction falls near the boundary unless delta_theta is Large.
surfaces:
  - name: Table 1 steering over fault angle and delta_theta
    output: steering
    x: theta_fault
    y: delta_theta
    fixed: {d_boundary: 1.0}
  - name: Table 2 traction over fault angle and boundary distance (fault on the nearest equipment)
    output: traction
    x: theta_fault
    y: d_boundary
    fixed: {delta_theta: 10.0}
  - name: Table 2 traction over fault angle and boundary distance (fault elsewhere)
    output: traction
    x: theta_fault
    y: d_boundary
    fixed: {delta_theta: 120.0}
