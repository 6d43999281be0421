"""A lamp of two functions from one trace through the API (functions: in the scene).

Two Lambertian LEDs (190 and 100 lm) with a stop (both at 1) and a tail (0.05 and 0.02): each
function's far field against the exact Σ f·Φ/π · cos θ, bin by bin within 4.5 of its own standard
errors (family-wise about 1e-3 over the grid's lit bins); result.check() the lamp's verdicts
(functions and the UN R148 4.8.3.5 ratio) as report.json of `lampyris evaluate` has them, on the
same seed. Fixed seed 3.
"""
import json
import math

import numpy as np

import lampyris
from conftest import write_scene

LAMP = """version: 1
sources:
  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1],
     flux_lm: 190, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: led2, type: led, position: [10, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1],
     flux_lm: 100, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 80, 5], v_deg: [-15, 15, 5], convention: vertical_polar}
functions:
  - name: stop
    regulation: {standard: UN-R148, function: stop, category: S1}
    sources: {"led*": 1.0}
  - name: tail
    regulation: {standard: UN-R148, function: rear_position, category: R1}
    sources: {"led1": 0.05, "led2": 0.02}
trace: {seed: 3, photons_per_pass: 100000, min_passes: 6, max_passes: 6, target_noise: 1e-9}
"""


def exact_cd(flux_lm, h_deg, v_deg):
    """Bin mean of flux/π · cos V cos H over a 5° × 5° bin (vertical_polar, dΩ = cos V dV dH)."""
    h0, h1 = math.radians(h_deg - 2.5), math.radians(h_deg + 2.5)
    v0, v1 = math.radians(v_deg - 2.5), math.radians(v_deg + 2.5)
    cos2v = (v1 - v0) / 2 + (math.sin(2 * v1) - math.sin(2 * v0)) / 4
    return flux_lm / math.pi * cos2v * (math.sin(h1) - math.sin(h0)) / ((math.sin(v1) - math.sin(v0)) * (h1 - h0))


def test_each_function_is_its_exact_far_field_and_check_is_evaluate(tmp_path, cli):
    path = write_scene(tmp_path, LAMP)
    result = lampyris.Scene.load(str(path)).run(threads=0)
    assert sorted(result.functions) == ["stop", "tail"]
    for name, flux in (("stop", 290.0), ("tail", 11.5)):
        I = result.functions[name].intensity
        exact = np.array([[exact_cd(flux, h, v) for h in I.h_deg] for v in I.v_deg])
        z = (I.cd - exact) / (I.rel_noise * I.cd)
        assert np.all(np.abs(z) < 4.5), f"{name}: worst z {np.abs(z).max():.2f}"
    lamp = result.check()
    assert isinstance(lamp, lampyris.LampVerdicts)
    assert cli("evaluate", path, "--out", tmp_path / "cli").returncode in (0, 1)
    report = json.loads((tmp_path / "cli" / "report.json").read_text())
    assert lamp.verdict == report["verdict"]
    for f in report["functions"]:
        assert lamp.functions[f["name"]].verdict == f["verdict"]
        assert result.functions[f["name"]].verdicts.verdict == f["verdict"]
    assert [r.verdict for r in lamp.ratios] == [r["verdict"] for r in report["ratios"]]
    assert math.isclose(lamp.ratios[0].ratio, report["ratios"][0]["ratio"], rel_tol=1e-9)
