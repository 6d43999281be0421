# High-mounted stop lamp as FMVSS No. 108 Table XV (filed under SAE-J586 / FMVSS-108: the SAE
# text was not at hand, SOURCES.md 3.7). Values: SOURCES.md section 3.5;
# [S] = CUT-FMVSS. Point names as in sae-j585_tail.yaml (L = negative H).
kind: requirements
standard: SAE-J586
standard_aliases: [FMVSS-108]
functions: [high_mounted_stop, chmsl]
source: "49 CFR 571.108 (FMVSS 108) Table XV, p. 476 of the 10-1-25 edition"
reference: "data/regulations/SOURCES.md section 3.5"
sae_text: "The SAE text itself was not at hand (data/regulations/SOURCES.md 3.7); FMVSS 108 Table XV is used."
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml
point_rule: floor_60
maximum_applies: test_points   # all test points lie in the rectangle 10U-10L ... 5D-10R
groups:
  - {name: "1", points: [5U-V, H-5L, H-V, H-5R, 5D-V]}
  - {name: "2", points: [5U-5R, 5U-10R, H-10R, 5D-10R, 5D-5R]}
  - {name: "3", points: [5U-5L, 5U-10L, H-10L, 5D-10L, 5D-5L]}
  - {name: "4", points: [10U-10L, 10U-V, 10U-10R]}
not_checked:
  - {rule: "Maximum spot rule: 0.25 degree radius within the rectangle 10U-10L ... 5D-10R", reason: "not checked; the maximum is checked at the test points"}
  - {rule: "Measured at 3 m or more", reason: "a far-field grid is checked"}
  - {rule: "Between test points (table footnote)", reason: "not checked"}
categories:
  - category: ""
    colours: [red]
    cite: "Table XV; no 750 mm relief"
    status: S
    minima_cd: {"5U-V": 25, "H-5L": 25, "H-V": 25, "H-5R": 25, "5D-V": 25,
                "5U-5R": 25, "5U-10R": 16, "H-10R": 16, "5D-10R": 16, "5D-5R": 25,
                "5U-5L": 25, "5U-10L": 16, "H-10L": 16, "5D-10L": 16, "5D-5L": 25,
                "10U-10L": 8, "10U-V": 16, "10U-10R": 8}
    group_totals_cd: {"1": 125, "2": 98, "3": 98, "4": 32}
    max_cd: 160
