# Backup (reversing) lamps, FMVSS No. 108 Table XII. Values from SOURCES.md
# section 3.6; [S] = CUT-FMVSS. Point names as in sae-j585_tail.yaml (L = negative H). The
# values for each lamp of a two-lamp system equal UN R148 Figure A3-V (SOURCES.md 2.4).
kind: requirements
standard: FMVSS-108
functions: [backup, reversing]
source: "49 CFR 571.108 (FMVSS 108) Table XII, p. 472 of the 10-1-25 edition"
reference: "data/regulations/SOURCES.md section 3.6"
status: S
convention: vertical_polar   # [U]: FMVSS does not say screen or sphere (SOURCES.md 5.2)
colour_file: un-r48_colours.yaml
point_rule: group_alternative
maximum_applies: test_points
groups:
  - {name: "1", points: [5U-45L, H-45L, 5D-45L]}
  - {name: "2", points: [H-30L, 5D-30L]}
  - {name: "3", points: [10U-10L, 5U-10L, 10U-V, 5U-V, 10U-10R, 5U-10R]}
  - {name: "4", points: [H-10L, 5D-10L, H-V, 5D-V, H-10R, 5D-10R]}
  - {name: "5", points: [H-30R, 5D-30R]}
  - {name: "6", points: [5U-45R, H-45R, 5D-45R]}
not_checked:
  - {rule: "Colour", reason: "[U] the reference gives no colour for US backup lamps; white (as UN R148 section 5.8.7) is checked"}
  - {rule: "Between test points (table footnote)", reason: "not checked"}
categories:
  - category: each_of_two
    colours: [white]
    cite: "Table XII, each lamp of a two-lamp system"
    status: S
    minima_cd: {"5U-45L": 15, "H-45L": 15, "5D-45L": 15, "H-30L": 25, "5D-30L": 25,
                "10U-10L": 10, "5U-10L": 20, "10U-V": 15, "5U-V": 25, "10U-10R": 10, "5U-10R": 20,
                "H-10L": 50, "5D-10L": 50, "H-V": 80, "5D-V": 80, "H-10R": 50, "5D-10R": 50,
                "H-30R": 25, "5D-30R": 25, "5U-45R": 15, "H-45R": 15, "5D-45R": 15}
    group_totals_cd: {"1": 45, "2": 50, "3": 100, "4": 360, "5": 50, "6": 45}
    maxima:
      - {v_min_deg: 0, max_cd: 300}   # every U and H point; none printed at the 5D points
  - category: single
    colours: [white]
    cite: "Table XII, single-lamp system"
    status: S
    minima_cd: {"5U-45L": 30, "H-45L": 30, "5D-45L": 30, "H-30L": 50, "5D-30L": 50,
                "10U-10L": 20, "5U-10L": 40, "10U-V": 30, "5U-V": 50, "10U-10R": 20, "5U-10R": 40,
                "H-10L": 100, "5D-10L": 100, "H-V": 160, "5D-V": 160, "H-10R": 100, "5D-10R": 100,
                "H-30R": 50, "5D-30R": 50, "5U-45R": 30, "H-45R": 30, "5D-45R": 30}
    group_totals_cd: {"1": 90, "2": 100, "3": 200, "4": 720, "5": 100, "6": 90}
    maxima:
      - {v_min_deg: 0, max_cd: 600}
