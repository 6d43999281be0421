# A room lit by one downlight (the seed's figure 1b): 4 m × 3 m × 2.8 m, white walls and ceiling
# (ρ = 0.8), a grey floor (ρ = 0.3), a 3000 lm Lambertian LED at the ceiling's centre. The floor
# receiver lies on the floor (what lands on it is counted) and a desk-height one, 0.75 m up,
# blocks nothing. Both are traced bidirectionally (method auto: most of their light arrives
# directly or after a diffuse reflection; the plan notes in run.json give the shares).
# Run: lampyris run scene.yaml --out out
version: 1
units: m
materials:
  white: {type: lambert, reflectance: 0.8}
  floor: {type: lambert, reflectance: 0.3}
geometry:
  - name: walls
    shape: {type: box, min: [-2, -1.5, 0], max: [2, 1.5, 2.8]}
    material: white
  - name: floor
    shape: {type: rectangle, center: [0, 0, 0.0005], normal: [0, 0, 1], up: [0, 1, 0], size: [3.999, 2.999]}
    material: floor
sources:
  - name: downlight
    position: [0, 0, 2.79]
    axis: [0, 0, -1]
    emitter_mm: [20, 20]
    flux_lm: 3000
    distribution: lambertian
    spectrum: {blackbody_k: 4000}
detectors:
  illuminance:
    - name: floor
      rectangle: {center: [0, 0, 0.0005], normal: [0, 0, 1], up: [0, 1, 0], size: [4, 3]}
      pixels: [40, 30]
    - name: desk
      rectangle: {center: [0, 0, 0.75], normal: [0, 0, 1], up: [0, 1, 0], size: [4, 3]}
      pixels: [40, 30]
trace: {photons_per_pass: 200000, target_noise: 0.02, max_seconds: 60, seed: 1}
