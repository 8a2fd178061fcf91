#!/usr/bin/env python3
"""Checks `airplane`'s import of AVL files against AVL itself: the mass, the CG, the inertia
about the CG and every surface's area, as AVL 3.32 prints them when it reads the files.

    tools/avl_reference_check.py --avl AVL --airplane AIRPLANE FILE.avl [FILE.avl ...]
        [--store OUT.json]

Each FILE.avl is read with the FILE.mass beside it, by AVL (in the file's folder, so that its
airfoil files are found; commands: OPER, X, FN, QUIT) and by `airplane info FILE.avl --json`.
It prints, per file, AVL's value, ours and the relative difference. With --store it writes
AVL's numbers, in SI and our body axes (x forward, z down), to OUT.json: the test data of
tests/cli/test_avl.py (tests/data/avl/avl-models-reference.json), which compares our import
with them, since CI cannot build AVL.

AVL prints 4 significant digits; a relative difference below 1e-3 is agreement.
Standard library only.
"""

import argparse
import json
import math
import pathlib
import re
import subprocess
import sys

# SI value of AVL's unit names (the mass block's second lines are in the named units).
LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001, "km": 1000.0, "in": 0.0254, "inch": 0.0254,
          "ft": 0.3048, "lunit": 1.0}
MASS = {"kg": 1.0, "g": 0.001, "gm": 0.001, "lb": 0.45359237, "lbm": 0.45359237,
        "slug": 0.45359237 * 9.80665 / 0.3048, "oz": 0.45359237 / 16, "munit": 1.0}
NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?"


def numbers(text):
    return [float(x.replace("D", "E").replace("d", "e")) for x in re.findall(NUMBER, text)]


def run_avl(avl, path):
    """AVL's mass block and surface areas for one file: a dict in SI, our body axes."""
    out = subprocess.run([avl, path.stem], input="OPER\nX\nFN\n\n\nQUIT\n", text=True,
                         capture_output=True, cwd=path.parent, timeout=120).stdout
    lines = out.splitlines()
    start = next(i for i, l in enumerate(lines) if "Mass distribution read" in l)
    block = [l for l in lines[start:start + 16] if l.strip()]
    mass_lines = [l for l in block if l.strip().startswith("Mass ") and "=" in l]
    cg_lines = [l for l in block if l.strip().startswith("C.G.")]
    # The second Mass and C.G. lines are in the named units.
    m_value, m_unit = mass_lines[1].split("=")[1].split()
    kg = float(m_value) * MASS[m_unit.lower()]
    *cg, l_unit = cg_lines[1].split("=")[1].split()
    metre = LENGTH[l_unit.lower()]
    cg = [float(c) * metre for c in cg]
    rows = [l for l in block if "|" in l][:3]
    unit = re.search(r"\|\s+(\S+)\s*$", rows[1]).group(1)  # kg-m^2 or slug-ft^2
    m_name, l_name = unit.split("-")
    inertia_si = MASS[m_name.lower()] * LENGTH[l_name.split("^")[0].lower()] ** 2
    t = [numbers(r.split("|")[1]) for r in rows]  # upper triangle, AVL axes
    T = [[t[0][0], t[0][1], t[0][2]], [t[0][1], t[1][0], t[1][1]], [t[0][2], t[1][1], t[2][0]]]
    # Our axes: (x, y, z) -> (-x, y, -z); entry (i, j) changes sign when one of i, j is y.
    flip = [-1.0, 1.0, -1.0]
    inertia = [[T[i][j] * flip[i] * flip[j] * inertia_si for j in range(3)] for i in range(3)]
    # FN: n Area CL ... name; "(YDUP)" images belong to their surface. Areas in Lunit^2: the
    # Lunit of the C.G. line's first form (Lunit) to metres is the ratio of the two lines.
    cg_lunit = numbers(cg_lines[0].split("=")[1])
    ratio = next((c / l for c, l in zip(cg, cg_lunit) if abs(l) > 1e-6), None)
    areas = {}
    try:
        fn = next(i for i, l in enumerate(lines) if "Surface Forces (referred to Sref" in l)
    except StopIteration:
        fn = None
    if fn is not None:
        head = next(i for i in range(fn, len(lines)) if lines[i].split()[:2] == ["n", "Area"])
        for l in lines[head + 1:]:
            m = re.match(r"\s*\d+\s+(" + NUMBER + r")\s+(?:" + NUMBER + r"\s+){8}(.*)$", l)
            if not m:
                break
            name = m.group(2).replace("(YDUP)", "").strip()
            areas[name] = areas.get(name, 0.0) + float(m.group(1))
    # With iYsym = 1 AVL holds the right halves alone (the image is implied): whole areas.
    if iysym(path) == 1:
        areas = {n: 2.0 * a for n, a in areas.items()}
    return {"mass_kg": kg, "cg_m": [-cg[0], cg[1], -cg[2]], "inertia_kg_m2": inertia,
            "surface_areas_lunit2": areas, "lunit_m": ratio}


def iysym(path):
    """The geometry's iYsym: the first number of its third data line (title, Mach, iYsym)."""
    data = [l for l in path.read_text().splitlines()
            if l.strip() and not l.lstrip().startswith(("#", "!"))]
    return int(float(data[2].split()[0]))


def key(name):
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")


def ours(airplane, path):
    out = subprocess.run([airplane, "info", str(path), "--json"], text=True,
                         capture_output=True, timeout=120)
    if out.returncode != 0:
        sys.exit(f"{path}: airplane info failed: {out.stderr.strip()}")
    j = json.loads(out.stdout)
    ft, slug_ft2 = 0.3048, 0.45359237 * 9.80665 / 0.3048 * 0.3048 ** 2
    areas = {}
    for s in j["surfaces"]:
        k = key(s["name"]).removesuffix("-image")
        areas[k] = areas.get(k, 0.0) + s["area_ft2"] * ft * ft
    return {"mass_kg": j["mass_kg"], "cg_m": [c * ft for c in j["cg_ft"]],
            "inertia_kg_m2": [[x * slug_ft2 for x in row] for row in j["inertia_slug_ft2"]],
            "surface_areas_m2": areas}


def compare(name, a, b, scale):
    d = abs(a - b) / scale if scale > 0 else abs(a - b)
    print(f"  {name:<22} AVL {a:12.6g}   ours {b:12.6g}   diff {d:8.1e}")
    return d


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--avl", required=True)
    p.add_argument("--airplane", required=True)
    p.add_argument("--store")
    p.add_argument("files", nargs="+", type=pathlib.Path)
    args = p.parse_args()
    stored = {}
    worst = 0.0
    for path in args.files:
        avl = run_avl(args.avl, path.resolve())
        our = ours(args.airplane, path)
        print(f"{path.name}:")
        worst = max(worst, compare("mass, kg", avl["mass_kg"], our["mass_kg"], avl["mass_kg"]))
        span = max(math.sqrt(sum(our["surface_areas_m2"].values())), 1e-9)
        for i, axis in enumerate("xyz"):
            worst = max(worst, compare(f"CG {axis}, m", avl["cg_m"][i], our["cg_m"][i], span))
        big = max(abs(x) for row in avl["inertia_kg_m2"] for x in row)
        for i, j, label in [(0, 0, "Ixx"), (1, 1, "Iyy"), (2, 2, "Izz"), (0, 1, "-Ixy"),
                            (0, 2, "-Ixz"), (1, 2, "-Iyz")]:
            worst = max(worst, compare(f"{label}, kg m^2", avl["inertia_kg_m2"][i][j],
                                       our["inertia_kg_m2"][i][j], big))
        areas = {}
        for n, a in avl["surface_areas_lunit2"].items():
            a_m2 = a * (avl["lunit_m"] or 1.0) ** 2
            areas[key(n)] = a_m2
            if key(n) in our["surface_areas_m2"]:
                worst = max(worst, compare(f"area {n}, m^2", a_m2, our["surface_areas_m2"][key(n)],
                                           a_m2))
            else:
                print(f"  area {n}: AVL {a_m2:.6g} m^2, no surface of ours by that name")
        stored[path.name] = {"mass_kg": avl["mass_kg"], "cg_m": avl["cg_m"],
                             "inertia_kg_m2": avl["inertia_kg_m2"], "surface_areas_m2": areas}
    print(f"largest relative difference: {worst:.1e}")
    if args.store:
        header = {"_source": "AVL 3.32 (RobotLocomotion/avl) reading each file with its .mass, "
                             "as printed (4 significant digits); SI, body axes x forward, z "
                             "down; written by tools/avl_reference_check.py --store"}
        pathlib.Path(args.store).write_text(json.dumps({**header, **stored}, indent=1) + "\n")


if __name__ == "__main__":
    main()
