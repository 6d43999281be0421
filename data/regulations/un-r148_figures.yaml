# UN R148 Annex 3 standard light distributions, shared by the function files of this folder.
# Every value is from SOURCES.md (section given per figure). Points are
# [H, V, value] in degrees of the project's (H, V) (vertical_polar, docs/scene-file.md, `intensity`):
# V > 0 up, H > 0 toward `right` of the lamp frame. `unit` says whether a value is a percent of
# the function's H-V minimum or an absolute minimum in cd.
kind: figures
standard: UN-R148
figures:
  A3-I:
    cite: "R148 01 series Figure A3-I, p. 40 (00 series p. 42); data/regulations/SOURCES.md section 1.1"
    status: S
    unit: percent_of_hv_min
    points:
      - [-5, 10, 20]
      - [5, 10, 20]
      - [-20, 5, 10]
      - [-10, 5, 20]
      - [0, 5, 70]
      - [10, 5, 20]
      - [20, 5, 10]
      - [-10, 0, 35]
      - [-5, 0, 90]
      - [0, 0, 100]
      - [5, 0, 90]
      - [10, 0, 35]
      - [-20, -5, 10]
      - [-10, -5, 20]
      - [0, -5, 70]
      - [10, -5, 20]
      - [20, -5, 10]
      - [-5, -10, 20]
      - [5, -10, 20]
  A3-III:
    cite: "R148 01 series Figure A3-III, p. 41 (S3, S4); data/regulations/SOURCES.md section 2.2; cross-checked by ALT-APP"
    status: S
    unit: percent_of_hv_min
    points:
      - [-10, 10, 32]
      - [0, 10, 64]
      - [10, 10, 32]
      - [-10, 5, 64]
      - [-5, 5, 100]
      - [0, 5, 100]
      - [5, 5, 100]
      - [10, 5, 64]
      - [-10, 0, 64]
      - [-5, 0, 100]
      - [0, 0, 100]
      - [5, 0, 100]
      - [10, 0, 64]
      - [-10, -5, 64]
      - [-5, -5, 100]
      - [0, -5, 100]
      - [5, -5, 100]
      - [10, -5, 64]
  A3-IV:
    # Side direction indicator category 6. H is measured outwards from the rearward direction
    # parallel to the vehicle side: set the lamp frame's axis rearward along the side and its
    # `right` outward. 100 % is at H = 5, V = 0 (Annex 3 section 2.4). Not symmetric.
    cite: "R148 01 series Figure A3-IV, p. 41; Annex 3 section 2.4; data/regulations/SOURCES.md section 2.3"
    status: S
    unit: percent_of_hv_min
    points:
      - [5, 30, 20]
      - [60, 30, 20]
      - [30, 20, 30]
      - [20, 15, 30]
      - [5, 10, 40]
      - [10, 10, 40]
      - [5, 5, 60]
      - [10, 5, 60]
      - [5, 0, 100]
      - [10, 0, 80]
      - [20, 0, 40]
      - [5, -5, 60]
      - [10, -5, 60]
      - [20, -5, 40]
      - [30, -5, 20]
      - [60, -5, 20]
  A3-V:
    cite: "R148 01 series Figure A3-V, p. 42 (reversing lamp, minimum values in cd); data/regulations/SOURCES.md section 2.4"
    status: S
    unit: cd
    points:
      - [-10, 10, 10]
      - [0, 10, 15]
      - [10, 10, 10]
      - [-45, 5, 15]
      - [-10, 5, 20]
      - [0, 5, 25]
      - [10, 5, 20]
      - [45, 5, 15]
      - [-45, 0, 15]
      - [-30, 0, 25]
      - [-10, 0, 50]
      - [0, 0, 80]
      - [10, 0, 50]
      - [30, 0, 25]
      - [45, 0, 15]
      - [-45, -5, 15]
      - [-30, -5, 25]
      - [-10, -5, 50]
      - [0, -5, 80]
      - [10, -5, 50]
      - [30, -5, 25]
      - [45, -5, 15]
  A3-VI:
    # Rear fog lamp: at least 150 cd along H from 10 L to 10 R and along V from 5 D to 5 U.
    # The requirement holds along the whole line; it is checked at every 0.5 degrees.
    cite: "R148 01 series Table 11, p. 26 and Figure A3-VI, p. 42; data/regulations/SOURCES.md section 2.5"
    status: S
    unit: cd
    lines:
      - {from: [-10, 0], to: [10, 0], step_deg: 0.5, value: 150}
      - {from: [0, -5], to: [0, 5], step_deg: 0.5, value: 150}
