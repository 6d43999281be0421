# UN R148 end-outline marker lamps: front AM, rear RM1 (steady) and RM2 (variable).
# Values: SOURCES.md sections 1, 1.1, 1.2 and 2.1; [S] = CUT-R148.
kind: requirements
standard: UN-R148
functions: [end_outline]
source: "UN R148 01 series: Tables 3 and 4 pp. 19-20; section 5.2.4; Figure A3-I p. 40; Annex 2 Table A2-1 p. 35"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.1"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
field_of_visibility: &end_outline_field
  cite: "Annex 2 Table A2-1, p. 35 (end-outline marker: in 0, out 80, up 15, down 15)"
  status: S
  min_cd: 0.05
  inboard_deg: 0
  outboard_deg: 80
  up_deg: 15
  down_deg: 15
  step_deg: 5
  low_mount: {down_deg: 5}
  high_mount: {up_deg: 5, down_deg: 15}
not_checked:
  - {rule: "Figure A3-I 'on request, V-V outboard only' for RM1/RM2 (section 5.2.4)", reason: "the full grid is checked; the on-request reduction is not applied"}
  - {rule: "Stop / position ratio 5:1 (section 4.8.3.5)", reason: "needs two intensity grids", covered_by: ratio}
  - {rule: "RM2 night-time maximum 17 cd (section 4.8.3.4.2)", reason: "check that condition's grid as RM1", covered_by: night}
  - {rule: "D lamps: minimum with either lamp failed (section 4.8.3.2)", reason: "needs a grid per failed lamp", covered_by: failed_lamp}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
categories:
  - category: AM
    colours: [white]
    cite: "Table 3, p. 19 (AM as A)"
    status: S
    hv_min_cd: 4
    max_cd: 140
    max_d_cd: 70
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *end_outline_field
  - category: RM1
    colours: [red]
    cite: "Table 4, p. 20"
    status: S
    hv_min_cd: 4
    max_cd: 17
    max_d_cd: 8.5
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *end_outline_field
  - category: RM2
    colours: [red]
    cite: "Table 4, p. 20"
    status: S
    hv_min_cd: 4
    max_cd: 42
    max_d_cd: 21
    night: {steady_category: RM1, cite: "section 4.8.3.4.2; Table 4, p. 20 (night maximum 17 cd as RM1, D 8.5 cd)", status: S}
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *end_outline_field
