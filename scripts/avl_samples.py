#!/usr/bin/env python3
"""AVL 3.32 on its own sample airplanes in level flight: the reference of
tests/cli/test_avl_samples.py (issue 21, item 6).

    scripts/avl_samples.py AVL_BINARY [--runs AVL_RUNS_FOLDER] [--out OUT_FOLDER] [NAME ...]
    scripts/avl_samples.py AVL_BINARY --variants   # OUT/variants: edited bd and plane (VARIANTS)

NAME defaults to the samples of AVL's runs/ folder with a mass file: allegro bd bd2 plane
supergee supra supra0; --runs to AVL_BINARY's ../../src/runs (AVL's source tree as built);
--out to tests/data/avl-samples. Needs only AVL (not our program) and the standard library.

The flight condition, chosen so that both programs fly the same one without either knowing the
other's answer: **level flight** (flight path 0) at the run case 1's C_L (allegro, without a
run file: 0.7), trimmed in pitch by the control named elevator, in the mass file's air density,
with g = 9.80665 m/s^2 (ours; the mass files say 9.81 or 32.18 ft/s^2), the mass file's mass,
inertia and CG, apparent mass of the air on (AVL adds it when it reads a mass file: MSET 0). Ours
is `airplane derivatives|modes NAME.avl --aero vortex-lattice --level --cl CL` (an ideal thrust
fixed in the body holds the drag; AVL has no thrust and leaves the drag unbalanced: neither
changes the linearisation, a constant body force having no derivatives).

For each NAME, in a copy of the runs folder:

* pass 1: AVL reads NAME.avl, NAME.run (when there is one) and NAME.mass; MSET 0; OPER; C1 with
  G 9.80665 (in the mass file's units) and C CL: level flight, V = sqrt(2 m g / (rho Sref CL));
  X; S saves the run case (its velocity and alpha).
* pass 2: the same files; MSET 0; OPER with the constraints alpha -> CL and elevator -> Cm 0;
  M sets V, rho and g of pass 1 and the elevation (pitch attitude) to pass 1's alpha, so that
  the flight path is level (C1 would set it to 0: body axes level, a descent at -alpha); X; ST
  and SB (the stability- and body-axis derivatives); MODE N, W (eigenvalues), S (system
  matrix). The elevation changes only the weight's direction in MODE, not the aerodynamics.
* NAME_nobody: for the samples with a BODY (bd, bd2, supra) the same two passes on NAME.avl
  without its BODY blocks, to measure what AVL's slender-body model of the fuselage adds (we
  model no bodies yet).

Writes OUT/NAME_{st,sb,eig,sys,run}.txt (AVL's own files, unchanged) and OUT/summary.json: per
NAME the flight condition (C_L, V in m/s, rho in kg/m^3, alpha), the stability-axis
derivatives, and the five modes of run case 1 (each eigenvalue assigned to the longitudinal or
lateral 4x4 block of the system matrix whose characteristic polynomial it nearly zeroes, by
tools/avl_apparent_mass.py's classify), and phugoid_controls_scaled: the phugoid of AVL's own
longitudinal matrix with the trimmed controls' share of the loads growing with V^2, which AVL's
MODE holds fixed (phugoid_controls_scaled() says how; docs/validation.md, cause 5). CI cannot run it (it needs AVL).
"""

import argparse
import importlib.util
import json
import math
import pathlib
import re
import shutil
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
SPEC = importlib.util.spec_from_file_location("avl_apparent_mass",
                                              HERE.parent / "tools" / "avl_apparent_mass.py")
amass = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(amass)

SAMPLES = amass.SAMPLES
NUMBER = amass.NUMBER
G_SI = 9.80665  # m/s^2, ours (src/core/units)
M_PER = {"m": 1.0, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}
KG_PER = {"kg": 1.0, "g": 0.001, "lb": 0.45359237, "slug": 0.45359237 * G_SI / 0.3048}
DERIVATIVES = ["CLa", "Cma", "CYb", "Clb", "Cnb", "Clp", "Cnp", "Clr", "Cnr", "CLq", "Cmq",
               "CYp", "CYr", "Xnp"]


def named_units(mass_file):
    """Metres per length unit and kilograms per mass unit the mass file's numbers are in (its
    Lunit and Munit names: 'Lunit = 0.0254 m' means the geometry is in inches but the named
    unit, in which AVL prints velocity and density, is the metre)."""
    units = {}
    for line in mass_file.read_text().splitlines():
        m = re.match(r"\s*(Lunit|Munit)\s*=\s*" + NUMBER + r"\s+(\S+)", line)
        if m:
            units[m.group(1)] = m.group(2)
    return M_PER[units.get("Lunit", "m")], KG_PER[units.get("Munit", "kg")]


def mass_file_rho(mass_file):
    for line in mass_file.read_text().splitlines():
        m = re.match(r"\s*rho\s*=\s*(" + NUMBER + ")", line)
        if m:
            return float(m.group(1))
    return 1.0


def without_bodies(avl_text):
    """The geometry without its BODY blocks (each runs to the next SURFACE or BODY keyword)."""
    out, skip = [], False
    for line in avl_text.splitlines():
        key = line.strip().upper()[:4]
        if key == "BODY":
            skip = True
        elif key == "SURF":
            skip = False
        if not skip:
            out.append(line)
    return "\n".join(out) + "\n"


def run_value(run_text, key):
    """The first 'key = number' of run case 1 in an AVL run file."""
    m = re.search(r"^\s*" + re.escape(key) + r"\s*=\s*(" + NUMBER + ")", run_text, re.M)
    return float(m.group(1))


def values(text):
    """Every 'name = number' of an AVL listing, the first of each name."""
    out = {}
    for m in re.finditer(r"([A-Za-z][\w']*)\s*=\s*(" + NUMBER + ")", text):
        out.setdefault(m.group(1), float(m.group(2)))
    return out


def roots(c):
    """The roots of the polynomial c (highest power first, c[0] = 1), Durand-Kerner."""
    n = len(c) - 1

    def p(x):
        return sum(ck * x ** (n - k) for k, ck in enumerate(c))

    z = [(0.4 + 0.9j) ** k for k in range(n)]
    for _ in range(2000):
        new = []
        for i, zi in enumerate(z):
            d = 1.0
            for j, zj in enumerate(z):
                if j != i:
                    d *= zi - zj
            new.append(zi - p(zi) / d)
        if max(abs(a - b) for a, b in zip(new, z)) < 1e-13 * max(1.0, max(map(abs, z))):
            return new
        z = new
    sys.exit(f"no convergence of the roots of {c}")


def system_inputs(path):
    """The control columns (B, per degree) of a MODE S file, and their names."""
    text = path.read_text()
    names = next(l for l in text.splitlines() if "|" in l).split("|")[1].split()
    rows = []
    for line in text.splitlines():
        v = re.findall(NUMBER, line)
        if len(v) >= 12 + len(names) and "u" not in line:
            rows.append([float(x.replace("D", "E")) for x in v[12:12 + len(names)]])
    return names, rows


def phugoid_controls_scaled(tag, work, st, alpha_deg):
    """The phugoid of AVL's own longitudinal system matrix with the controls' share of the
    loads growing with the speed as the rest does (V^2 at a fixed flow direction).

    AVL's circulation is GAM_U (V, Omega) + GAM_D delta, GAM_D solved at the current velocity
    (asetup.f); the velocity derivatives of the loads in MODE's matrix hold GAM_U's part alone,
    so the share B delta the trimmed deflections add is held fixed as u and w change. Scaled as
    V^2 it adds - B delta (cos alpha, sin alpha) / V to the u and w columns (AVL's axes, V in
    the run's units). AVL's own numbers only; the restored root is what a linearisation in
    which every load scales with the dynamic pressure (ours) should give."""
    a = amass.system_matrix(work / f"{tag}_sys.txt")
    names, b = system_inputs(work / f"{tag}_sys.txt")
    vee = run_value((work / f"{tag}_run.txt").read_text(), "velocity")
    delta = [st.get(n, 0.0) for n in names]
    share = [sum(bk * d for bk, d in zip(row, delta)) for row in b]
    ca, sa = math.cos(math.radians(alpha_deg)), math.sin(math.radians(alpha_deg))
    lon = [[a[i][j] for j in range(4)] for i in range(4)]
    for i in range(4):
        lon[i][0] -= share[i] * ca / vee
        lon[i][1] -= share[i] * sa / vee
    pair = sorted([z for z in roots(amass.char_poly(lon)) if z.imag > 0], key=abs)
    return [pair[0].real, pair[0].imag]


def one_sample(binary, runs, out, name, work, geometry):
    """Both passes on `geometry` (NAME.avl or its body-free copy); the results keyed as `tag`."""
    tag = geometry[:-4]
    cl = amass.run_cl(runs / f"{name}.run")
    elevator = amass.elevator_index(runs / f"{name}.avl")
    cl = 0.7 if cl is None else cl
    run = f"{name}.run" if (runs / f"{name}.run").exists() else "none.run"
    args = [geometry, run, f"{name}.mass"]
    m_per, kg_per = named_units(runs / f"{name}.mass")
    g = G_SI / m_per
    rho = mass_file_rho(runs / f"{name}.mass")
    trim = [f"A C {cl}", f"D{elevator} PM 0"]
    # Pass 1: level flight at the C_L (C1 gives V), the run case saved for its V and alpha.
    amass.avl(binary, args, ["PLOP", "G", "", "MSET", "0", "OPER"] + trim +
              ["C1", f"G {g}", f"C {cl}", "", "X", "S", f"{tag}_1.run", "", "", "QUIT"], work)
    case = (work / f"{tag}_1.run").read_text()
    v, alpha = run_value(case, "velocity"), run_value(case, "alpha")
    # Pass 2: the same state with the pitch attitude of level flight, the listings and modes.
    text = amass.avl(binary, args, ["PLOP", "G", "", "MSET", "0", "OPER"] + trim + [
        "M", f"V {v}", f"D {rho}", f"G {g}", f"E {alpha}", "", "X", "ST", f"{tag}_st.txt", "SB",
        f"{tag}_sb.txt", "S", f"{tag}_run.txt", "", "", "MODE", "N", "W", f"{tag}_eig.txt", "S",
        f"{tag}_sys.txt", "", "QUIT"
    ], work)
    for kind in ["st", "sb", "eig", "sys", "run"]:
        shutil.copy(work / f"{tag}_{kind}.txt", out / f"{tag}_{kind}.txt")
    st = values((work / f"{tag}_st.txt").read_text())
    saved = (work / f"{tag}_run.txt").read_text()
    if abs(run_value(saved, "elevation") - alpha) > 1e-3 or abs(st["Alpha"] - alpha) > 1e-3:
        sys.exit(f"{tag}: AVL did not fly pass 1's alpha {alpha} level:\n{text[-3000:]}")
    modes = amass.classify(amass.eigenvalues(work / f"{tag}_eig.txt"),
                           amass.system_matrix(work / f"{tag}_sys.txt"))
    return {
        "cl": cl, "alpha_deg": st["Alpha"], "elevation_deg": run_value(saved, "elevation"),
        "velocity_m_s": v * m_per, "density_kg_m3": rho * kg_per / m_per ** 3,
        "elevator_deg": st.get("elevator"), "cd": st["CDtot"],
        "derivatives": {k: st[k] for k in DERIVATIVES if k in st}, "modes": modes,
        "phugoid_controls_scaled": phugoid_controls_scaled(tag, work, st, st["Alpha"])
    }


def bd_wing(nspan_sspace):
    """bd.avl with its WING's SURFACE line "6  1.0   30 -2.0" made "6  1.0 NSPAN_SSPACE"."""
    def edit(text):
        assert "6  1.0   30 -2.0" in text
        return text.replace("6  1.0   30 -2.0", f"6  1.0   {nspan_sspace}".rstrip(), 1)
    return edit


def bd_per_segment(text):
    """bd.avl with the wing's 30 strips given per segment as our old import laid them (9, 12,
    7, 1, 1 by span, each at Sspace -2.0) instead of on its SURFACE line."""
    text = bd_wing("")(text)
    lines, out, counts, wing = text.splitlines(), [], iter([9, 12, 7, 1, 1]), False
    for i, line in enumerate(lines):
        if line.strip().upper().startswith("SURFACE"):
            wing = lines[i + 1].strip() == "WING"
        if wing and i > 0 and lines[i - 1].strip().upper().startswith("SECTION"):
            n = next(counts, None)
            line = "  ".join(line.split()[:5] + ([str(n), "-2.0"] if n else []))
        out.append(line)
    return "\n".join(out) + "\n"


def plane_fin_up(text):
    """plane.avl with its FIN's TRANSLATE 6 0 0.5 made 6 0 0.6: the fin's root 0.1 ft above
    the stab's plane."""
    i = text.index("FIN")
    j = text.index("6.0   0.0  0.5", i)
    return text[:j] + "6.0   0.0  0.6" + text[j + len("6.0   0.0  0.5"):]


# The variants of docs/validation.md's causes 4 and 7: (tag, sample, geometry edit).
VARIANTS = [("bd_seg", "bd", bd_per_segment), ("bd_eq60", "bd", bd_wing("60 0.0")),
            ("bd_cos30", "bd", bd_wing("30 1.0")), ("plane_fin", "plane", plane_fin_up)]


def variants(binary, runs, out, work):
    """AVL on the variants of VARIANTS, each flown as its sample: OUT/variants/TAG.avl (the
    geometry), TAG_{st,sb,eig,sys,run}.txt and summary.json."""
    folder = out / "variants"
    folder.mkdir(parents=True, exist_ok=True)
    summary = {"source": "AVL 3.32 by scripts/avl_samples.py --variants", "samples": {}}
    for tag, name, edit in VARIANTS:
        text = edit((runs / f"{name}.avl").read_text())
        (work / f"{tag}.avl").write_text(text)
        (folder / f"{tag}.avl").write_text(text)
        summary["samples"][tag] = one_sample(binary, runs, folder, name, work, f"{tag}.avl")
        print(tag, json.dumps(summary["samples"][tag]))
    (folder / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("avl", type=pathlib.Path)
    ap.add_argument("--runs", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, default=HERE.parent / "tests/data/avl-samples")
    ap.add_argument("--variants", action="store_true",
                    help="only the variants of bd and plane (docs/validation.md, causes 4, 7)")
    ap.add_argument("names", nargs="*", default=SAMPLES)
    a = ap.parse_intermixed_args()
    binary = a.avl.resolve()
    runs = a.runs or binary.parent.parent.parent / "src" / "runs"
    a.out.mkdir(parents=True, exist_ok=True)
    summary = {"source": "AVL 3.32 (RobotLocomotion/avl) by scripts/avl_samples.py",
               "g_m_s2": G_SI, "samples": {}}
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp) / "runs"
        shutil.copytree(runs, work)
        if a.variants:
            variants(binary, runs, a.out, work)
            return
        for name in a.names:
            geometries = [f"{name}.avl"]
            text = (runs / f"{name}.avl").read_text()
            if re.search(r"^\s*BODY", text, re.M | re.I):
                (work / f"{name}_nobody.avl").write_text(without_bodies(text))
                geometries.append(f"{name}_nobody.avl")
            for geometry in geometries:
                result = one_sample(binary, runs, a.out, name, work, geometry)
                summary["samples"][geometry[:-4]] = result
                print(geometry[:-4], json.dumps(result))
    (a.out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")


if __name__ == "__main__":
    main()
