schema_version: 1
name: fault_azimuth
description: >-
  Fault-point azimuth from the 16-microphone ring (paper Section 3.2), zero-order
  Takagi-Sugeno. Rule j fires with w_j = I_j^2 (I_j = S_j / S_max, the normalised
  fault-sound intensity of microphone j) and proposes the microphone's axis theta_j.
  DEVIATION FROM THE PAPER (deliberate): the paper combines the proposals with the plain
  weighted arithmetic mean sum(w_j theta_j) / sum(w_j), which is wrong across +-180 deg
  (a source straight behind pairs +157.5 with -157.5 and reads as roughly ahead). This
  file declares the output circular, so the engine returns the weighted circular mean
  atan2(sum w_j sin theta_j, sum w_j cos theta_j). Away from the back the two forms agree
  closely; the paper's literal form is kept in fault_azimuth_literal.yaml for comparison.
  With 16 equally spaced microphones the circular mean is exact for any smooth directivity
  pattern of degree < 15 in cos/sin of the off-axis angle (only the first harmonic of the
  weights survives the sum), so sources between microphones are located too.
type: takagi_sugeno

operators: {and: product, or: max}

# No microphone hears anything (all I_j = 0, which the scenario side should not produce:
# I_j = S_j / S_max has at least one 1 whenever there is a sound): report straight ahead.
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # Microphone axes, robot frame, + = left (paper Fig. 5: 16 microphones every 22.5 deg).
  TH_F: {value: 0, unit: deg, note: "axis of microphone F (Front)"}
  TH_SL: {value: 22.5, unit: deg, note: "axis of microphone SL (Slight-Left)"}
  TH_ML: {value: 45, unit: deg, note: "axis of microphone ML (Middle-Left)"}
  TH_BL: {value: 67.5, unit: deg, note: "axis of microphone BL (Big-Left)"}
  TH_L: {value: 90, unit: deg, note: "axis of microphone L (Left)"}
  TH_BBL: {value: 112.5, unit: deg, note: "axis of microphone BBL (Back-Big-Left)"}
  TH_BML: {value: 135, unit: deg, note: "axis of microphone BML (Back-Middle-Left)"}
  TH_BSL: {value: 157.5, unit: deg, note: "axis of microphone BSL (Back-Slight-Left)"}
  TH_B: {value: 180, unit: deg, note: "axis of microphone B (Back)"}
  TH_BSR: {value: -157.5, unit: deg, note: "axis of microphone BSR (Back-Slight-Right)"}
  TH_BMR: {value: -135, unit: deg, note: "axis of microphone BMR (Back-Middle-Right)"}
  TH_BBR: {value: -112.5, unit: deg, note: "axis of microphone BBR (Back-Big-Right)"}
  TH_R: {value: -90, unit: deg, note: "axis of microphone R (Right)"}
  TH_BR: {value: -67.5, unit: deg, note: "axis of microphone BR (Big-Right)"}
  TH_MR: {value: -45, unit: deg, note: "axis of microphone MR (Middle-Right)"}
  TH_SR: {value: -22.5, unit: deg, note: "axis of microphone SR (Slight-Right)"}

inputs:
  I_F:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_SL:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_ML:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BL:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_L:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BBL:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BML:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BSL:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_B:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BSR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BMR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BBR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_R:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_BR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_MR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2
  I_SR:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      heard: {shape: power, zero: 0, one: 1, exponent: 2}   # paper: mu(I) = I^2

outputs:
  theta_fault:
    unit: deg
    # circular: the weighted circular mean instead of the paper's arithmetic mean; the
    # result is an angle in (-180, 180] (a circular output takes no range).
    circular: {period: 360}

rules:
  - if: {I_F: heard}
    then: {theta_fault: TH_F}
  - if: {I_SL: heard}
    then: {theta_fault: TH_SL}
  - if: {I_ML: heard}
    then: {theta_fault: TH_ML}
  - if: {I_BL: heard}
    then: {theta_fault: TH_BL}
  - if: {I_L: heard}
    then: {theta_fault: TH_L}
  - if: {I_BBL: heard}
    then: {theta_fault: TH_BBL}
  - if: {I_BML: heard}
    then: {theta_fault: TH_BML}
  - if: {I_BSL: heard}
    then: {theta_fault: TH_BSL}
  - if: {I_B: heard}
    then: {theta_fault: TH_B}
  - if: {I_BSR: heard}
    then: {theta_fault: TH_BSR}
  - if: {I_BMR: heard}
    then: {theta_fault: TH_BMR}
  - if: {I_BBR: heard}
    then: {theta_fault: TH_BBR}
  - if: {I_R: heard}
    then: {theta_fault: TH_R}
  - if: {I_BR: heard}
    then: {theta_fault: TH_BR}
  - if: {I_MR: heard}
    then: {theta_fault: TH_MR}
  - if: {I_SR: heard}
    then: {theta_fault: TH_SR}

# Control surface for `fuzzy-diag plot surfaces`: the estimate between the F and L
# microphones as their intensities vary (all others silent).
surfaces:
  - name: azimuth from the front and left microphones
    output: theta_fault
    x: I_F
    y: I_L
    fixed: {I_SL: 0, I_ML: 0, I_BL: 0, I_BBL: 0, I_BML: 0, I_BSL: 0, I_B: 0, I_BSR: 0, I_BMR: 0, I_BBR: 0, I_R: 0, I_BR: 0, I_MR: 0, I_SR: 0}
