"""The far field of a Lambertian LED through the API against I(θ) = Φ/π · cos θ.

The grid's bins are compared with the analytic mean of I over each bin (cos θ varies inside a
10° bin), in each convention: for direction (r, u, a) along right, up, axis, cos θ = a.
  vertical_polar:   a = cos V cos H, dΩ = cos V dV dH
  horizontal_polar: a = cos H cos V, dΩ = cos H dH dV
so the bin mean is Φ/π · ∫cos²(outer) · ∫cos(inner) / ∫∫dΩ, outer = V (vertical) or H
(horizontal). Noise: the run's own rel_noise (40 passes, 39 degrees of freedom); fixed seed.
"""
import math

import numpy as np
import pytest

import lampyris
from conftest import lambertian_bin_mean_cd, lambertian_led, write_scene

FLUX_LM = 10.0


def bin_mean_cd(h_deg, v_deg, half_step_deg, convention):
    return lambertian_bin_mean_cd(FLUX_LM, h_deg, v_deg, half_step_deg, convention)


@pytest.fixture(scope="module", params=["vertical_polar", "horizontal_polar"])
def far_field(request, tmp_path_factory):
    folder = tmp_path_factory.mktemp(request.param)
    scene = lampyris.Scene.load(str(write_scene(folder, lambertian_led(FLUX_LM, request.param))))
    return request.param, scene.run(threads=0).intensity


def test_axes_and_shape(far_field):
    convention, I = far_field
    assert I.convention == convention
    np.testing.assert_array_equal(I.h_deg, np.arange(-80, 81, 10))
    np.testing.assert_array_equal(I.v_deg, np.arange(-80, 81, 10))
    assert I.cd.shape == (17, 17) == I.rel_noise.shape
    assert I.xyz_cd.shape == (17, 17, 3)
    np.testing.assert_array_equal(I.xyz_cd[..., 1], I.cd)


def test_every_bin_matches_the_cosine_law(far_field):
    convention, I = far_field
    expected = np.array([[bin_mean_cd(h, v, 5.0, convention) for h in I.h_deg] for v in I.v_deg])
    z = (I.cd - expected) / (I.rel_noise * I.cd)
    # Each bin within 5 σ: with 289 bins and t₃₉ tails (P(|t| > 5) ≈ 1.3e-5) a false alarm
    # somewhere has probability < 0.5 %.
    worst = np.unravel_index(np.argmax(np.abs(z)), z.shape)
    assert np.all(np.abs(z) < 5), f"bin V={I.v_deg[worst[0]]}, H={I.h_deg[worst[1]]}: z = {z[worst]:.2f}"
    # The noise estimate is calibrated: mean z² of t₃₉ variates is 39/37 = 1.05, its standard
    # deviation over 289 bins about 0.1; bounds at ±3.5 of those (99.95 %).
    assert 0.70 < np.mean(z**2) < 1.40, f"mean z² = {np.mean(z**2):.3f}"


def test_peak_is_flux_over_pi(far_field):
    convention, I = far_field
    peak = I.at(0, 0)
    expected = bin_mean_cd(0, 0, 5.0, convention)  # 0.25 % below Φ/π: cos θ falls off inside the bin
    sigma = I.rel_noise[8, 8] * peak
    assert abs(peak - expected) < 4 * sigma, f"{peak} cd vs {expected} cd (σ {sigma})"
    assert expected == pytest.approx(FLUX_LM / math.pi, rel=0.01)


def test_flux_in_the_grid(far_field):
    """Σ I·ΔΩ over the grid = Φ/π ∫∫ cos θ dΩ over it (no bias hidden below the bins' noise)."""
    convention, I = far_field
    flux = np.sum(I.cd * I.solid_angle_sr)
    lo, hi = math.radians(-85), math.radians(85)
    expected = FLUX_LM / math.pi * ((hi - lo) / 2 + (math.sin(2 * hi) - math.sin(2 * lo)) / 4) * (math.sin(hi) - math.sin(lo))
    sigma = math.sqrt(np.sum((I.rel_noise * I.cd * I.solid_angle_sr) ** 2))
    assert abs(flux - expected) < 4 * sigma, f"{flux} lm vs {expected} lm (σ {sigma})"
