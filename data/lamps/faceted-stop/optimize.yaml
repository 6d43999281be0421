# The faceted stop lamp's optimisation (issue 30; lampyris optimize, docs/cli.md): the same three
# LEDs and plain lens as lamp.yaml, but every cup starts collimating (spread [0, 0]: it fails the
# wide points of UN R148 S1) with one spread for all its facets, tied across the three cups. The
# optimiser searches that spread for the least LED flux that passes S1 with confidence.
# Run:  lampyris optimize data/lamps/faceted-stop/optimize.yaml --out out/faceted-stop-optimize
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
  - {generate: reflector, name: Cup1, source: led1, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [0, 0],
     aim_deg: [0, 0], material: aluminium}
  - {generate: reflector, name: Cup2, source: led2, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [0, 0],
     aim_deg: [0, 0], material: aluminium}
  - {generate: reflector, name: Cup3, source: led3, focal_mm: 4, aperture_mm: [30, 30], facets: [3, 3],
     spread_deg: [0, 0],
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
  max_seconds: 60
  seed: 1
  photons_per_pass: 200000
optimize:
  vary:
    - {key: [geometry.Cup1.spread_deg, geometry.Cup2.spread_deg, geometry.Cup3.spread_deg],
       range: [[0, 0], [60, 30]]}
    - {key: [sources.led1.flux_lm, sources.led2.flux_lm, sources.led3.flux_lm], range: [1, 60]}
  goal: least_flux
  method: bobyqa
  evaluations: 20
  per_evaluation: {target_noise: 0.03, max_seconds: 5}
