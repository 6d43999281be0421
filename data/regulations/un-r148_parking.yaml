# UN R148 parking lamps (formerly R77), forward (white) and rearward (red).
# Values: SOURCES.md sections 1, 1.1, 1.2 and 2.1; [S] = CUT-R148.
kind: requirements
standard: UN-R148
functions: [parking]
source: "UN R148 01 series: Table 5 p. 20; Figure A3-I p. 40; Annex 2 Table A2-1 p. 35"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.1"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
field_of_visibility: &parking_field
  cite: "Annex 2 Table A2-1, p. 35 (parking: in 0, out 45, up 15, down 15)"
  status: S
  min_cd: 0.05
  inboard_deg: 0
  outboard_deg: 45
  up_deg: 15
  down_deg: 15
  step_deg: 5
  low_mount: {down_deg: 5}
not_checked:
  - {rule: "Figure A3-I 'on request, outboard only' (Table 5)", reason: "the full grid is checked"}
  - {rule: "60 cd allowance below 5 D for a rearward parking lamp incorporated with a stop lamp (section 5.3.1)", reason: "depends on the lamp's other functions"}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
categories:
  - category: front
    colours: [white]
    cite: "Table 5, p. 20 (forward)"
    status: S
    hv_min_cd: 2
    max_cd: 60
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *parking_field
  - category: rear
    colours: [red]
    cite: "Table 5, p. 20 (rearward)"
    status: S
    hv_min_cd: 2
    max_cd: 30
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: *parking_field
