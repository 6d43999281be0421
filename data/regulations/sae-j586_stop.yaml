# Stop lamps (SAE J586) as FMVSS No. 108 Table IX. The SAE J586 text itself was not at hand
# (SOURCES.md sections 3.1, 3.7): FMVSS 108 Table IX stands in for it. Values from
# SOURCES.md sections 3.2-3.4; [S] = CUT-FMVSS. Point names as in
# sae-j585_tail.yaml (L = negative H).
kind: requirements
standard: SAE-J586
standard_aliases: [FMVSS-108]
functions: [stop]
source: "49 CFR 571.108 (FMVSS 108) Table IX, pp. 469-470 of the 10-1-25 edition, standing in for SAE J586"
reference: "data/regulations/SOURCES.md sections 3.1-3.4, 3.7"
sae_text: "The SAE J586 text itself was not at hand (data/regulations/SOURCES.md 3.7); FMVSS 108 Table IX is used."
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml   # J578 shares the R48 red lines (TNLAB-J578 [S])
point_rule: floor_60               # every point at least 60 % of its minimum; each group total met
maximum_applies: test_points
low_mount_rule: met_at_5d
point_classes:
  "20":      [5U-20L, 5U-20R, 5D-20L, 5D-20R]
  "10UD-5":  [10U-5L, 10U-5R, 10D-5L, 10D-5R]
  "5UD-10":  [5U-10L, 5U-10R, 5D-10L, 5D-10R]
  "H-10":    [H-10L, H-10R]
  "5UD-V":   [5U-V, 5D-V]
  "H-5":     [H-5L, H-5R]
  "H-V":     [H-V]
groups:
  - {name: "1", points: [5U-20L, 5D-20L, 10U-5L, 10D-5L]}
  - {name: "2", points: [5U-10L, H-10L, 5D-10L]}
  - {name: "3", points: [5U-V, H-5L, H-V, H-5R, 5D-V]}
  - {name: "4", points: [5U-10R, H-10R, 5D-10R]}
  - {name: "5", points: [10U-5R, 10D-5R, 5U-20R, 5D-20R]}
not_checked:
  - {rule: "Maximum spot rule: the maximum not over an area larger than a 0.5 degree radius", reason: "not checked; the maximum is checked at the test points"}
  - {rule: "Stop vs taillamp ratio 5 / 3 when optically combined (S7.3.12.1)", reason: "needs two intensity grids", covered_by: ratio}
  - {rule: "Between test points (table footnote)", reason: "not checked"}
# S7.3.12.1 and Table IX [S] (SOURCES.md section 3.4): a taillamp optically combined with the stop
# lamp; the stop grid is the lamp with the stop on (the taillamp light included), the tail grid
# the taillamp alone.
ratios:
  - name: stop_to_tail
    cite: "49 CFR 571.108 S7.3.12.1 and Table IX, pp. 469-470 (CUT-FMVSS)"
    status: S
    when: "optically combined"
    denominator: {functions: [tail, rear_position], standards: [SAE-J585, FMVSS-108]}
    points_min_ratio: {"5U-V": 5, "H-5L": 5, "H-V": 5, "H-5R": 5}
    other_points_min_ratio: 3    # every other test point of Table IX
    note: "H-5L is 3 on wide vehicles (footnote 6, 2011 amendment): 5 is checked there, the stricter value; the taillamp's lowest value within 0.5 deg of a point where its maximum lies below H (Table IX) is not used: its value at the point's bin is"
categories:
  - category: "1"
    colours: [red]
    cite: "Table IX, one lighted section"
    status: S
    minima_cd: {"20": 10, "10UD-5": 16, "5UD-10": 30, "H-10": 40, "5UD-V": 70, "H-5": 80, "H-V": 80}
    group_totals_cd: {"1": 50, "2": 100, "3": 380, "4": 100, "5": 50}
    max_cd: 300
  - category: "2"
    colours: [red]
    cite: "Table IX, two lighted sections"
    status: S
    minima_cd: {"20": 12, "10UD-5": 19, "5UD-10": 35, "H-10": 47, "5UD-V": 82, "H-5": 95, "H-V": 95}
    group_totals_cd: {"1": 60, "2": 115, "3": 445, "4": 115, "5": 60}
    max_cd: 360
  - category: "3"
    colours: [red]
    cite: "Table IX, three lighted sections"
    status: S
    minima_cd: {"20": 15, "10UD-5": 22, "5UD-10": 40, "H-10": 55, "5UD-V": 95, "H-5": 110, "H-V": 110}
    group_totals_cd: {"1": 70, "2": 135, "3": 520, "4": 135, "5": 70}
    max_cd: 420
