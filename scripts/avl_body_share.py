#!/usr/bin/env python3
"""The fuselage's share of the derivatives on AVL's samples with a BODY (docs/validation.md).

Usage: scripts/avl_body_share.py AIRPLANE [NAME ...]   (default: bd bd2 supra)

For each sample, AVL 3.32's share is its stored run with the BODY minus the one without it
(tests/data/avl-samples/summary.json, NAME and NAME_nobody, made by scripts/avl_samples.py);
ours is `airplane derivatives` (vortex lattice, level flight at the sample's C_L and density)
on tests/data/avl-runs/NAME.avl minus the same on a copy without its BODY blocks (cut by
scripts/avl_samples.py's without_bodies(), beside the original in a temporary copy of the
folder with the mass file, so its files resolve). Prints a Markdown table a sample.
"""
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from avl_samples import without_bodies  # noqa: E402

RUNS = ROOT / "tests" / "data" / "avl-runs"
REF = json.loads((ROOT / "tests" / "data" / "avl-samples" / "summary.json").read_text())
FIGURES = {"CLa": ("CL", "alpha"), "Cma": ("Cm", "alpha"), "CYb": ("CY", "beta"),
           "Clb": ("Cl", "beta"), "Cnb": ("Cn", "beta")}


def ours(airplane, model, ref):
    out = subprocess.run([airplane, "derivatives", str(model), "--aero", "vortex-lattice",
                          "--level", "--cl", str(ref["cl"]), "--density-kg-m3",
                          repr(ref["density_kg_m3"]), "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{model}: {out.stderr.strip()}")
    d = json.loads(out.stdout)["stability_axes"]["derivatives"]
    return {k: d[c][v] for k, (c, v) in FIGURES.items()}


def main():
    airplane, names = sys.argv[1], sys.argv[2:] or ["bd", "bd2", "supra"]
    with tempfile.TemporaryDirectory() as tmp:
        runs = pathlib.Path(tmp) / "runs"
        shutil.copytree(RUNS, runs)
        for name in names:
            ref = REF["samples"][name]
            bare = runs / f"{name}_nobody.avl"
            bare.write_text(without_bodies((runs / f"{name}.avl").read_text()))
            shutil.copy(runs / f"{name}.mass", runs / f"{name}_nobody.mass")
            with_body, without = ours(airplane, runs / f"{name}.avl", ref), ours(airplane, bare, ref)
            avl, avl0 = ref["derivatives"], REF["samples"][f"{name}_nobody"]["derivatives"]
            print(f"\n### {name}: the body's share (with minus without)\n")
            print("| | AVL with | AVL without | AVL share | ours with | ours without | ours share |")
            print("|---|---|---|---|---|---|---|")
            for k in FIGURES:
                print(f"| {k} | {avl[k]:.4g} | {avl0[k]:.4g} | {avl[k] - avl0[k]:+.4f} | "
                      f"{with_body[k]:.4g} | {without[k]:.4g} | {with_body[k] - without[k]:+.4f} |")


if __name__ == "__main__":
    main()
