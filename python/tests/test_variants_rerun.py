"""Edits re-run without re-import, shown by the result's counters (never by timing).

A mirror above a Lambertian LED sends its light down into the far-field grid after exactly
one reflection, so the far field is proportional to the mirror's reflectance: halving it
(0.88 → 0.44) halves every bin, to rounding (same seed, same paths, weights × ρ). A part
moved or given another material rebuilds the BVH (never the import); a source moved, a
material's parameters or the trace settings changed re-use it.
"""
import math

import numpy as np
import pytest

import lampyris
from conftest import cup_lamp, lambertian_bin_mean_cd, read_intensity_csv, write_scene

MIRROR_ABOVE_LED = """version: 1
geometry:
  - {name: Mirror, shape: {type: rectangle, center: [0, 0, 5], normal: [0, 0, -1], up: [0, 1, 0], size: [400, 400]}, material: aluminium}
materials:
  aluminium: {type: mirror, reflectance: 0.88}
  black: {type: absorber}
sources:
  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 10, distribution: lambertian,
     spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, -1], up: [0, 1, 0], h_deg: [-60, 60, 10], v_deg: [-60, 60, 10]}
trace: {photons_per_pass: 20000, min_passes: 8, max_passes: 8, target_noise: 0.0001, max_seconds: 1000, seed: 11}
"""


@pytest.fixture()
def scene(tmp_path):
    return lampyris.Scene.load(str(write_scene(tmp_path, MIRROR_ABOVE_LED)))


def test_material_change_reruns_without_reimport(scene):
    first = scene.run()
    assert (first.timing.imports, first.timing.bvh_builds) == (1, 1)
    assert first.timing.import_s > 0 and first.timing.bvh_s > 0
    scene.materials["aluminium"].reflectance = 0.44
    second = scene.run()
    assert (second.timing.imports, second.timing.bvh_builds) == (0, 0)
    assert (second.timing.import_s, second.timing.bvh_s) == (0.0, 0.0)
    assert second.timing.trace_s > 0
    # The edit took effect, and only it: every bin halves.
    np.testing.assert_allclose(second.intensity.cd, first.intensity.cd * 0.5, rtol=1e-12, atol=0)
    # And the physics: straight down I = ρ Φ/π cos θ (the mirrored LED), within 4 σ.
    peak, sigma = second.intensity.at(0, 0), second.intensity.rel_noise[6, 6] * second.intensity.at(0, 0)
    assert abs(peak - lambertian_bin_mean_cd(0.44 * 10, 0, 0, 5.0)) < 4 * sigma
    assert scene.edits == ["materials.aluminium.reflectance = 0.44"]


def test_only_a_geometry_edit_rebuilds_the_bvh(scene):
    scene.run()
    scene.sources["led"].position = (0, 0, 1)
    scene.trace.photons_per_pass = 10000
    assert scene.run().timing.bvh_builds == 0
    scene.parts["Mirror"].move(translate_mm=(0, 0, 2))
    moved = scene.run()
    assert (moved.timing.imports, moved.timing.bvh_builds) == (0, 1)
    assert scene.parts["Mirror"].bounds_mm[0][2] == pytest.approx(7)
    assert scene.run().timing.bvh_builds == 0


def test_a_part_given_another_material(scene):
    """Blackening the mirror: the BVH is rebuilt (its triangles carry their material), nothing
    is imported, and no light reaches the grid any more."""
    assert scene.run().intensity.cd.max() > 0
    scene.parts["Mirror"].material = "black"
    assert scene.parts["Mirror"].materials == {"black"}
    blackened = scene.run()
    assert (blackened.timing.imports, blackened.timing.bvh_builds) == (0, 1)
    assert blackened.intensity.cd.max() == 0


def test_source_edits_mean_what_the_file_means(tmp_path, cli):
    """An LED moved and tilted through the API traces as a scene file saying the same:
    axis and position edited equal `axis:`/`position:` with the die's `up` kept."""
    tilted = (0.0, math.sin(math.radians(20)), math.cos(math.radians(20)))
    edited = lampyris.Scene.load(str(write_scene(tmp_path, cup_lamp(), "cup.yaml")))
    edited.sources["led"].axis = tilted
    edited.sources["led"].position = (0.5, -0.25, 0.0)
    # The file gives no up: the loader chose one across the axis, +x, which the tilt about x keeps.
    assert edited.sources["led"].up == pytest.approx((1, 0, 0))
    text = cup_lamp().replace("position: [0, 0, 0], axis: [0, 0, 1]",
                              f"position: [0.5, -0.25, 0.0], axis: [{tilted[0]!r}, {tilted[1]!r}, {tilted[2]!r}], up: [1, 0, 0]")
    done = cli("run", write_scene(tmp_path, text, "tilted.yaml"), "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    csv = read_intensity_csv(tmp_path / "cli" / "intensity.csv")
    cd = edited.run().intensity.cd
    np.testing.assert_allclose(np.array(csv["intensity_cd"]).reshape(cd.shape), cd, rtol=1e-8, atol=0)


def test_material_edits_are_checked_by_the_loaders_rules(scene):
    mirror = scene.materials["aluminium"]
    with pytest.raises(lampyris.InputError, match=r"^material 'aluminium': found reflectance 1.5, expected a value in \[0, 1\]$"):
        mirror.reflectance = 1.5
    assert mirror.reflectance == 0.88  # a refused edit changes nothing
    with pytest.raises(AttributeError, match="has no parameter 'alpha'"):
        mirror.alpha = 0.1
    mirror.reflectance = ([400, 700], [0.8, 0.9])  # a spectral reflectance
    nm, values = mirror.reflectance
    np.testing.assert_array_equal(nm, [400, 700])
    np.testing.assert_array_equal(values, [0.8, 0.9])
    assert scene.edits == ["materials.aluminium.reflectance = a spectrum of 2 wavelengths"]
