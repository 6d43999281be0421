"""Scene.optimize: `lampyris optimize` from Python on a bare Lambertian LED against UN R148 S1,
whose least passing flux is 60·π lm (60 cd at H-V, I = Φ/π there, times the H-V bin's mean cos θ)
plus the confidence margin of its noise. The dict is optimize.json; with out= the files of the
command are written; the same seed gives the command's own answer (a second path to it)."""
import json
import math

import lampyris
from conftest import write_scene

SCENE = """version: 1
sources:
  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 100,
     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-80, 80, 5], v_deg: [-15, 15, 5], convention: vertical_polar}
regulation: {standard: UN-R148, function: stop, category: S1, color: red}
trace: {seed: 3, photons_per_pass: 200000, target_noise: 0.01, max_seconds: 30}
optimize:
  vary:
    - {key: sources.led1.flux_lm, range: [20, 1000]}
  goal: least_flux
  evaluations: 30
  per_evaluation: {target_noise: 0.02, max_seconds: 10}
"""


def hv_bin_cosine():
    h = v = math.radians(2.5)
    return (math.sin(h) / h) * ((v + math.sin(2 * v) / 2) / 2) / math.sin(v)


def test_least_flux_of_a_lambertian_led_and_the_command_agree(tmp_path, cli):
    path = write_scene(tmp_path, SCENE)
    result = lampyris.Scene.load(str(path)).optimize(out=str(tmp_path / "py"))
    analytic = 60 * math.pi / hv_bin_cosine()
    best = result["best"]["total_flux_lm"]
    assert analytic <= best <= 1.03 * analytic
    assert result["best"]["verdict"] == "pass"
    assert (tmp_path / "py" / "best.yaml").is_file() and (tmp_path / "py" / "best" / "report.json").is_file()
    r = cli("optimize", path, "--out", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    command = json.loads((tmp_path / "cli" / "optimize.json").read_text())
    assert command["best"]["total_flux_lm"] == best


def test_a_scene_without_an_optimize_block_is_an_input_error(tmp_path):
    path = write_scene(tmp_path, SCENE.split("optimize:")[0])
    scene = lampyris.Scene.load(str(path))
    try:
        scene.optimize()
    except lampyris.InputError as e:
        assert "optimize:" in str(e)
    else:
        raise AssertionError("optimize ran without an optimize: block")
