#!/usr/bin/python3
"""Material variants of the sample rear lamp: what the reflector coating, the housing colour
and a frosted lens do to the intensity, the regulation margin and the lit appearance.

The scene is loaded once; each variant edits material parameters, traces (far field and the
'hv' image), saves the command line's files (report.html included) into its own folder and
puts the materials back. Same seed for every variant.

    PYTHONPATH=build/python /usr/bin/python3 examples/material_variants.py [--out out/material-variants]

Writes profiles.png (intensity along V = 0), margins.png, appearance.png and one folder of
results per variant into --out.
"""
import argparse
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
import numpy as np  # noqa: E402

import lampyris  # noqa: E402

REPO = Path(__file__).resolve().parents[1]

# Variant name → {material: {parameter: value}}; parameters named as the scene file's keys.
VARIANTS = {
    "baseline": {},
    "aged aluminium (ρ 0.80)": {"aluminium": {"reflectance": 0.80}},
    "silver coating (ρ 0.95)": {"aluminium": {"reflectance": 0.95}},
    "grey housing (ρ 0.30)": {"housing_black": {"reflectance": 0.30}},
    "frosted lens (GGX α 0.15)": {"red_pmma": {"alpha": 0.15}},
}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", default=str(REPO / "data/lamps/rear-lamp/lamp.yaml"))
    p.add_argument("--out", default="out/material-variants")
    p.add_argument("--max-seconds", type=float, default=40, help="time limit of each variant (far field + image), s")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--variants", nargs="+", default=list(VARIANTS), help="which of: " + ", ".join(VARIANTS))
    p.add_argument("--photons-per-pass", type=int, help="override the scene's (a quick look: fewer photons, more noise)")
    return p.parse_args()


def run_variant(scene, edits, args, folder):
    """Applies the edits, traces, saves, restores the materials; returns the result and verdicts."""
    originals = {name: scene.materials[name].parameters for name in edits}
    try:
        for name, values in edits.items():
            scene.materials[name].set(**values)
        result = scene.run(max_seconds=args.max_seconds, seed=args.seed)
        result.save(str(folder))
        return result, result.check()
    finally:
        for name, values in originals.items():
            scene.materials[name].set(**{k: v for k, v in values.items() if k in edits[name]})


def plot_profiles(rows, path):
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, result, _ in rows:
        I = result.intensity
        ax.plot(I.h_deg, I.cd[list(I.v_deg).index(0)], label=name)
    ax.set_xlabel("H (deg), V = 0")
    ax.set_ylabel("luminous intensity (cd)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_margins(rows, path):
    """The smallest margin of each variant with its 95 % interval, labelled with where it is."""
    fig, ax = plt.subplots(figsize=(7, 4))
    names = [name for name, _, _ in rows]
    worst = [v.governing for _, _, v in rows]
    colours = {"pass": "tab:green", "fail": "tab:red", "undecided": "tab:orange"}
    ax.barh(names, [w["margin"] for w in worst], xerr=[w["margin_half_width"] for w in worst], capsize=3,
            color=[colours.get(v.verdict, "grey") for _, _, v in rows])
    for y, w in enumerate(worst):
        ax.annotate(f" {w['name']}", (0, y), va="center", fontsize=8)
    ax.axvline(0, color="black", lw=0.8)
    ax.set_xlabel("smallest margin over the lamp, 95 % interval (> 0 passes); colour: verdict")
    ax.invert_yaxis()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_appearance(rows, path):
    """The 'hv' image of each variant on one logarithmic scale (LED dies seen directly are
    a thousand times brighter than the lit reflectors)."""
    fig, axes = plt.subplots(len(rows), 1, figsize=(6, 2.4 * len(rows)), squeeze=False, constrained_layout=True)
    top = max(np.percentile(r.images["hv"].luminance_cd_m2, 99.9) for _, r, _ in rows)
    scale = LogNorm(vmin=top * 1e-3, vmax=top, clip=True)
    for ax, (name, result, _) in zip(axes[:, 0], rows):
        image = result.images["hv"]
        shown = ax.imshow(np.maximum(image.luminance_cd_m2, top * 1e-3), extent=image.extent_mm, cmap="inferno", norm=scale)
        ax.set_title(name, fontsize=9)
    axes[-1, 0].set_xlabel("mm (seen from H = 0, V = 0)")
    fig.colorbar(shown, ax=axes[:, 0], label="luminance (cd/m²)", shrink=0.8)
    fig.savefig(path, dpi=120)


def main():
    args = parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    scene = lampyris.Scene.load(args.scene)
    if args.photons_per_pass:
        scene.trace.photons_per_pass = args.photons_per_pass
    print(f"{scene}: loaded in {scene.load_seconds:.1f} s")
    rows = []
    for name in args.variants:
        folder = out / re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")
        result, verdicts = run_variant(scene, VARIANTS[name], args, folder)
        hv = verdicts.point("H-V")
        print(f"{name:28s} H-V {hv.value_cd:7.2f} cd, smallest margin {verdicts.min_margin:+.3f}, {verdicts.verdict}, "
              f"x,y = {verdicts.color.x:.4f}, {verdicts.color.y:.4f}; imports {result.timing.imports}, "
              f"BVH builds {result.timing.bvh_builds}; files in {folder}")
        rows.append((name, result, verdicts))
    plot_profiles(rows, out / "profiles.png")
    plot_margins(rows, out / "margins.png")
    plot_appearance(rows, out / "appearance.png")
    print(f"wrote {out}/profiles.png, margins.png, appearance.png")


if __name__ == "__main__":
    main()
