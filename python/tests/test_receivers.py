"""Illuminance receivers, part irradiance and path classes through the API.

A Lambertian LED (I₀ = Φ/π along its axis) 100 mm above a 200 × 200 mm black plate with a
receiver of 4 × 4 cells lying on it: each cell's illuminance against E = I₀·h²/d⁴ averaged over
the cell (a 64 × 64 midpoint sum), within 5 of the run's own rel_noise (30 passes: t₂₉ tails,
P(|t| > 5) ≈ 2.4e-5 per cell, < 1e-3 over the 16 cells; fixed seed). The plate absorbs exactly
what lands on the receiver, so its absorbed power is the receiver's flux times the source's W/lm
(run.json), within their noise; every light path there is direct, one path class holding all
the receiver's flux. The arrays equal what result.save writes (illuminance_<name>.csv,
part_irradiance.csv)."""
import csv
import json
import math

import numpy as np
import pytest

import lampyris
from conftest import write_scene

FLUX_LM, HEIGHT_MM, SIZE_MM, CELLS = 100.0, 100.0, 200.0, 4

PLATE = f"""version: 1
materials:
  black: {{type: absorber}}
geometry:
  - {{name: Plate, shape: {{type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],
     size: [{SIZE_MM}, {SIZE_MM}]}}, material: black}}
sources:
  - {{name: led, position: [0, 0, {HEIGHT_MM}], axis: [0, 0, -1], flux_lm: {FLUX_LM}, distribution: lambertian,
     spectrum: {{peak_nm: 625, fwhm_nm: 18}}}}
detectors:
  illuminance:
    - name: floor
      rectangle: {{center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [{SIZE_MM}, {SIZE_MM}]}}
      pixels: [{CELLS}, {CELLS}]
  part_irradiance: {{parts: [Plate], patch_mm: 50}}
trace: {{photons_per_pass: 20000, min_passes: 30, max_passes: 30, target_noise: 0.0001, max_seconds: 1000,
        seed: 5, path_classes: true}}
"""


def cell_mean_lux(u0, v0, cell_mm, n=64):
    """E = I₀·h²/d⁴ (lx, with mm → m) averaged over the cell with lower-left corner (u0, v0)."""
    i0 = FLUX_LM / math.pi
    t = (np.arange(n) + 0.5) / n * cell_mm
    u, v = np.meshgrid(u0 + t, v0 + t)
    d2 = (u**2 + v**2 + HEIGHT_MM**2) * 1e-6
    return float(np.mean(i0 * (HEIGHT_MM * 1e-3) ** 2 / d2**2))


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("receivers")
    result = lampyris.Scene.load(str(write_scene(folder, PLATE))).run(threads=0)
    out = folder / "out"
    result.save(str(out))
    return result, out


def test_cells_are_the_cos4_law(run):
    result, _ = run
    floor = result.illuminance["floor"]
    assert floor.lux.shape == (CELLS, CELLS) and floor.xyz.shape == (CELLS, CELLS, 3)
    cell = SIZE_MM / CELLS
    assert floor.u_mm == pytest.approx([-75, -25, 25, 75]) and floor.v_mm == pytest.approx([75, 25, -25, -75])
    for row in range(CELLS):
        for col in range(CELLS):
            exact = cell_mean_lux(floor.u_mm[col] - cell / 2, floor.v_mm[row] - cell / 2, cell)
            got = floor.lux[row, col]
            assert abs(got - exact) <= 5 * floor.rel_noise[row, col] * got, (row, col, got, exact)
    assert floor.mean_lx == pytest.approx(floor.lux.mean(), rel=1e-12)
    assert floor.uniformity == pytest.approx(floor.lux.min() / floor.lux.mean(), rel=1e-12)
    assert floor.flux_lm == pytest.approx(floor.lux.mean() * (SIZE_MM * 1e-3) ** 2, rel=1e-9)


def test_arrays_equal_the_saved_csv(run):
    result, out = run
    floor = result.illuminance["floor"]
    with open(out / "illuminance_floor.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["illuminance_lx"]) for r in rows] == pytest.approx(floor.lux.ravel().tolist(), rel=1e-6)
    assert [float(r["u_mm"]) for r in rows[:CELLS]] == pytest.approx(floor.u_mm.tolist())
    assert [float(r["v_mm"]) for r in rows[::CELLS]] == pytest.approx(floor.v_mm.tolist())
    with open(out / "part_irradiance.csv") as f:
        (plate,) = list(csv.DictReader(f))
    got = result.part_irradiance["parts"]["Plate"]
    assert float(plate["absorbed_w"]) == pytest.approx(got["absorbed_w"], rel=1e-6)
    assert float(plate["peak_w_m2"]) == pytest.approx(got["peak_w_m2"], rel=1e-6)


def test_plate_absorbs_the_receivers_flux_in_watts(run):
    result, out = run
    floor = result.illuminance["floor"]
    parts = result.part_irradiance
    assert parts["patch_mm"] == 50 and parts["passes"] == 30
    w_per_lm = json.loads((out / "run.json").read_text())["part_irradiance"]["watts_per_lumen"]["led"]
    plate = parts["parts"]["Plate"]
    expected = floor.flux_lm * w_per_lm
    sigma = math.hypot(plate["absorbed_sigma_w"], floor.flux_sigma_lm * w_per_lm)
    assert abs(plate["absorbed_w"] - expected) <= 5 * sigma, (plate["absorbed_w"], expected, sigma)
    # The densest patch is one of the four about the axis (E there is twice the next ring's).
    x, y, z = plate["peak_at_mm"]
    assert max(abs(x), abs(y)) < 50 and z == pytest.approx(0, abs=1e-6)


def test_all_the_light_is_direct(run):
    result, _ = run
    classes = result.path_classes
    assert set(classes) == {"floor"}  # no far-field detector in this scene
    floor = classes["floor"]
    assert floor == result.illuminance["floor"].path_classes
    assert len(floor["top"]) == 1 and floor["top"][0]["name"] == "direct (no part)"
    assert floor["top"][0]["share"] == pytest.approx(1, rel=1e-12)
    assert floor["total_lm"] == pytest.approx(result.illuminance["floor"].flux_lm, rel=1e-9)
    assert floor["other_lm"] == 0


def test_none_without_part_irradiance(tmp_path):
    text = PLATE.replace("  part_irradiance: {parts: [Plate], patch_mm: 50}\n", "").replace(
        "min_passes: 30, max_passes: 30", "min_passes: 2, max_passes: 2"
    ).replace(", path_classes: true", "")
    result = lampyris.Scene.load(str(write_scene(tmp_path, text))).run(threads=0)
    assert result.part_irradiance is None and result.path_classes == {}
    assert result.illuminance["floor"].path_classes is None
    assert "floor" in repr(result.illuminance["floor"])


def test_an_image_lists_its_light_by_path_class(tmp_path):
    """A white plate under the LED, seen by a perspective camera: all its light is one diffuse
    reflection on the plate, one class holding the whole image; its figure is the mean luminance
    over the image (cd/m²), and where it lands a pixel position."""
    text = (
        PLATE.replace("black: {type: absorber}", "white: {type: lambert, reflectance: 0.8}")
        .replace("material: black", "material: white")
        .replace("  part_irradiance: {parts: [Plate], patch_mm: 50}\n",
                 "  images:\n    - {name: top, position: [0, -300, 300], look_at: [0, 0, 0], fov_deg: 30, pixels: [24, 16]}\n")
        .replace("min_passes: 30, max_passes: 30", "min_passes: 2, max_passes: 2")
        .replace("photons_per_pass: 20000", "photons_per_pass: 2000, samples_per_pixel: 2")
    )
    result = lampyris.Scene.load(str(write_scene(tmp_path, text))).run(threads=0)
    image = result.images["top"]
    classes = image.path_classes
    assert classes == result.path_classes["image:top"]
    assert [c["name"] for c in classes["top"]] == ["Plate"] and classes["other_share"] == 0
    assert classes["top"][0]["share"] == pytest.approx(1, rel=1e-12)
    assert classes["total_mean_luminance_cd_m2"] == pytest.approx(float(np.mean(image.luminance_cd_m2)), rel=1e-9)
    x, y = classes["top"][0]["centroid_px"]
    assert 0 < x < 24 and 0 < y < 16
    assert "intensity_cd" not in classes["top"][0]  # a perspective image has no intensity
