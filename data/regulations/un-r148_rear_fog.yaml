# UN R148 rear fog lamps F1 (steady) and F2 (variable). Values: SOURCES.md
# section 2.5; [S] = CUT-R148.
kind: requirements
standard: UN-R148
functions: [rear_fog]
source: "UN R148 01 series: Table 11 p. 26; section 5.9.7; Figure A3-VI p. 42"
reference: "data/regulations/SOURCES.md sections 1, 2.5"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
not_checked:
  - {rule: "75 cd inside the rhombus +-10 H, +-5 V off the axes (Annex 3 section 2.6)", reason: "only if local variations are suspected; not checked"}
  - {rule: "Apparent surface at most 140 cm2", reason: "a property of the lamp geometry, not of the grid"}
  - {rule: "F2 night maximum 300 cd (section 4.8.3.4.2)", reason: "check the night grid as F1", covered_by: night}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
categories:
  - {category: F1, colours: [red], cite: "Table 11, p. 26; no field of geometric visibility (section 5.9.2)", status: S, hv_min_cd: 150, max_cd: 300, distribution: A3-VI}
  - {category: F2, colours: [red], cite: "Table 11, p. 26; no field of geometric visibility (section 5.9.2)", status: S, hv_min_cd: 150, max_cd: 840, distribution: A3-VI,
     night: {steady_category: F1, cite: "section 4.8.3.4.2; Table 11, p. 26 (night maximum 300 cd as F1)", status: S}}
