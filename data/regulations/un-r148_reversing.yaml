# UN R148 reversing lamp (formerly R23). Values: SOURCES.md section 2.4;
# [S] = CUT-R148. Figure A3-V gives minimum values in cd, not percentages.
kind: requirements
standard: UN-R148
functions: [reversing, backup]
source: "UN R148 01 series: Table 10 p. 25; section 5.8.7; Figure A3-V p. 42"
reference: "data/regulations/SOURCES.md section 2.4"
status: S
convention: vertical_polar   # [U] for R148 signal lamps (SOURCES.md 5.1)
figures: un-r148_figures.yaml
colour_file: un-r48_colours.yaml
point_rule: full
rounding: floor_3_significant
maximum_applies: everywhere
not_checked:
  - {rule: "Between points: no value below 50 % of the lower of two neighbouring minima (Annex 3 section 1.2)", reason: "only on visual suspicion of local variations; not checked"}
  - {rule: "Lamp intended only for pairs: checked only up to 30 degrees inwards, 25 cd there (section 5.8.1)", reason: "the full Figure A3-V grid is checked"}
  - {rule: "Coordinate tolerance 0.25 degrees (section 4.8.1.8.3)", reason: "applies only if results are challenged"}
categories:
  - category: ""
    colours: [white]
    cite: "Table 10, p. 25; Figure A3-V, p. 42; no field of geometric visibility (section 5.8.2)"
    status: S
    hv_min_cd: 80
    distribution: A3-V
    maxima:
      - {v_min_deg: 0, max_cd: 300}     # at or above the H plane
      - {v_min_deg: -5, max_cd: 600}    # below H, down to 5 D
      - {max_cd: 8000}                  # below 5 D
