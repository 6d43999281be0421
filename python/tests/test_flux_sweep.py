"""A flux sweep through the API equals separate command-line runs of the same scenes.

One scene is loaded once and its LED's flux set to each value; each value is also written into
its own scene file and run by `lampyris run`. Same seed and pass count: both trace the same
photon paths (the tracer's paths do not depend on the flux; Russian roulette acts on the path
throughput), so the far fields agree to the 9 significant digits intensity.csv holds, and the
far field is exactly linear in the flux (to rounding).
"""
import numpy as np
import pytest

import lampyris
from conftest import cup_lamp, read_intensity_csv, write_scene

FLUXES_LM = [5.0, 6.5, 8.0]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep")
    scene = lampyris.Scene.load(str(write_scene(folder, cup_lamp(flux_lm=30.0))))
    results = {}
    for flux in FLUXES_LM:
        scene.sources["led"].flux_lm = flux
        results[flux] = scene.run()
    return folder, results


@pytest.mark.parametrize("flux", FLUXES_LM)
def test_sweep_point_equals_a_cli_run(sweep, cli, flux):
    folder, results = sweep
    path = write_scene(folder, cup_lamp(flux_lm=flux), f"flux_{flux}.yaml")
    out = folder / f"cli_{flux}"
    done = cli("run", path, "--out", out)
    assert done.returncode == 0, done.stderr
    csv = read_intensity_csv(out / "intensity.csv")
    I = results[flux].intensity
    # intensity.csv: rows V-major, H fastest, as the API's [v, h] arrays.
    np.testing.assert_array_equal(np.array(csv["h_deg"]).reshape(I.cd.shape)[0], I.h_deg)
    np.testing.assert_array_equal(np.array(csv["v_deg"]).reshape(I.cd.shape)[:, 0], I.v_deg)
    np.testing.assert_allclose(np.array(csv["intensity_cd"]).reshape(I.cd.shape), I.cd, rtol=1e-8, atol=0)
    np.testing.assert_allclose(np.array(csv["rel_noise"]).reshape(I.cd.shape), I.rel_noise, rtol=1e-5, atol=1e-12)
    assert results[flux].passes == 4


def test_far_field_is_linear_in_flux(sweep):
    _, results = sweep
    base = results[FLUXES_LM[0]].intensity.cd
    assert base.max() > 0
    for flux in FLUXES_LM[1:]:
        np.testing.assert_allclose(results[flux].intensity.cd, base * flux / FLUXES_LM[0], rtol=1e-12, atol=0)
        np.testing.assert_allclose(results[flux].intensity.rel_noise, results[FLUXES_LM[0]].intensity.rel_noise, rtol=1e-9)


def test_sweep_reuses_the_scene(sweep):
    """Only the first run counts the load and builds the BVH; the flux edits cost neither."""
    _, results = sweep
    first, *rest = (results[f].timing for f in FLUXES_LM)
    assert (first.imports, first.bvh_builds) == (1, 1)
    for t in rest:
        assert (t.imports, t.bvh_builds, t.import_s, t.bvh_s) == (0, 0, 0.0, 0.0)
