#!/usr/bin/python3
"""Flux sweep of the sample rear lamp: H-V intensity and regulation margin against LED flux.

The scene is loaded once (STEP import, BVH); each step sets every LED to the next flux and
traces again. All steps use the same seed, so they trace the same photon paths: the curves are
smooth (the far field is linear in the flux) and only the flux differs between them.

    PYTHONPATH=build/python /usr/bin/python3 examples/flux_sweep.py [--out out/flux-sweep]

Writes hv_vs_flux.png, margin_vs_flux.png and flux_sweep.csv into --out.
"""
import argparse
import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import lampyris  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", default=str(REPO / "data/lamps/rear-lamp/lamp.yaml"))
    p.add_argument("--out", default="out/flux-sweep")
    p.add_argument("--fluxes", type=float, nargs="+", default=[3, 4, 5, 6, 7, 8], help="flux per LED, lm")
    p.add_argument("--max-seconds", type=float, default=20, help="time limit of each step, s")
    p.add_argument("--target-noise", type=float, default=0.02)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--photons-per-pass", type=int, help="override the scene's (a quick look: fewer photons, more noise)")
    return p.parse_args()


def sweep(scene, args):
    """One row per flux: H-V intensity, its noise, margins and verdict."""
    rows = []
    for flux in args.fluxes:
        for led in scene.sources.values():
            led.flux_lm = flux
        result = scene.run(max_seconds=args.max_seconds, target_noise=args.target_noise, seed=args.seed, images=False)
        verdicts = result.check()
        hv = verdicts.point("H-V")
        rows.append({"flux_lm_per_led": flux, "hv_cd": hv.value_cd, "hv_half_width_cd": hv.half_width_cd,
                     "hv_min_cd": hv.min_cd, "hv_max_cd": hv.max_cd, "hv_margin": hv.margin,
                     "min_margin": verdicts.min_margin, "governed_by": verdicts.governing["name"],
                     "verdict": verdicts.verdict, "passes": result.passes,
                     "trace_s": result.timing.trace_s, "bvh_builds": result.timing.bvh_builds})
        print(f"{flux:5.2f} lm/LED: H-V {hv.value_cd:7.2f} cd ± {hv.half_width_cd:.2f}, margin {hv.margin:+.3f}, "
              f"lamp's smallest margin {verdicts.min_margin:+.3f} ({verdicts.governing['name']}): {verdicts.verdict} "
              f"({result.passes} passes, {result.timing.trace_s:.1f} s, BVH builds {result.timing.bvh_builds})")
    return rows


def save_plot(fig, ax, ylabel, path):
    ax.set_xlabel("flux per LED (lm)")
    ax.set_ylabel(ylabel)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_hv(rows, path):
    flux = [r["flux_lm_per_led"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar(flux, [r["hv_cd"] for r in rows], yerr=[r["hv_half_width_cd"] for r in rows], fmt="o-", capsize=3,
                label="H-V, 95 % interval")
    ax.axhline(rows[0]["hv_min_cd"], color="tab:red", ls="--", label=f"minimum {rows[0]['hv_min_cd']:g} cd")
    if rows[0]["hv_max_cd"] is not None:
        ax.axhline(rows[0]["hv_max_cd"], color="tab:purple", ls="--", label=f"maximum {rows[0]['hv_max_cd']:g} cd")
    save_plot(fig, ax, "luminous intensity at H-V (cd)", path)


def plot_margin(rows, path):
    flux = [r["flux_lm_per_led"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(flux, [r["hv_margin"] for r in rows], "o-", label="H-V")
    ax.plot(flux, [r["min_margin"] for r in rows], "s-", label="smallest over the lamp")
    ax.axhline(0, color="black", lw=0.8)
    save_plot(fig, ax, "margin (> 0 passes)", path)


def main():
    args = parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    scene = lampyris.Scene.load(args.scene)
    if args.photons_per_pass:
        scene.trace.photons_per_pass = args.photons_per_pass
    print(f"{scene}: loaded in {scene.load_seconds:.1f} s; {scene.regulation['standard']} {scene.regulation['function']}")
    rows = sweep(scene, args)
    with open(out / "flux_sweep.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    plot_hv(rows, out / "hv_vs_flux.png")
    plot_margin(rows, out / "margin_vs_flux.png")
    print(f"wrote {out}/hv_vs_flux.png, margin_vs_flux.png, flux_sweep.csv")


if __name__ == "__main__":
    main()
