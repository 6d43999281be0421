# Taillamps (SAE J585) as FMVSS No. 108 Table VIII. The SAE J585 text itself was not at hand
# (SOURCES.md sections 3.1, 3.7): the 2007 FMVSS 108 rewrite wrote the SAE requirements
# into the standard's text (FR-2007 [P]), so the CFR table stands in for J585. Values from
# SOURCES.md sections 3.2-3.4; [S] = CUT-FMVSS (CFR 10-1-25 page images).
# Point names: vertical then horizontal; U/R positive, L = negative H (R/L as seen by an
# observer behind the lamp looking along its beam, S14.2.1.4 = the lamp frame's `right`).
kind: requirements
standard: SAE-J585
standard_aliases: [FMVSS-108]
functions: [tail, rear_position]
source: "49 CFR 571.108 (FMVSS 108) Table VIII, p. 468 of the 10-1-25 edition, standing in for SAE J585"
reference: "data/regulations/SOURCES.md sections 3.1-3.4, 3.7"
sae_text: "The SAE J585 text itself was not at hand (data/regulations/SOURCES.md 3.7); FMVSS 108 Table VIII is used."
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml   # J578 shares the R48 red lines (TNLAB-J578 [S], SOURCES.md 4.2)
point_rule: group_alternative      # Table VIII: a group meeting its total excuses its points (no floor)
maximum_applies: test_points
low_mount_rule: met_at_5d          # reference axis below 750 mm: requirements below 5 D may be met at 5 D
point_classes: &classes
  "20":      [5U-20L, 5U-20R, 5D-20L, 5D-20R]
  "10UD-5":  [10U-5L, 10U-5R, 10D-5L, 10D-5R]
  "5UD-10":  [5U-10L, 5U-10R, 5D-10L, 5D-10R]
  "H-10":    [H-10L, H-10R]
  "5UD-V":   [5U-V, 5D-V]
  "H-5":     [H-5L, H-5R]
  "H-V":     [H-V]
groups: &groups
  - {name: "1", points: [5U-20L, 5D-20L, 10U-5L, 10D-5L]}
  - {name: "2", points: [5U-10L, H-10L, 5D-10L]}
  - {name: "3", points: [5U-V, H-5L, H-V, H-5R, 5D-V]}
  - {name: "4", points: [5U-10R, H-10R, 5D-10R]}
  - {name: "5", points: [10U-5R, 10D-5R, 5U-20R, 5D-20R]}
not_checked:
  - {rule: "Between test points: not less than the lower minimum of the two nearest points (table footnote)", reason: "not checked"}
  - {rule: "Stop / turn vs taillamp ratios when optically combined (S7.3.12.1, S7.1.2.12.1)", reason: "needs two intensity grids", covered_by: ratio}
  - {rule: "Lighted sections: which column applies (section spacing)", reason: "chosen by the category: 1, 2 or 3 sections"}
  - {rule: "Maximum for 2 and 3 sections: at H and above, or everywhere", reason: "[U] the reference states 'at H and above' for the one-section column only; 20 and 25 cd are checked at every test point"}
categories:
  - category: "1"
    colours: [red]
    cite: "Table VIII, one lighted section"
    status: S
    minima_cd: {"20": 0.3, "10UD-5": 0.4, "5UD-10": 0.8, "H-10": 0.8, "5UD-V": 1.8, "H-5": 2.0, "H-V": 2.0}
    group_totals_cd: {"1": 1.4, "2": 2.4, "3": 9.6, "4": 2.4, "5": 1.4}
    maxima: [{v_min_deg: 0, max_cd: 18}]   # 18 cd at H and above
  - category: "2"
    colours: [red]
    cite: "Table VIII, two lighted sections"
    status: S
    minima_cd: {"20": 0.5, "10UD-5": 0.7, "5UD-10": 1.4, "H-10": 1.4, "5UD-V": 3.1, "H-5": 3.5, "H-V": 3.5}
    group_totals_cd: {"1": 2.4, "2": 4.2, "3": 16.8, "4": 4.2, "5": 2.4}
    max_cd: 20
  - category: "3"
    colours: [red]
    cite: "Table VIII, three lighted sections"
    status: S
    minima_cd: {"20": 0.7, "10UD-5": 1.0, "5UD-10": 2.0, "H-10": 2.0, "5UD-V": 4.5, "H-5": 5.0, "H-V": 5.0}
    group_totals_cd: {"1": 3.5, "2": 6.0, "3": 24.0, "4": 6.0, "5": 3.5}
    max_cd: 25
