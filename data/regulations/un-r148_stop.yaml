# UN R148 stop lamps S1, S2, S3, S4 (centre high-mounted), MS (L-category).
# Values: SOURCES.md sections 1, 1.1, 1.2 and 2.2; [S] = CUT-R148.
kind: requirements
standard: UN-R148
functions: [stop]
source: "UN R148 01 series: Table 7 p. 22; section 5.5.7; Figures A3-I p. 40, A3-III p. 41; Annex 2 Table A2-1 p. 35"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.2"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
field_of_visibility: &stop_field
  cite: "Annex 2 Table A2-1, p. 35 (stop S1, S2: in 45, out 45, up 15, down 15)"
  status: S
  min_cd: 0.3
  inboard_deg: 45
  outboard_deg: 45
  up_deg: 15
  down_deg: 15
  step_deg: 5
  low_mount: {inboard_below_h_deg: 20, down_deg: 5}
  high_mount: {up_deg: 5, down_deg: 15}
not_checked:
  - {rule: "S2 / S4 night maximum 260 / 110 cd and night field minimum 0.07 cd (section 4.8.3.4.2)", reason: "the grid does not say which operating condition it was traced for; the day field minimum 0.3 cd is checked; check the night grid as S1 / S3", covered_by: night}
  - {rule: "Stop / position ratio 5:1 (section 4.8.3.5)", reason: "needs two intensity grids", covered_by: ratio}
  - {rule: "S3 / S4 tested behind the rear window (section 4.8.1.10)", reason: "a property of the traced scene, not of the grid"}
  - {rule: "D lamps: minimum with either lamp failed (section 4.8.3.2)", reason: "needs a grid per failed lamp", covered_by: failed_lamp}
  - {rule: "MS pair: distribution 'on request, outboard only'", reason: "the full grid is checked"}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
# Section 4.8.3.5 [S] (SOURCES.md section 1): a rear position or rear end-outline marker lamp
# reciprocally incorporated with the stop lamp; the stop grid is the lamp with both lit.
ratios:
  - name: stop_to_position
    cite: "section 4.8.3.5 (CUT-R148): both lit / position function alone, at least 5:1 within +-10 H, +-5 V"
    status: S
    when: "reciprocally incorporated"
    denominator: {functions: [rear_position, end_outline], standards: [UN-R148]}
    field: {h_deg: [-10, 10], v_deg: [-5, 5]}
    min_ratio: 5
categories:
  - category: S1
    colours: [red]
    cite: "Table 7, p. 22"
    status: S
    hv_min_cd: 60
    max_cd: 260
    max_d_cd: 130
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *stop_field
  - category: S2
    colours: [red]
    cite: "Table 7, p. 22 (day field minimum 0.3 cd)"
    status: S
    hv_min_cd: 60
    max_cd: 730
    max_d_cd: 365
    night: {steady_category: S1, field_min_cd: 0.07, cite: "section 4.8.3.4.2; Table 7, p. 22 (night maximum 260 cd as S1, D 130 cd; night field minimum 0.07 cd)", status: S}
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *stop_field
  - category: S3
    colours: [red]
    cite: "Table 7, p. 22; Figure A3-III p. 41"
    status: S
    hv_min_cd: 25
    max_cd: 110
    max_d_cd: 55
    distribution: A3-III
    field_of_visibility: &chmsl_field
      cite: "Annex 2 Table A2-1, p. 35 (S3, S4: in 10, out 10, up 10, down 5); R7 Annex 1 [P] agrees on 10 up / 5 down"
      status: S
      min_cd: 0.3
      inboard_deg: 10
      outboard_deg: 10
      up_deg: 10
      down_deg: 5
      step_deg: 5
  - category: S4
    colours: [red]
    cite: "Table 7, p. 22; Figure A3-III p. 41 (day field minimum 0.3 cd)"
    status: S
    hv_min_cd: 25
    max_cd: 160
    max_d_cd: 80
    night: {steady_category: S3, field_min_cd: 0.07, cite: "section 4.8.3.4.2; Table 7, p. 22 (night maximum 110 cd as S3, D 55 cd; night field minimum 0.07 cd)", status: S}
    distribution: A3-III
    field_of_visibility: *chmsl_field
  - category: MS
    colours: [red]
    cite: "Table 7, p. 22; Table A2-1 row 'Stop MS singular'"
    status: S
    hv_min_cd: 40
    max_cd: 260
    max_d_cd: 130
    distribution: A3-I
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-1, p. 35 (MS singular: in 45, out 45, up 15, down 10)"
      status: S
      min_cd: 0.3
      inboard_deg: 45
      outboard_deg: 45
      up_deg: 15
      down_deg: 10
      step_deg: 5
      low_mount: {down_deg: 5}
  - category: MS_pair
    colours: [red]
    cite: "Table 7, p. 22; Table A2-1 row 'Stop MS pair'"
    status: S
    hv_min_cd: 40
    max_cd: 260
    max_d_cd: 130
    distribution: A3-I
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-1, p. 35 (MS pair: in 0, out 45, up 15, down 10)"
      status: S
      min_cd: 0.3
      inboard_deg: 0
      outboard_deg: 45
      up_deg: 15
      down_deg: 10
      step_deg: 5
      low_mount: {down_deg: 5}
