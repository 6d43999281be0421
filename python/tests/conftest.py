"""Shared helpers of the lampyris module's tests: the CLI of the same build, scene files."""
import math
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# The exit code the sanitizer runs give every ASan, LeakSanitizer and UBSan report
# (.ci/sanitize-and-fuzz; tests/support/sanitizer_exit.h): not one of the CLI's own codes.
SANITIZER_EXIT_CODE = 86


@pytest.fixture(scope="session")
def cli():
    """Runs the lampyris command of the same build (LAMPYRIS_EXE, set by CTest)."""
    exe = os.environ.get("LAMPYRIS_EXE", str(REPO / "build" / "apps" / "lampyris"))
    assert Path(exe).is_file(), f"no lampyris command at {exe} (set LAMPYRIS_EXE)"

    def run(*args):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, env={**os.environ, "CI": "1"})
        if r.returncode == SANITIZER_EXIT_CODE:  # whatever the test expects of the exit code
            pytest.fail(f"a sanitizer stopped lampyris {' '.join(map(str, args))}:\n{r.stderr}", pytrace=False)
        return r

    return run


def write_scene(folder: Path, text: str, name: str = "scene.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def lambertian_led(flux_lm=10.0, convention="vertical_polar", photons=50_000, passes=40, seed=7):
    """One Lambertian LED along +z, nothing else, and a far-field grid about its axis."""
    return f"""version: 1
sources:
  - {{name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: {flux_lm!r},
     distribution: lambertian, spectrum: {{peak_nm: 625, fwhm_nm: 18}}}}
detectors:
  intensity: {{axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-80, 80, 10], v_deg: [-80, 80, 10],
              convention: {convention}}}
trace: {{photons_per_pass: {photons}, min_passes: {passes}, max_passes: {passes}, target_noise: 0.0001,
        max_seconds: 1000, seed: {seed}}}
"""


def cup_lamp(flux_lm=30.0, reflectance=0.88, photons=20_000, passes=4, seed=3):
    """A paraboloid cup behind a red-tinted PMMA box lens, one LED at the focus (the apps tests' lamp)."""
    return f"""version: 1
units: mm
geometry:
  - {{name: Reflector, shape: {{type: paraboloid, vertex: [0, 0, -5], axis: [0, 0, 1], focal_mm: 5, aperture_radius: 20}}, material: al}}
  - {{name: Back, shape: {{type: rectangle, center: [0, 0, -6], normal: [0, 0, 1], up: [0, 1, 0], size: [60, 60]}}, material: black}}
  - {{name: Lens, shape: {{type: box, min: [-25, -25, 18], max: [25, 25, 21]}}, material: pmma}}
materials:
  al: {{type: mirror, reflectance: {reflectance!r}}}
  black: {{type: absorber}}
  pmma: {{type: dielectric, ior: 1.49, internal_transmittance: {{value: 0.85, thickness_mm: 3}}}}
sources:
  - {{name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: {flux_lm!r}, distribution: lambertian,
     spectrum: {{peak_nm: 625, fwhm_nm: 18}}}}
detectors:
  intensity: {{axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-30, 30, 2], v_deg: [-20, 20, 2]}}
trace: {{photons_per_pass: {photons}, min_passes: {passes}, max_passes: {passes}, target_noise: 0.0001, max_seconds: 1000, seed: {seed}}}
"""


def read_intensity_csv(path: Path):
    """intensity.csv as a dict of column → list, rows in file order."""
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    columns = {h: [] for h in header}
    for line in lines[1:]:
        for h, v in zip(header, line.split(",")):
            columns[h].append(float(v))
    return columns


def lambertian_bin_mean_cd(flux_lm, h_deg, v_deg, half_step_deg, convention="vertical_polar"):
    """Exact mean of I = Φ/π cos θ over the bin centred on (h, v), θ from the grid's axis.

    For direction (r, u, a) along right, up, axis: cos θ = a = cos H cos V in both conventions;
    dΩ = cos V dV dH (vertical_polar) or cos H dH dV (horizontal_polar). With `outer` the angle
    whose cosine weighs dΩ, the mean is Φ/π ∫cos²(outer) ∫cos(inner) / ∫∫dΩ.
    """
    r = math.radians
    outer, inner = (v_deg, h_deg) if convention == "vertical_polar" else (h_deg, v_deg)
    o0, o1 = r(outer - half_step_deg), r(outer + half_step_deg)
    i0, i1 = r(inner - half_step_deg), r(inner + half_step_deg)
    cos2_outer = (o1 - o0) / 2 + (math.sin(2 * o1) - math.sin(2 * o0)) / 4
    cos_inner = math.sin(i1) - math.sin(i0)
    solid_angle = (i1 - i0) * (math.sin(o1) - math.sin(o0))
    return flux_lm / math.pi * cos2_outer * cos_inner / solid_angle
