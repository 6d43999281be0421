# Sample rear combination lamp: STEP from apps/tools/make_sample_lamp --rear-combination (housing
# with three sections, 24 metallised paraboloid cups, LED board, PMMA lenses with pillow optics on
# their inner faces). Tail and stop share 12 red LEDs behind Lens_Red (red PMMA), driven at two
# currents: the flux factors of `functions` (stop 1.0, tail 0.12 of the nominal flux_lm). The turn
# signal has 6 amber LEDs and the reversing lamp 6 white ones, each in its own cups behind a clear
# PMMA lens. The lamp looks rearward along -y; up is +z; +x is the vehicle's right (outboard for a
# right lamp). Regenerate the STEP and leds.json: make_sample_lamp --rear-combination
# data/lamps/rear-combination/lamp.step (see README.md).
# Main job:  lampyris evaluate data/lamps/rear-combination/lamp.yaml --out out/rear-combination
version: 1
units: mm
geometry:
  - step: lamp.step
    tessellation: {chordal_mm: 0.01, angular_deg: 5}
    assign:                          # first matching rule wins
      - {name: "Lens_Red*", material: red_pmma}
      - {name: "Lens_Clear*", material: clear_pmma}
      - {color: "#C8C8C8", material: aluminium}
      - {layer: ELECTRONICS, material: pcb}
      - {default: housing_black}
materials:
  aluminium: {type: mirror, reflectance: 0.88}
  housing_black: {type: lambert, reflectance: 0.04}
  pcb: {type: lambert, reflectance: 0.15}
  red_pmma:
    type: dielectric
    ior: {cauchy: [1.4767, 0.00435]}   # PMMA, B in µm²
    internal_transmittance: {file: ../../materials/red_pmma_3mm.csv, thickness_mm: 3}
  clear_pmma: {type: dielectric, ior: {cauchy: [1.4767, 0.00435]}}   # no absorption: the LEDs give the colour
sources:                             # nominal fluxes: stop current for red, the only current for amber and white
  - {name: red1, type: led, position: [30, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red2, type: led, position: [56, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red3, type: led, position: [82, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red4, type: led, position: [108, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red5, type: led, position: [30, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red6, type: led, position: [56, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red7, type: led, position: [82, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red8, type: led, position: [108, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red9, type: led, position: [30, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red10, type: led, position: [56, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red11, type: led, position: [82, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: red12, type: led, position: [108, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 6.8, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: amber1, type: led, position: [-30, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: amber2, type: led, position: [-4, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: amber3, type: led, position: [-30, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: amber4, type: led, position: [-4, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: amber5, type: led, position: [-30, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: amber6, type: led, position: [-4, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 22, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 15}}
  - {name: white1, type: led, position: [-97, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
  - {name: white2, type: led, position: [-71, -0.05, 26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
  - {name: white3, type: led, position: [-97, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
  - {name: white4, type: led, position: [-71, -0.05, 0], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
  - {name: white5, type: led, position: [-97, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
  - {name: white6, type: led, position: [-71, -0.05, -26], axis: [0, -1, 0], up: [0, 0, 1], emitter_mm: [1.0, 1.0],
     flux_lm: 24, distribution: lambertian, spectrum: {blackbody_k: 5000}}
detectors:
  intensity:
    axis: [0, -1, 0]
    up: [0, 0, 1]
    right: [1, 0, 0]
    h_deg: [-80, 80, 1]              # the position and turn fields reach 80 deg outboard
    v_deg: [-15, 15, 1]
    convention: vertical_polar
functions:                           # DESIGN.md section 9: one trace, a far field per function
  - name: stop
    regulation: {standard: UN-R148, function: stop, category: S1, color: red}
    sources: {"red*": 1.0}
  - name: tail
    regulation: {standard: UN-R148, function: rear_position, category: R1, color: red}
    sources: {"red*": 0.12}          # the same LEDs at 12 % of the stop flux: stop/tail 8.3:1
  - name: turn
    regulation: {standard: UN-R148, function: direction_indicator, category: "2a", color: amber}
    sources: {"amber*": 1.0}
  - name: reversing
    regulation: {standard: UN-R148, function: reversing, color: white}
    sources: {"white*": 1.0}
trace:
  method: auto
  target_noise: 0.02
  max_seconds: 120
  seed: 1
  photons_per_pass: 500000
