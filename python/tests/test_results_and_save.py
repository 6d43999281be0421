"""Results as arrays, save() writing the command line's files, check() giving its verdicts.

The same scene (a far field with a regulation and one image, fixed pass counts, fixed seed) is
run by `lampyris evaluate` and through the API (run(stop_when_decided=True), save()): the files
must be the same, byte for byte where they hold no times, and the verdicts the same.
"""
import json

import numpy as np
import pytest

import lampyris
from conftest import cup_lamp, write_scene

SCENE = (cup_lamp(flux_lm=600.0)
         .replace("h_deg: [-30, 30, 2], v_deg: [-20, 20, 2]", "h_deg: [-45, 45, 5], v_deg: [-15, 15, 5]")
         .replace("trace:", """  images:
    - {name: front, view: {h_deg: 0, v_deg: 0}, pixels: [48, 32], pixel_mm: 1.25}
regulation: {standard: UN-R148, function: stop, category: S1, color: red}
trace:"""))


@pytest.fixture(scope="module")
def runs(tmp_path_factory, cli):
    folder = tmp_path_factory.mktemp("save")
    path = write_scene(folder, SCENE)
    done = cli("evaluate", path, "--out", folder / "cli")
    assert done.returncode in (0, 1), done.stderr  # pass or fail: a verdict either way
    result = lampyris.Scene.load(str(path)).run(stop_when_decided=True)
    result.save(str(folder / "api"))
    return folder, result


def test_save_writes_the_clis_files(runs):
    folder, _ = runs
    cli_files = {p.name for p in (folder / "cli").iterdir() if not p.name.startswith("checkpoint")}
    api_files = {p.name for p in (folder / "api").iterdir()}
    assert api_files == cli_files == {"intensity.csv", "intensity.ies", "intensity.ldt", "image_front.exr",
                                      "image_front.png", "image_front_luminance.png", "run.json", "report.json",
                                      "report.html"}
    for name in ["intensity.csv", "intensity.ies", "intensity.ldt", "image_front.exr", "image_front.png",
                 "image_front_luminance.png"]:
        assert (folder / "api" / name).read_bytes() == (folder / "cli" / name).read_bytes(), name


def test_run_json_and_report_agree(runs):
    folder, _ = runs
    api, cli = (json.loads((folder / d / "run.json").read_text()) for d in ("api", "cli"))
    assert api.keys() == cli.keys()
    for key in ["plan", "settings", "passes", "photons", "noise_reached", "energy_lm_per_pass", "intensity"]:
        assert api[key] == cli[key], key
    api, cli = (json.loads((folder / d / "report.json").read_text()) for d in ("api", "cli"))
    for key in ["verdict", "regulation", "points", "zones", "rules", "color"]:
        assert api[key] == cli[key], key


def test_check_gives_the_reports_verdicts(runs):
    folder, result = runs
    report = json.loads((folder / "cli" / "report.json").read_text())
    verdicts = result.check()
    assert verdicts.verdict == report["verdict"]
    assert verdicts.regulation == "UN-R148 stop S1 (red)"
    assert [p.name for p in verdicts.points] == [p["name"] for p in report["points"]]
    for p, q in zip(verdicts.points, report["points"]):
        assert (p.h_deg, p.v_deg, p.verdict) == (q["h_deg"], q["v_deg"], q["verdict"])
        assert p.value_cd == pytest.approx(q["value_cd"], rel=1e-9)
        assert p.margin == pytest.approx(q["margin"], rel=1e-9, abs=1e-12)
    assert verdicts.min_margin == min([p.margin for p in verdicts.points] + [r.margin for r in verdicts.rules])
    hv = verdicts.point("H-V")
    assert hv.value_cd == result.intensity.at(0, 0)
    # A stricter confidence only widens the intervals.
    assert result.check(confidence=0.999).point("H-V").half_width_cd > hv.half_width_cd


def test_image_arrays(runs):
    _, result = runs
    image = result.images["front"]
    assert (image.width, image.height, image.pixel_mm) == (48, 32, 1.25)
    assert image.xyz.shape == (32, 48, 3)
    np.testing.assert_array_equal(image.luminance_cd_m2, image.xyz[..., 1])
    assert image.rel_noise.shape == (32, 48)
    assert image.extent_mm == (-30.0, 30.0, -20.0, 20.0)
    # I = Σ L·A over the orthographic image (pixel area in m²).
    assert image.intensity_cd == pytest.approx(image.luminance_cd_m2.sum() * (1.25e-3) ** 2, rel=1e-9)
    assert image.luminance_cd_m2.max() > 0 and image.passes == 4


def test_image_photons_per_pass_are_the_plans_or_the_files(runs, tmp_path):
    folder, result = runs
    with open(folder / "cli" / "run.json") as f:
        cli_image = json.load(f)["images"][0]
    # The cup lamp's image sees only its mirror and lens: no photon pass, no photons.
    assert not cli_image["photon_pass"] and cli_image["photons_per_pass"] == 0
    assert result.images["front"].photons_per_pass == 0
    # A grey back wall makes it bidirectional: the plan balances its photons (at most the file's
    # 20 000 a pass), or image_photons_per_pass fixes them; photons of every group of every pass.
    grey = SCENE.replace("black: {type: absorber}", "black: {type: lambert, reflectance: 0.05}")
    scene = lampyris.Scene.load(str(write_scene(tmp_path, grey)))
    planned = scene.run(stop_when_decided=True).images["front"]
    assert 1000 <= planned.photons_per_pass <= 20_000 and planned.photons % planned.photons_per_pass == 0
    scene.trace.image_photons_per_pass = 3000
    fixed = scene.run(stop_when_decided=True).images["front"]
    assert fixed.photons_per_pass == 3000 and fixed.photons % 3000 == 0
    with pytest.raises(lampyris.InputError, match="image_photons_per_pass"):
        scene.trace.image_photons_per_pass = -1
