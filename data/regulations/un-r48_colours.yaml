# Colour of the light emitted, CIE 1931 (x, y): UN R48 (EU Official Journal copy, section 2.29
# in that version; 2.30 in later numbering). Source: SOURCES.md section 4.1,
# status [P] for the line equations and corner points; the "inside" senses are read from the
# corner points. Each line is  coef_x * x + coef_y * y  (op)  rhs.  The spectral-locus and
# purple-line edges need no test: no real light lies outside them.
# White is not convex: its corner W5 is reflex (the turn at W5 has the opposite sign of the
# other five), so the literal intersection of its six half-planes would cut off W1 and W6.
# W45 and W56 therefore form one condition (`either: W45/W56`): inside when inside either line.
# Every printed corner is then inside or on every condition (tests/regulation/test_color.cpp).
# The SAE/FMVSS files use these same boundaries: TNLAB-J578 [S] reports that SAE J578 shares
# the R48 corner points and key lines for red, yellow (amber) and white (SOURCES.md 4.2).
kind: colours
colours:
  white:
    cite: "UN R48 section 2.29 (EU OJ copy, R48-OJ); data/regulations/SOURCES.md section 4.1"
    status: P
    lines:
      - {name: "W12 green", line: "y = 0.150 + 0.640x", coef_x: -0.640, coef_y: 1, op: "<=", rhs: 0.150}
      - {name: "W23 yellowish green", line: "y = 0.440", coef_x: 0, coef_y: 1, op: "<=", rhs: 0.440}
      - {name: "W34 yellow", line: "x = 0.500", coef_x: 1, coef_y: 0, op: "<=", rhs: 0.500}
      - {name: "W45 reddish purple", line: "y = 0.382", coef_x: 0, coef_y: 1, op: ">=", rhs: 0.382, either: "W45/W56"}
      - {name: "W56 purple", line: "y = 0.050 + 0.750x", coef_x: -0.750, coef_y: 1, op: ">=", rhs: 0.050, either: "W45/W56"}
      - {name: "W61 blue", line: "x = 0.310", coef_x: 1, coef_y: 0, op: ">=", rhs: 0.310}
    corners: [[0.310, 0.348], [0.453, 0.440], [0.500, 0.440], [0.500, 0.382], [0.443, 0.382], [0.310, 0.283]]
  amber:
    cite: "UN R48 section 2.29 (EU OJ copy, R48-OJ); data/regulations/SOURCES.md section 4.1"
    status: P
    aliases: [yellow]
    lines:
      - {name: "A12 green", line: "y = x - 0.120", coef_x: -1, coef_y: 1, op: "<=", rhs: -0.120}
      - {name: "A34 red", line: "y = 0.390", coef_x: 0, coef_y: 1, op: ">=", rhs: 0.390}
      - {name: "A41 white", line: "y = 0.790 - 0.670x", coef_x: 0.670, coef_y: 1, op: ">=", rhs: 0.790}
    corners: [[0.545, 0.425], [0.560, 0.440], [0.609, 0.390], [0.597, 0.390]]
  red:
    cite: "UN R48 section 2.29 (EU OJ copy, R48-OJ); data/regulations/SOURCES.md section 4.1"
    status: P
    lines:
      - {name: "R12 yellow", line: "y = 0.335", coef_x: 0, coef_y: 1, op: "<=", rhs: 0.335}
      - {name: "R41 purple", line: "y = 0.980 - x", coef_x: 1, coef_y: 1, op: ">=", rhs: 0.980}
    corners: [[0.645, 0.335], [0.665, 0.335], [0.735, 0.265], [0.721, 0.259]]
  selective_yellow:
    # [U] for signal lamps: older ECE texts used y >= 0.966 - x with y <= 0.992 - x; which form
    # applies to which lamp in the current R48/R148 was not confirmed (SOURCES.md 4.1).
    cite: "UN R48 section 2.29 (EU OJ copy, R48-OJ) as printed in that version; data/regulations/SOURCES.md section 4.1"
    status: U
    lines:
      - {name: "SY12 green", line: "y = 1.290x - 0.100", coef_x: -1.290, coef_y: 1, op: "<=", rhs: -0.100}
      - {name: "SY34 red", line: "y = 0.138 + 0.580x", coef_x: -0.580, coef_y: 1, op: ">=", rhs: 0.138}
      - {name: "SY45 yellowish white", line: "y = 0.440", coef_x: 0, coef_y: 1, op: ">=", rhs: 0.440}
      - {name: "SY51 white", line: "y = 0.940 - x", coef_x: 1, coef_y: 1, op: ">=", rhs: 0.940}
    corners: [[0.454, 0.486], [0.480, 0.519], [0.545, 0.454], [0.521, 0.440], [0.500, 0.440]]
