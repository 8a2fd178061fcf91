"""Ours against AVL 3.32 on AVL's own sample airplanes (issue 21, item 6; docs/validation.md).

Every sample of AVL's runs/ folder with a mass file (allegro, bd, bd2, plane, supergee, supra,
supra0), flown by both programs in level flight at its run case 1's C_L, in the mass file's air
density, g = 9.80665 m/s^2, apparent mass of the air on, trimmed in pitch by the elevator. AVL's
side is stored in tests/data/avl-samples/ by scripts/avl_samples.py (which says how it drives
AVL); ours is `airplane derivatives|modes NAME.avl --aero vortex-lattice --level --cl CL
--density-kg-m3 RHO --json` on the geometry copied in tests/data/avl-runs/.

The figures (issue 21): trim alpha within 0.2 deg; C_La, C_ma, C_Yb, C_lb, C_nb, C_lp, C_nr
within 3 %; the cross terms C_np, C_lr within 10 % or 0.005; each of the five modes' eigenvalue
within 5 % (|lambda - lambda_AVL| <= 0.05 |lambda_AVL|); and the phugoid within 5 % of AVL's own
system matrix's with the controls' share of the loads scaled as V^2 (phugoid_scaled: AVL's MODE
holds that share fixed, docs/validation.md). A figure that a true modelling difference
keeps outside is listed in KNOWN with the measured difference and its cause: it runs as an
expected failure (strict: it fails if it starts to pass) and nothing else is loosened.

`python3 tests/cli/test_avl_samples.py` prints the table of docs/validation.md.
"""

import functools
import json
import pathlib
import re
import sys
import tempfile

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from test_cli import ROOT, run_json  # noqa: E402

RUNS = ROOT / "tests" / "data" / "avl-runs"
REF = json.loads((ROOT / "tests" / "data" / "avl-samples" / "summary.json").read_text())
SAMPLES = ["allegro", "bd", "bd2", "plane", "supergee", "supra", "supra0"]

# AVL's name -> (our stability-axis coefficient, variable) and the tolerance class.
DERIVATIVES = {
    "CLa": ("CL", "alpha"), "Cma": ("Cm", "alpha"), "CYb": ("CY", "beta"),
    "Clb": ("Cl", "beta"), "Cnb": ("Cn", "beta"), "Clp": ("Cl", "p_hat"),
    "Cnr": ("Cn", "r_hat"), "Cnp": ("Cn", "p_hat"), "Clr": ("Cl", "r_hat"),
}
CROSS = {"Cnp", "Clr"}
MODES = ["short_period", "phugoid", "roll", "dutch_roll", "spiral"]

# Why a figure stays outside, with the numbers measured (docs/validation.md). Keyed
# (sample, figure, section_drag): section_drag False is the like-with-like run.
SECTION_DRAG = ("our import gives sections without CDCL (all of these) the NACA drag bucket, "
                "c_d about 0.008, AVL none: the strips' drag changes with yaw and roll rate "
                "(Delta C_nr about -c_d/3) and the glide's drag; without it (the like-with-like "
                "test) this figure is within")
CONTROLS_FIXED = ("AVL's MODE holds the trimmed controls' share of the loads fixed as the "
                  "speed changes: its circulation is GAM_U (V, Omega) + GAM_D delta with GAM_D "
                  "solved at the current velocity (asetup.f), and its velocity derivatives are "
                  "GAM_U's alone, so dq/du lacks the elevator's trim moment growing with V^2 "
                  "(AVL's own body-axis Cmu, Cmw break u Cmu + w Cmw = 2 Cm by exactly "
                  "Cm_delta delta); ours scales every load with the dynamic pressure. AVL's "
                  "own matrix with that share scaled as V^2 (phugoid_scaled, summary.json) "
                  "gives {scaled}, ours like with like {ours}: within 3 %")
APPARENT_LAYOUT = ("AVL's apparent mass (amass.f, APPGET) keeps only the translational and the "
                   "rotational 3x3 blocks of the strips' m_a J J^T (no coupling of a strip's "
                   "normal velocity from w with that from q) and takes the rotational arms "
                   "about the geometry's origin, not the CG; ours is the whole 6x6 about the "
                   "CG (docs/equations.md, AM-5). Ours with AVL's layout (an experiment, "
                   "docs/validation.md): {avl_layout} from AVL's")
LIKE = {
    ("allegro", "short_period"): APPARENT_LAYOUT.format(avl_layout="-10.84 +- 4.73i, 0.1 %"),
    # With the body in the lattice (bd, bd2, supra have a BODY) these moved from 4.98-4.99 %
    # to 5.1-5.3 % (ours -11.38 +- 3.54i against -10.99 +- 4.03i on bd): the same cause, AVL's
    # apparent-mass layout, which brings all seven short periods within 0.1-0.8 %.
    ("bd", "short_period"): APPARENT_LAYOUT.format(avl_layout="within 0.1-0.8 % on all seven"),
    ("bd2", "short_period"): APPARENT_LAYOUT.format(avl_layout="within 0.1-0.8 % on all seven"),
    ("supra", "short_period"): APPARENT_LAYOUT.format(
        avl_layout="within 0.1-0.8 % on all seven"),
    ("plane", "Cnb"): "NOT EXPLAINED (cause not found): 0.03192 against 0.03099 (3.0 %, "
    "just outside); a lead, not confirmed: with the fin's root moved 0.1 ft up, off the "
    "stab's plane, AVL's C_nb moves by -1.1 %, ours by -2.8 % (as imported): the fin-stab "
    "junction",
    ("allegro", "phugoid"): CONTROLS_FIXED.format(scaled="-0.120 +- 1.073i",
                                                  ours="-0.130 +- 1.076i"),
    ("plane", "phugoid"): CONTROLS_FIXED.format(scaled="-0.043 +- 0.672i",
                                                ours="-0.045 +- 0.671i"),
    ("supergee", "phugoid"): CONTROLS_FIXED.format(scaled="-0.127 +- 1.139i",
                                                   ours="-0.136 +- 1.140i"),
    ("supra", "phugoid"): CONTROLS_FIXED.format(scaled="-0.116 +- 0.758i",
                                                ours="-0.121 +- 0.768i"),
    ("supra0", "phugoid"): CONTROLS_FIXED.format(scaled="-0.112 +- 0.779i",
                                                 ours="-0.117 +- 0.781i"),
}
# As imported, the figures the sections' drag moves outside (within in the like-with-like run).
AS_IMPORTED = {
    ("plane", "Cnr"): "9.3 %, 2.5 %", ("supra", "Cnr"): "3.9 %, 0.2 %",
    ("bd2", "Cnr"): "3.03 %, 0.5 %",
    ("supra0", "Cnr"): "3.7 %, 0.0 %", ("plane", "spiral"): "26.5 %, 4.1 %",
    ("plane", "CYb"): "4.9 %, 2.0 % (AVL's run case adds CDo 0.00835, -CDo in C_Yb)",
    ("allegro", "spiral"): "5.6 %, 0.2 %", ("supergee", "spiral"): "9.0 %, 1.9 %",
    ("supra", "spiral"): "8.4 %, 0.6 %", ("supra0", "spiral"): "7.4 %, 0.3 %",
}
KNOWN = {(n, f, False): r for (n, f), r in LIKE.items()}
KNOWN.update({(n, f, True): r for (n, f), r in LIKE.items()})
KNOWN.update({(n, f, True): f"{SECTION_DRAG} (as imported, like with like: {r})"
              for (n, f), r in AS_IMPORTED.items()})


WORK = tempfile.TemporaryDirectory(prefix="avl-samples-")


def without_section_drag(name):
    """The sample imported, its sections' profile drag set to zero: AVL gives a section without
    CDCL (none of these samples has one) no profile drag, our import the NACA drag bucket
    c_d = 0.0055 + 0.0065 (c_l - c_l,i)^2 (docs/avl.md). ours() then sets the CDo AVL flew."""
    out = pathlib.Path(WORK.name) / name
    out.mkdir()
    run_json("import", RUNS / f"{name}.avl", "-o", out / f"{name}.toml", "--json")
    for polar in (out / f"{name}-airfoils").glob("*.txt"):
        rows = []
        for line in polar.read_text().splitlines():
            t = line.split()
            if len(t) == 5 and re.match(r"-?[\d.]", t[0]):  # alpha CL CD CDp CM
                line = "  " + "  ".join(t[:2] + ["0"] + t[3:])
            rows.append(line)
        polar.write_text("\n".join(rows) + "\n")
    # AVL's run-case CDo on Sref as the profile drag area (--set cannot reach [model]'s yet).
    model = out / f"{name}.toml"
    area = run_case_cdo(name) * sref_m2(model)
    text = re.sub(r"^profile_drag_area_m2 = .*\n", "", model.read_text(), flags=re.M)
    model.write_text(text.replace("[model]\n", f"[model]\nprofile_drag_area_m2 = {area!r}\n", 1))
    return model


def run_case_cdo(name):
    """The CDo AVL flew (its run case 1's; the header's CDp, except plane.run's 0.00835, which
    the import, reading no run file, does not know)."""
    text = (ROOT / "tests" / "data" / "avl-samples" / f"{name}_run.txt").read_text()
    return float(re.search(r"^\s*CDo\s*=\s*(\S+)", text, re.M).group(1))


def sref_m2(model):
    return run_json("info", model)["reference_area_ft2"] * 0.3048**2


@functools.lru_cache(maxsize=None)
def ours(name, section_drag=True):
    """Our trim, stability-axis derivatives and modes at the sample's flight condition."""
    ref = REF["samples"][name]
    model = RUNS / f"{name}.avl" if section_drag else without_section_drag(name)
    args = (model, "--aero", "vortex-lattice", "--level", "--cl", str(ref["cl"]),
            "--density-kg-m3", repr(ref["density_kg_m3"]))
    d = run_json("derivatives", *args)
    m = run_json("modes", *args)
    s = d["stability_axes"]["derivatives"]
    return {
        "alpha_deg": d["trim"]["alpha_deg"],
        "velocity_m_s": d["flight_point"]["tas_m_s"],
        "derivatives": {k: s[c][v] for k, (c, v) in DERIVATIVES.items()},
        "modes": {x["name"]: complex(x["real_per_s"], x["imag_rad_s"]) for x in m["modes"]},
    }


# AVL's phugoid from its own system matrix with the controls' share of the loads scaled as V^2
# (scripts/avl_samples.py, phugoid_controls_scaled), against ours.
SCALED = "phugoid_scaled"
FIGURES = ["alpha"] + list(DERIVATIVES) + MODES + [SCALED]


def within(name, figure, section_drag=True, reference=None):
    """Whether our figure is within the issue's tolerance of AVL's, and the two numbers.
    `reference` names AVL's run (default: the sample as given; NAME_nobody without its BODY)."""
    ref, us = REF["samples"][reference or name], ours(name, section_drag)
    if figure == "alpha":
        a, b = us["alpha_deg"], ref["alpha_deg"]
        return abs(a - b) <= 0.2, a, b
    if figure in DERIVATIVES:
        a, b = us["derivatives"][figure], ref["derivatives"][figure]
        if figure in CROSS:
            return abs(a - b) <= max(0.10 * abs(b), 0.005), a, b
        return abs(a - b) <= 0.03 * abs(b), a, b
    # Ours names each mode by its eigenvector and prints a pair once, imag >= 0, as stored.
    if figure == SCALED:
        a, b = us["modes"].get("phugoid"), complex(*ref["phugoid_controls_scaled"])
        return a is not None and abs(a - b) <= 0.05 * abs(b), a, b
    a, b = us["modes"].get(figure), complex(*ref["modes"][figure])
    return a is not None and abs(a - b) <= 0.05 * abs(b), a, b


def cases(section_drag):
    for name in SAMPLES:
        for figure in FIGURES:
            reason = KNOWN.get((name, figure, section_drag))
            marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
            yield pytest.param(name, figure, marks=marks, id=f"{name}-{figure}")


def test_same_flight_condition():
    """Both fly the same speed (level flight at the same C_L, density, mass and g)."""
    for name in SAMPLES:
        assert ours(name)["velocity_m_s"] == pytest.approx(
            REF["samples"][name]["velocity_m_s"], rel=2e-3), name


@pytest.mark.parametrize("name,figure", list(cases(True)))
def test_against_avl(name, figure):
    ok, a, b = within(name, figure)
    assert ok, f"{name} {figure}: ours {a}, AVL {b}"


@pytest.mark.parametrize("name,figure", list(cases(False)))
def test_against_avl_without_section_drag(name, figure):
    """Like with like: our sections without the profile drag AVL does not give them, and AVL's
    run-case CDo as our profile drag area."""
    ok, a, b = within(name, figure, section_drag=False)
    assert ok, f"{name} {figure} (no section drag): ours {a}, AVL {b}"


def show(z):
    if isinstance(z, complex):
        return f"{z.real:.4g}" + (f" ± {abs(z.imag):.3g}i" if abs(z.imag) > 0 else "")
    return f"{z:.4g}"


def difference(figure, a, b):
    if figure == "alpha":
        return f"{a - b:+.3f}°"
    return f"{abs(a - b) / abs(b) * 100:.1f} %"


def table(name):
    """The Markdown table of one sample: each figure, AVL's, ours as imported and without the
    sections' profile drag, each with its difference (and * where outside the figure)."""
    nobody = f"{name}_nobody" in REF["samples"]
    rows = ["| figure | AVL 3.32 | ours | diff. | ours, no section drag | diff. |"
            + (" AVL without BODY |" if nobody else ""),
            "|---|---|---|---|---|---|" + ("---|" if nobody else "")]
    for figure in FIGURES:
        row = None
        for section_drag in (True, False):
            ok, a, b = within(name, figure, section_drag)
            if row is None:
                row = f"| {figure} | {show(b)} |"
            row += f" {show(a)} | {difference(figure, a, b)}{'' if ok else ' *'} |"
        if nobody:
            row += f" {show(within(name, figure, reference=f'{name}_nobody')[2])} |"
        rows.append(row)
    return "\n".join(rows)


if __name__ == "__main__":
    for n in sys.argv[1:] or SAMPLES:
        print(f"\n### {n}\n\n{table(n)}")
