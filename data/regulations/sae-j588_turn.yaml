# Turn signal lamps (SAE J588) as FMVSS No. 108 Table VI-a (front) and Table VII (rear). The SAE
# J588 text itself was not at hand (SOURCES.md sections 3.1, 3.7): the CFR tables stand in
# for it. Values from SOURCES.md sections 3.2-3.4; [S] = CUT-FMVSS. Point
# names as in sae-j585_tail.yaml (L = negative H).
kind: requirements
standard: SAE-J588
standard_aliases: [FMVSS-108]
functions: [turn, direction_indicator]
source: "49 CFR 571.108 (FMVSS 108) Table VI-a p. 465 (front) and Table VII p. 467 (rear), standing in for SAE J588"
reference: "data/regulations/SOURCES.md sections 3.1-3.4, 3.7"
sae_text: "The SAE J588 text itself was not at hand (data/regulations/SOURCES.md 3.7); FMVSS 108 Tables VI-a and VII are used."
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml   # J578 shares the R48 red and yellow lines (TNLAB-J578 [S])
point_rule: floor_60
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
  - {rule: "Front turn multipliers 1.5 / 2.0 / 2.5 near headlamps, fog lamps or DRLs (S7.1.1.10.4, S7.10.10.1)", reason: "depend on the lamp's spacing on the vehicle; the base Table VI-a values are checked"}
  - {rule: "Turn vs taillamp / parking / clearance lamp ratios when optically combined (S7.1.2.12.1)", reason: "need two intensity grids", covered_by: ratio}
  - {rule: "Maximum spot rule: the maximum not over an area larger than a 0.5 degree radius (Table VII)", reason: "not checked; the maximum is checked at the test points"}
  - {rule: "Between test points (table footnote)", reason: "not checked"}
# S7.1.2.12.1 and Table VII [S] (SOURCES.md section 3.4): a taillamp optically combined with the
# rear turn signal lamp; the turn grid is the lamp with the turn signal on (the taillamp light
# included), the tail grid the taillamp alone.
ratios:
  - name: rear_turn_to_tail
    cite: "49 CFR 571.108 S7.1.2.12.1 and Table VII, p. 467 (CUT-FMVSS)"
    status: S
    when: "optically combined"
    categories: [rear_1, rear_1_wide, rear_2, rear_3]
    denominator: {functions: [tail, rear_position], standards: [SAE-J585, FMVSS-108]}
    points_min_ratio: {"5U-V": 5, "H-5L": 5, "H-V": 5, "H-5R": 5}
    other_points_min_ratio: 3    # every other test point of Table VII
    note: "the taillamp's lowest value within 0.5 deg (1.0 on wide vehicles) of a point where its maximum lies below H (Table VII) is not used: its value at the point's bin is"
categories:
  - category: front_1
    colours: [amber]
    cite: "Table VI-a, one lighted section (base values); no maximum"
    status: S
    minima_cd: {"20": 25, "10UD-5": 40, "5UD-10": 75, "H-10": 100, "5UD-V": 175, "H-5": 200, "H-V": 200}
    group_totals_cd: {"1": 130, "2": 250, "3": 950, "4": 250, "5": 130}
  - category: front_2
    colours: [amber]
    cite: "Table VI-a, two lighted sections; no maximum"
    status: S
    minima_cd: {"20": 30, "10UD-5": 48, "5UD-10": 88, "H-10": 120, "5UD-V": 205, "H-5": 240, "H-V": 240}
    group_totals_cd: {"1": 155, "2": 295, "3": 1130, "4": 295, "5": 155}
  - category: front_3
    colours: [amber]
    cite: "Table VI-a, three lighted sections; no maximum"
    status: S
    minima_cd: {"20": 35, "10UD-5": 55, "5UD-10": 100, "H-10": 140, "5UD-V": 235, "H-5": 275, "H-V": 275}
    group_totals_cd: {"1": 180, "2": 340, "3": 1295, "4": 340, "5": 180}
  - category: rear_1
    colours: [red]
    cite: "Table VII, red, one lighted section"
    status: S
    minima_cd: {"20": 10, "10UD-5": 16, "5UD-10": 30, "H-10": 40, "5UD-V": 70, "H-5": 80, "H-V": 80}
    group_totals_cd: {"1": 50, "2": 100, "3": 380, "4": 100, "5": 50}
    max_cd: 300
  - category: rear_1
    colours: [amber]
    cite: "Table VII, amber, one lighted section"
    status: S
    minima_cd: {"20": 15, "10UD-5": 26, "5UD-10": 50, "H-10": 65, "5UD-V": 110, "H-5": 130, "H-V": 130}
    group_totals_cd: {"1": 80, "2": 165, "3": 610, "4": 165, "5": 80}
    max_cd: 750
  - category: rear_1_wide
    # MPV, truck, trailer or bus 2032 mm or more wide (Table VII footnote 5).
    colours: [amber]
    cite: "Table VII, amber, one lighted section, wide vehicle (footnote 5)"
    status: S
    minima_cd: {"20": 15, "10UD-5": 27, "5UD-10": 50, "H-10": 65, "5UD-V": 110, "H-5": 120, "H-V": 130}
    group_totals_cd: {"1": 84, "2": 165, "3": 590, "4": 165, "5": 84}
    max_cd: 750
  - category: rear_2
    colours: [red]
    cite: "Table VII, red, two lighted sections"
    status: S
    minima_cd: {"20": 12, "10UD-5": 19, "5UD-10": 35, "H-10": 47, "5UD-V": 82, "H-5": 95, "H-V": 95}
    group_totals_cd: {"1": 60, "2": 115, "3": 445, "4": 115, "5": 60}
    max_cd: 360
  - category: rear_2
    colours: [amber]
    cite: "Table VII, amber, two lighted sections"
    status: S
    minima_cd: {"20": 20, "10UD-5": 30, "5UD-10": 55, "H-10": 75, "5UD-V": 130, "H-5": 150, "H-V": 150}
    group_totals_cd: {"1": 100, "2": 185, "3": 710, "4": 185, "5": 100}
    max_cd: 900
  - category: rear_3
    colours: [red]
    cite: "Table VII, red, three lighted sections"
    status: S
    minima_cd: {"20": 15, "10UD-5": 22, "5UD-10": 40, "H-10": 55, "5UD-V": 95, "H-5": 110, "H-V": 110}
    group_totals_cd: {"1": 70, "2": 135, "3": 520, "4": 135, "5": 70}
    max_cd: 420
  - category: rear_3
    colours: [amber]
    cite: "Table VII, amber, three lighted sections"
    status: S
    minima_cd: {"20": 25, "10UD-5": 35, "5UD-10": 65, "H-10": 90, "5UD-V": 150, "H-5": 175, "H-V": 175}
    group_totals_cd: {"1": 120, "2": 220, "3": 825, "4": 220, "5": 120}
    max_cd: 900
