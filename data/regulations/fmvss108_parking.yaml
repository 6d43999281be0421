# Parking lamps, FMVSS No. 108 Table XIV (one lighted section). Values from
# SOURCES.md sections 3.2-3.4; [S] = CUT-FMVSS. Point names as in
# sae-j585_tail.yaml (L = negative H).
kind: requirements
standard: FMVSS-108
functions: [parking]
source: "49 CFR 571.108 (FMVSS 108) Table XIV, p. 475 of the 10-1-25 edition"
reference: "data/regulations/SOURCES.md sections 3.2-3.4"
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml
point_rule: group_alternative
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
  - {rule: "Colour", reason: "[U] the reference gives no colour for US parking lamps; white and amber are both accepted"}
  - {rule: "Between test points (table footnote)", reason: "not checked"}
categories:
  - category: ""
    colours: [amber, white]
    cite: "Table XIV, one lighted section"
    status: S
    minima_cd: {"20": 0.4, "10UD-5": 0.8, "5UD-10": 0.8, "H-10": 1.4, "5UD-V": 2.8, "H-5": 3.6, "H-V": 4.0}
    group_totals_cd: {"1": 2.4, "2": 3.0, "3": 16.8, "4": 3.0, "5": 2.4}
    maxima:
      - {v_min_deg: 0, max_cd: 125}   # U and H points
      - {max_cd: 250}                 # D points
