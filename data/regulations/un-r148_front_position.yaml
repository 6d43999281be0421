# UN R148 front position lamps A and MA (L-category). Values: SOURCES.md
# sections 1, 1.1, 1.2 and 2.1; [S] = secondary source (CUT-R148).
kind: requirements
standard: UN-R148
functions: [front_position]
source: "UN R148 01 series: Table 3 p. 19; section 5.1.7; Figure A3-I p. 40; Annex 2 Table A2-1 p. 35"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.1"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
field_of_visibility: &position_field
  cite: "Annex 2 Table A2-1, p. 35, notes a-c; section 4.8.3.1(d)"
  status: S
  min_cd: 0.05
  inboard_deg: 45
  outboard_deg: 80
  up_deg: 15
  down_deg: 15
  step_deg: 5
  low_mount: {inboard_below_h_deg: 20, down_deg: 5}
  high_mount: {up_deg: 5, down_deg: 15}
not_checked:
  - {rule: "D lamps: minimum with either lamp failed (section 4.8.3.2)", reason: "needs a grid per failed lamp; the D maximum is checked when the request says marked_d", covered_by: failed_lamp}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked: only the test points and the field lattice are checked"}
  - {rule: "Red to the front / white to the rear (section 4.8.3.1.1)", reason: "on request only; needs directions 165-180 degrees outboard"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
  - {rule: "Conformity of production (section 6.1.3, Table 12)", reason: "type-approval values are checked"}
categories:
  - category: A
    colours: [white]
    cite: "Table 3, p. 19; colour section 5.1.7"
    status: S
    hv_min_cd: 4
    max_cd: 140
    max_d_cd: 70
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *position_field
  - category: MA
    colours: [white, amber]
    cite: "Table 3, p. 19 (MA as A; white or amber); Table A2-1 row 'Position MA/MR singular'"
    status: S
    hv_min_cd: 4
    max_cd: 140
    max_d_cd: 70
    distribution: A3-I
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-1, p. 35 (MA/MR singular: in 80, out 80, up 15, down 10)"
      status: S
      min_cd: 0.05
      inboard_deg: 80
      outboard_deg: 80
      up_deg: 15
      down_deg: 10
      step_deg: 5
      low_mount: {down_deg: 5}
  - category: MA_pair
    colours: [white, amber]
    cite: "Table 3, p. 19 (MA as A); Table A2-1 row 'Position MA/MR pair'"
    status: S
    hv_min_cd: 4
    max_cd: 140
    max_d_cd: 70
    distribution: A3-I
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-1, p. 35 (MA/MR pair: in 20, out 80, up 15, down 10)"
      status: S
      min_cd: 0.05
      inboard_deg: 20
      outboard_deg: 80
      up_deg: 15
      down_deg: 10
      step_deg: 5
      low_mount: {down_deg: 5}
