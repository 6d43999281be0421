# UN R148 direction indicators: front 1, 1a, 1b; rear 2a, 2b; side 5, 6; L-category 11, 11a,
# 11b, 11c, 12. Values: SOURCES.md sections 1, 1.1, 1.2 and 2.3 (Table 8 as
# replaced by Supplement 2); [S] = CUT-R148; [U] marked where the reference marks it.
kind: requirements
standard: UN-R148
functions: [direction_indicator, turn]
source: "UN R148 01 series: Table 8 (Supplement 2); section 5.6.7; Figures A3-I p. 40, A3-IV p. 41; Annex 2 Tables A2-1 p. 35, A2-2"
reference: "data/regulations/SOURCES.md sections 1, 1.1, 1.2, 2.3"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
field_of_visibility: &di_field
  cite: "Annex 2 Table A2-1, p. 35 (1, 1a, 1b, 2a, 2b: in 45, out 80, up 15, down 15)"
  status: S
  min_cd: 0.3
  inboard_deg: 45
  outboard_deg: 80
  up_deg: 15
  down_deg: 15
  step_deg: 5
  low_mount: {inboard_below_h_deg: 20, down_deg: 5}
not_checked:
  - {rule: "2b night maximum 500 cd and night field minimum 0.07 cd (section 4.8.3.4.2)", reason: "check the night grid as 2a", covered_by: night}
  - {rule: "Flashing measurement, maximum value reported (section 5.6.4)", reason: "the grid is taken as the steady (maximum) value"}
  - {rule: "Sequential activation (section 5.6.5)", reason: "a time behaviour, not in the grid"}
  - {rule: "D lamps: minimum with either lamp failed (section 4.8.3.2)", reason: "needs a grid per failed lamp", covered_by: failed_lamp}
  - {rule: "Between grid points (Annex 3 section 1.2)", reason: "not checked; Figure A3-IV is sparse"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
categories:
  - {category: "1", colours: [amber], cite: "Table 8 (Suppl. 2), front", status: S, hv_min_cd: 175, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_field}
  - {category: "1a", colours: [amber], cite: "Table 8 (Suppl. 2), front", status: S, hv_min_cd: 250, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_field}
  - category: "1b"
    colours: [amber]
    cite: "Table 8 (Suppl. 2), front; field minimum 0.7 cd"
    status: S
    hv_min_cd: 400
    max_cd: 1200
    max_d_cd: 600
    distribution: A3-I
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-1, p. 35 (1b: in 45, out 80, up 15, down 15); Table 8 field minimum 0.7 cd"
      status: S
      min_cd: 0.7
      inboard_deg: 45
      outboard_deg: 80
      up_deg: 15
      down_deg: 15
      step_deg: 5
      low_mount: {inboard_below_h_deg: 20, down_deg: 5}
  - category: "2a"
    colours: [amber]
    cite: "Table 8 (Suppl. 2), rear steady"
    status: S
    hv_min_cd: 50
    max_cd: 500
    max_d_cd: 250
    distribution: A3-I
    low_mount_points: true
    field_of_visibility: &di_rear_field
      cite: "Annex 2 Table A2-1, p. 35 (2a, 2b: in 45, out 80, up 15, down 15; high-mount up 5, down 15)"
      status: S
      min_cd: 0.3
      inboard_deg: 45
      outboard_deg: 80
      up_deg: 15
      down_deg: 15
      step_deg: 5
      low_mount: {inboard_below_h_deg: 20, down_deg: 5}
      high_mount: {up_deg: 5, down_deg: 15}
  - {category: "2b", colours: [amber], cite: "Table 8 (Suppl. 2), rear variable (day field minimum 0.3 cd)", status: S, hv_min_cd: 50, max_cd: 1000, max_d_cd: 500, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_rear_field,
     night: {steady_category: "2a", field_min_cd: 0.07, cite: "section 4.8.3.4.2; Table 8 (Suppl. 2) (night maximum 500 cd as 2a, D 250 cd; night field minimum 0.07 cd)", status: S}}
  - category: "5"
    # No grid: the minimum applies over the Table A2-2 field. Set the lamp frame's axis
    # rearward parallel to the vehicle side and `right` outward. The field's outer edge is 60
    # degrees per CUT-R148's reading of angle B; 55 if B is measured from the axis [U].
    colours: [amber]
    cite: "Table 8 (Suppl. 2), side category 5: 0.6 cd over the Table A2-2 field"
    status: U
    max_cd: 280
    max_d_cd: 140
    low_mount_points: true
    field_of_visibility:
      cite: "Annex 2 Table A2-2 (horizontal 5 to 60 degrees outward [U: 55 or 60], vertical 15 up / 15 down, 5 down when low-mounted)"
      status: U
      min_cd: 0.6
      h_outboard_range_deg: [5, 60]
      up_deg: 15
      down_deg: 15
      step_deg: 5
      low_mount: {down_deg: 5}
  - category: "6"
    # Frame as for category 5: H measured outwards from the rearward direction along the side.
    colours: [amber]
    cite: "Table 8 (Suppl. 2), side category 6: 50 cd at H = 5, V = 0; Figure A3-IV p. 41; no field minimum (N.A.)"
    status: S
    hv_min_cd: 50
    max_cd: 280
    max_d_cd: 140
    distribution: A3-IV
  - {category: "11", colours: [amber], cite: "Table 8 (Suppl. 2), L-category front or rear", status: S, hv_min_cd: 90, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: &di_l_field {cite: "Annex 2 Table A2-1, p. 35 (11, 11a, 11b, 11c, 12: in 20, out 80, up 15, down 15)", status: S, min_cd: 0.3, inboard_deg: 20, outboard_deg: 80, up_deg: 15, down_deg: 15, step_deg: 5, low_mount: {down_deg: 5}}}
  - {category: "11a", colours: [amber], cite: "Table 8 (Suppl. 2), L-category", status: S, hv_min_cd: 175, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_l_field}
  - {category: "11b", colours: [amber], cite: "Table 8 (Suppl. 2), L-category", status: S, hv_min_cd: 250, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_l_field}
  - {category: "11c", colours: [amber], cite: "Table 8 (Suppl. 2), L-category", status: S, hv_min_cd: 400, max_cd: 1200, max_d_cd: 600, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_l_field}
  - {category: "12", colours: [amber], cite: "Table 8 (Suppl. 2), L-category", status: S, hv_min_cd: 50, max_cd: 500, max_d_cd: 250, distribution: A3-I, low_mount_points: true, field_of_visibility: *di_l_field}
