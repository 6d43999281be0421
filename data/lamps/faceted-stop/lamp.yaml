# A stop lamp from a design spec alone (issue 29): three red LEDs, each in a faceted cup generated
# around it (generate: reflector), behind a plain red PMMA plate. No CAD: the cups' facets are
# computed from what they must do (docs/design.md, "Faceted reflector"). The four corner facets of
# each cup spread wide for the outer points of the UN R148 S1 distribution; the others fill the
# centre. The lamp looks along +z; up is +y; +x is its right.
# Main job:  lampyris evaluate data/lamps/faceted-stop/lamp.yaml --out out/faceted-stop
version: 1
units: mm
sources:
  - {name: led1, type: led, position: [-32, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1.0, 1.0],
     flux_lm: 15, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: led2, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1.0, 1.0],
     flux_lm: 15, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: led3, type: led, position: [32, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1.0, 1.0],
     flux_lm: 15, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
geometry:
  # Facets row by row from the top, each row left to right: wide corners, a narrow cross.
  - {generate: reflector, name: Cup1, source: led1, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [[50, 26], [24, 14], [50, 26], [24, 14], [24, 14], [24, 14], [50, 26], [24, 14], [50, 26]],
     aim_deg: [0, 0], material: aluminium}
  - {generate: reflector, name: Cup2, source: led2, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [[50, 26], [24, 14], [50, 26], [24, 14], [24, 14], [24, 14], [50, 26], [24, 14], [50, 26]],
     aim_deg: [0, 0], material: aluminium}
  - {generate: reflector, name: Cup3, source: led3, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [[50, 26], [24, 14], [50, 26], [24, 14], [24, 14], [24, 14], [50, 26], [24, 14], [50, 26]],
     aim_deg: [0, 0], material: aluminium}
  - name: Lens
    shape: {type: box, min: [-60, -35, 26], max: [60, 35, 29]}
    material: red_pmma
materials:
  aluminium: {type: mirror, reflectance: 0.88}
  red_pmma:
    type: dielectric
    ior: {cauchy: [1.4767, 0.00435]}   # PMMA, B in µm²
    internal_transmittance: {file: ../../materials/red_pmma_3mm.csv, thickness_mm: 3}
detectors:
  intensity:
    axis: [0, 0, 1]
    up: [0, 1, 0]
    right: [1, 0, 0]
    h_deg: [-45, 45, 1]
    v_deg: [-15, 15, 1]
    convention: vertical_polar
regulation:
  standard: UN-R148
  function: stop
  category: S1
  color: red
trace:
  method: auto
  target_noise: 0.02
  max_seconds: 120
  seed: 1
  photons_per_pass: 500000
