# UN R148 rear position lamps R1 (steady), R2 (variable), MR (L-category).
# Values: SOURCES.md sections 1, 1.1, 1.2 and 2.1. Status marks as there:
# [S] = secondary source (CUT-R148 transcription, page-cited); verify against the official text.
kind: requirements
standard: UN-R148
functions: [rear_position]
source: "UN R148 01 series (ECE/TRANS/WP.29/2022/92): Table 4 p. 20; section 5.2.7; Figure A3-I p. 40; Annex 2 Table A2-1 p. 35"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.1"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full             # section 4.8.3.1(a), (c): every point at least min x percentage
rounding: floor_3_significant  # Annex 3 section 1.1 as amended by Supplement 6 [S]
maximum_applies: everywhere  # section 4.8.3.1(b): in no direction where the lamp is visible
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
  - {rule: "Stop / position ratio 5:1 (section 4.8.3.5)", reason: "needs the stop and the position function of the same lamp: two intensity grids", covered_by: ratio}
  - {rule: "60 cd allowance below 5 D when incorporated with a stop lamp (section 5.2.1)", reason: "depends on the lamp's other functions; not a single-lamp rule"}
  - {rule: "R2 night-time / standard-condition maximum 17 cd (section 4.8.3.4.2)", reason: "the grid does not say which operating condition it was traced for; check that condition's grid as R1", covered_by: night}
  - {rule: "D lamps: minimum with either lamp failed (section 4.8.3.2)", reason: "needs a grid per failed lamp; the D maximum is checked when the request says marked_d", covered_by: failed_lamp}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked: only the test points and the field lattice are checked"}
  - {rule: "Red to the front / white to the rear (section 4.8.3.1.1)", reason: "on request only; needs directions 165-180 degrees outboard"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged; points are checked at their nominal direction"}
  - {rule: "Conformity of production (section 6.1.3, Table 12)", reason: "type-approval values are checked"}
categories:
  - category: R1
    colours: [red]
    cite: "Table 4, p. 20; colour section 5.2.7"
    status: S
    hv_min_cd: 4
    max_cd: 17
    max_d_cd: 8.5
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *position_field
  - category: R2
    colours: [red]
    cite: "Table 4, p. 20; colour section 5.2.7"
    status: S
    hv_min_cd: 4
    max_cd: 42
    max_d_cd: 21
    night: {steady_category: R1, cite: "section 4.8.3.4.2; Table 4, p. 20 (night / standard-condition maximum 17 cd as R1, D 8.5 cd)", status: S}
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *position_field
  - category: MR
    colours: [red]
    cite: "Table 4, p. 20 (MR as R1); Table A2-1 row 'Position MA/MR singular'"
    status: S
    hv_min_cd: 4
    max_cd: 17
    max_d_cd: 8.5
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: &mr_single
      cite: "Annex 2 Table A2-1, p. 35 (MA/MR singular: in 80, out 80, up 15, down 10)"
      status: S
      min_cd: 0.05
      inboard_deg: 80
      outboard_deg: 80
      up_deg: 15
      down_deg: 10
      step_deg: 5
      low_mount: {down_deg: 5}
  - category: MR_pair
    colours: [red]
    cite: "Table 4, p. 20 (MR as R1); Table A2-1 row 'Position MA/MR pair'"
    status: S
    hv_min_cd: 4
    max_cd: 17
    max_d_cd: 8.5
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
