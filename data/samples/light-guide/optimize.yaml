# The depth profile of a straight Ø 6 mm PMMA light guide, 200 mm long, optimised for an even
# lit side (issue 30; lampyris optimize, docs/cli.md): four control depths, spread evenly from the
# first prism to the last and linear between them, varied for the most uniform illuminance in
# 10 mm cells of a receiver 0.5 mm over the lit side (min / max of the cells: most_uniform).
# Run:  lampyris optimize data/samples/light-guide/optimize.yaml --out out/light-guide-optimize
version: 1
units: mm
materials:
  pmma: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.95, thickness_mm: 100}}
geometry:
  - generate: light_guide
    name: Guide
    path_mm: [[0, 0, 0], [200, 0, 0]]
    diameter_mm: 6
    prisms: {pitch_mm: 1, depth_mm: [0.1, 0.2, 0.3, 0.4], angle_deg: 45, side: [0, 0, -1]}
    material: pmma
    tessellation: {chordal_mm: 0.01, angular_deg: 5}
sources:
  - {name: led, position: [-0.001, 0, 0], axis: [1, 0, 0], up: [0, 0, 1], emitter_mm: [0.5, 0.5], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 10}}
detectors:
  illuminance:
    - {name: lit, rectangle: {center: [100, 0, 3.5], normal: [0, 0, -1], up: [1, 0, 0], size: [40, 180]},
       pixels: [1, 18], method: photons}
trace: {max_bounces: 100000, photons_per_pass: 250000, seed: 29, target_noise: 0.015, max_seconds: 120}
optimize:
  vary:
    - {key: geometry.Guide.prisms.depth_mm, range: [0.02, 0.45]}
  goal: most_uniform
  receiver: lit
  method: bobyqa
  evaluations: 24
  per_evaluation: {target_noise: 0.03, max_seconds: 20}
