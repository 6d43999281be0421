# A bent Ø 6 mm clear PMMA light guide, 155 mm along its curve, lit by a red Lambertian LED
# (a 4 x 4 mm die, inside the face's rim, 1 µm in front of it: all its light enters and stays
# within TIR) at its input face, with prisms designed for an even luminance (`uniform: true`,
# docs/design.md "Light guide"). The guide bends in the plane across its lit side, so the image
# sees all of it; the prisms are on its back (−z), the light leaves through its front (+z)
# toward the viewer. The receiver 0.5 mm in front of the lit side measures the flux each 10 mm
# of it sends out (README.md).
# Run:  lampyris run data/samples/light-guide/scene.yaml --out out/light-guide
version: 1
units: mm
materials:
  clear_pmma: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.95, thickness_mm: 100}}
geometry:
  - generate: light_guide
    name: Guide
    path_mm: [[0, 0, 0], [80, 0, 0], [150, 25, 0]]
    diameter_mm: 6
    prisms: {pitch_mm: 1, uniform: true, angle_deg: 45, side: [0, 0, -1]}
    material: clear_pmma
    tessellation: {chordal_mm: 0.01, angular_deg: 5}
sources:
  - {name: led, position: [-0.001, 0, 0], axis: [1, 0, 0], up: [0, 0, 1], emitter_mm: [4, 4], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity:
    axis: [0, 0, 1]
    up: [0, 1, 0]
    right: [1, 0, 0]
    h_deg: [-89, 89, 2]
    v_deg: [-89, 89, 2]
  images:
    - {name: lit_side, view: {h_deg: 0, v_deg: 0}, center: [75, 10, 0], pixels: [680, 180], pixel_mm: 0.25}
  illuminance:
    - name: along
      rectangle: {center: [80, 8, 3.5], normal: [0, 0, -1], up: [1, 0, 0], size: [46, 150]}
      pixels: [1, 15]
      method: photons
trace: {max_bounces: 100000, photons_per_pass: 250000, seed: 29}
