"""AVL models end to end (docs/avl.md): each test model imports and its info, trim, modes and
draw work; `airplane import` writes a model file that flies like the .avl; `airplane export
avl` writes files that import back to the same trim.

AIRPLANE_BIN names the program (CTest sets it); without it, build/airplane is used.
"""


import json
import math
import pathlib
import re

import pytest

# The command-line tests' own runner (AIRPLANE_BIN or build/airplane), not a copy of it.
from test_cli import ROOT, run, run_json

AVL = ROOT / "tests" / "data" / "avl-models"
FLYING = ["rect-tail", "tapered-swept", "polyhedral-sailplane", "flaps-ailerons", "transformed",
          "with-body"]


@pytest.mark.parametrize("name", FLYING)
def test_every_test_model_imports_flies_and_draws(name, tmp_path):
    model = AVL / f"{name}.avl"
    info = run_json("info", model)
    assert info["panel_count"] > 0
    trim = run_json("trim", model)
    assert -10 < trim["alpha_deg"] < 15
    modes = run_json("modes", model)
    assert len(modes["modes"]) >= 4
    svg = tmp_path / "v.svg"
    run("draw", model, "-o", svg)
    assert svg.read_text().startswith("<svg") or "<svg" in svg.read_text()[:200]


def test_import_writes_a_model_that_flies_as_the_avl(tmp_path):
    out = tmp_path / "sailplane.toml"
    p = run("import", AVL / "polyhedral-sailplane.avl", "-o", out)
    assert "wrote" in p.stdout
    assert "airplane: note: " in p.stderr
    text = out.read_text()
    assert text.startswith("# Imported from ")
    assert "[[surface.section]]" in text and "[[surface.section.control]]" in text
    assert (tmp_path / "sailplane-airfoils").is_dir()
    a = run_json("trim", AVL / "polyhedral-sailplane.avl")
    b = run_json("trim", out)
    assert b["alpha_deg"] == pytest.approx(a["alpha_deg"], abs=1e-9)
    assert b["tas_kt"] == pytest.approx(a["tas_kt"], rel=1e-9)


def test_export_then_import_gives_the_same_trim(tmp_path):
    run("export", "avl", "cessna150", "-o", tmp_path)
    avl, mass = tmp_path / "cessna150.avl", tmp_path / "cessna150.mass"
    assert avl.is_file() and mass.is_file()
    text = avl.read_text()
    assert "YDUPLICATE" in text and "#@airplane" in text
    info = run_json("info", avl)
    base = run_json("info", "cessna150")
    assert info["panel_count"] == base["panel_count"]
    assert info["mass_kg"] == pytest.approx(base["mass_kg"], rel=1e-12)


def test_a_geometry_without_its_mass_file_draws_but_does_not_fly(tmp_path):
    geometry = tmp_path / "lone.avl"
    geometry.write_text((AVL / "rect-tail.avl").read_text())
    run("info", geometry)
    run("draw", geometry, "-o", tmp_path / "v.svg")
    p = run("trim", geometry, check=False)
    assert p.returncode == 2
    assert "lone.avl has no mass file: expected lone.mass beside it or --mass FILE.mass" in p.stderr
    # --mass gives it one.
    assert run_json("trim", geometry, "--mass", AVL / "rect-tail.mass")["alpha_deg"] < 15


def test_mass_is_only_for_avl_models():
    p = run("trim", "cessna150", "--mass", AVL / "rect-tail.mass", check=False)
    assert p.returncode == 2
    assert "--mass: expected it only with an AVL model (.avl)" in p.stderr


def test_the_sailplane_in_both_formats_is_one_airframe(tmp_path):
    """examples/sailplane.avl and .mass are what `airplane export avl examples/sailplane.toml`
    writes; both load to the same airframe, trim alike, sweep their dihedral and draw."""
    examples = ROOT / "examples"
    e = run_json("export", "avl", examples / "sailplane.toml", "-o", tmp_path)
    files = ["sailplane.avl", "sailplane.mass"] + [pathlib.Path(f).name for f in e["airfoils"]]
    for name in files:
        assert (tmp_path / name).read_text() == (examples / name).read_text(), \
            f"regenerate examples/{name}"
    toml = run_json("info", examples / "sailplane.toml")
    avl = run_json("info", examples / "sailplane.avl")
    for key in ("panel_count", "mass_count"):
        assert avl[key] == toml[key]
    for key in ("mass_kg", "span_ft", "wing_area_ft2"):
        assert avl[key] == pytest.approx(toml[key], rel=1e-9)
    for a, b in zip(sum(avl["inertia_slug_ft2"], []), sum(toml["inertia_slug_ft2"], [])):
        assert a == pytest.approx(b, rel=1e-9, abs=1e-9 * abs(toml["inertia_slug_ft2"][0][0]))
    controls = {c["name"] for c in avl["controls"]}
    assert {"aileron", "elevator", "rudder"} <= controls
    # The airfoil is AVL's thin-airfoil version of the polar (camber, CLAF, CDCL): the trim is
    # close, not equal.
    assert run_json("trim", examples / "sailplane.avl")["alpha_deg"] == pytest.approx(
        run_json("trim", examples / "sailplane.toml")["alpha_deg"], abs=1.0)
    sweep = run_json("sweep", examples / "sailplane.avl", "--dihedral-deg", "0:8:2")
    assert 0 < sweep["neutral_dihedral_deg"] < 8
    run("draw", examples / "sailplane.avl", "-o", tmp_path / "s.svg")


# AVL 3.32's own reading of each test model: mass, CG, inertia about the CG and surface areas,
# stored by tools/avl_reference_check.py --store (CI cannot build AVL). AVL prints 4
# significant digits (hence 1e-3); its surface area is the sum of its strips' chord x width,
# which differs from the exact trapezoids that our panels hold by up to 2e-3 on these models.
AVL_REFERENCE = ROOT / "tests" / "data" / "avl" / "avl-models-reference.json"


@pytest.mark.parametrize("name", [n for n in FLYING if n != "transformed"])
def test_import_matches_avls_own_mass_properties_and_areas(name):
    ref = json.loads(AVL_REFERENCE.read_text())[f"{name}.avl"]
    info = run_json("info", AVL / f"{name}.avl")
    ft, slug_ft2 = 0.3048, 0.45359237 * 9.80665 * 0.3048
    assert info["mass_kg"] == pytest.approx(ref["mass_kg"], rel=1e-3)
    size = math.sqrt(sum(ref["surface_areas_m2"].values()))
    for ours, avl in zip(info["cg_ft"], ref["cg_m"]):
        assert ours * ft == pytest.approx(avl, abs=1e-3 * size)
    big = max(abs(x) for row in ref["inertia_kg_m2"] for x in row)
    for row_ours, row_avl in zip(info["inertia_slug_ft2"], ref["inertia_kg_m2"]):
        for ours, avl in zip(row_ours, row_avl):
            assert ours * slug_ft2 == pytest.approx(avl, abs=1e-3 * big)
    areas = {}
    for s in info["surfaces"]:
        k = re.sub(r"[^a-z0-9]+", "-", s["name"].lower()).strip("-").removesuffix("-image")
        areas[k] = areas.get(k, 0.0) + s["area_ft2"] * ft * ft
    assert set(areas) == set(ref["surface_areas_m2"])
    for k, a in ref["surface_areas_m2"].items():
        assert areas[k] == pytest.approx(a, rel=2e-3), k


# AVL's own sample airplanes (tests/data/avl-runs/README.md: runs/ of AVL 3.32, unchanged).
RUNS = ROOT / "tests" / "data" / "avl-runs"
RUN_NAMES = sorted(p.stem for p in RUNS.glob("*.avl"))
WITH_MASS = {"allegro", "bd", "bd2", "plane", "supergee", "supra", "supra0"}


def test_the_samples_are_all_there():
    assert len(RUN_NAMES) == 30
    assert {n for n in RUN_NAMES if (RUNS / f"{n}.mass").is_file()} == WITH_MASS


@pytest.mark.parametrize("name", RUN_NAMES)
def test_every_avl_sample_imports_and_the_written_model_loads_back(name, tmp_path):
    out = tmp_path / f"{name}.toml"
    p = run("import", RUNS / f"{name}.avl", "-o", out)
    assert out.is_file()
    text = out.read_text()
    back = run_json("info", out)
    direct = run_json("info", RUNS / f"{name}.avl")
    assert back["panel_count"] == direct["panel_count"]
    # supraf is a BODY alone (the fuselage pod of supra): no surfaces.
    assert (back["panel_count"] > 0) == (name != "supraf")
    assert back["mass_kg"] == pytest.approx(direct["mass_kg"], rel=1e-12)
    if name in WITH_MASS:
        assert "geometry_only" not in text
        assert "no_mass" not in back
    else:
        # A geometry without its mass file: a warning naming the file looked for, a model that
        # loads as geometry only, which no flight accepts.
        assert f"airplane: warning: {RUNS / name}.avl: no mass file (expected {name}.mass" in p.stderr
        assert "geometry_only = true" in text
        assert "geometry_only = true" in back["no_mass"]
        t = run("trim", out, check=False)
        assert t.returncode == 2 and "geometry_only = true" in t.stderr


def test_a_line_avl_skips_is_a_warning_at_its_line():
    p = run("info", RUNS / "sample.avl")
    assert (f"airplane: warning: {RUNS / 'sample.avl'}:52: line ignored, as AVL ignores it: "
            "expected a keyword") in p.stderr
    assert "found 'END'" in p.stderr


def test_bd_imports_with_its_inertias_as_given_and_flies(tmp_path):
    out = tmp_path / "bd.toml"
    run("import", RUNS / "bd.avl", "-o", out)
    assert "inertia_as_given = true" in out.read_text()
    a = run_json("trim", RUNS / "bd.avl")
    b = run_json("trim", out)
    assert b["alpha_deg"] == pytest.approx(a["alpha_deg"], abs=1e-9)


def test_a_surfaces_own_nspan_is_one_spacing_over_its_span(tmp_path):
    """bd's WING gives Nspan Sspace on its SURFACE line (30 -2.0), its tails per section: the
    import lays the wing's strips over the whole span (spacing_over = "span", as AVL does) and
    the export writes them back on the SURFACE line, which imports as it was."""
    out = tmp_path / "bd.toml"
    run("import", RUNS / "bd.avl", "-o", out)
    assert out.read_text().count('spacing_over = "span"') == 1
    folder = tmp_path / "back"
    folder.mkdir()
    run("export", "avl", out, "-o", folder)
    text = (folder / "bd.avl").read_text()
    wing = text[text.index("SURFACE\nWING"):]
    data = [line for line in wing.splitlines()[2:] if not line.startswith("#")][0]
    assert [float(x) for x in data.split()] == [6, 1.0, 30, -2.0], data
    again = tmp_path / "again.toml"
    run("import", folder / "bd.avl", "-o", again)
    wing = again.read_text().split("[[surface]]")[1]
    assert 'spacing_over = "span"' in wing and "strips = 30\n" in wing, wing[:400]
    assert run_json("info", again)["lattice_strips"] == run_json("info", out)["lattice_strips"]


def test_supras_two_wing_surfaces_are_one_component(tmp_path):
    out = tmp_path / "supra.toml"
    p = run("import", RUNS / "supra.avl", "-o", out)
    assert "are one lattice component, as AVL joins them" in p.stderr
    assert out.read_text().count("component = 1  #") == 2


def test_export_writes_afile_bundles_that_import_back(tmp_path):
    for model in ["cessna150", "cessna150-controls", ROOT / "tests" / "data" / "avl-export" /
                  "winglet-glider.toml"]:
        name = pathlib.Path(str(model)).stem
        folder = tmp_path / name
        folder.mkdir()
        e = run_json("export", "avl", model, "-o", folder)
        text = (folder / f"{name}.avl").read_text()
        assert "AIRFOIL" not in text  # AVL 3.32 misreads inline coordinates
        assert e["airfoils"], name
        for f in e["airfoils"]:
            assert f"AFILE\n{pathlib.Path(f).name}\n" in text
            assert pathlib.Path(f).is_file() and pathlib.Path(f).parent == folder
        a = run_json("info", model)
        b = run_json("info", folder / f"{name}.avl")
        assert b["panel_count"] == a["panel_count"]
        assert b["mass_kg"] == pytest.approx(a["mass_kg"], rel=1e-12)


def test_an_export_that_cannot_be_written_leaves_nothing(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    # A folder where an airfoil file must go: the export fails, and writes none of its files.
    (folder / "cessna150-cambered.dat").mkdir()
    p = run("export", "avl", "cessna150", "-o", folder, check=False)
    assert p.returncode in (1, 2), p.stderr
    assert sorted(x.name for x in folder.iterdir()) == ["cessna150-cambered.dat"]


def test_the_avl_reader_keeps_the_model_formats_limits(tmp_path):
    geometry = tmp_path / "big.avl"
    geometry.write_text((AVL / "rect-tail.avl").read_text())
    text = geometry.read_text().splitlines()
    k = next(i for i, l in enumerate(text) if l.startswith("6  1.0  12  1.0"))
    text[k] = text[k].replace("6  1.0", "100000  1.0", 1)
    geometry.write_text("\n".join(text) + "\n")
    p = run("import", geometry, "-o", tmp_path / "big.toml", check=False)
    assert p.returncode == 2
    assert f"{geometry}:{k + 1}: SURFACE 'Wing': Nchord" in p.stderr
    assert "Nchord: expected a whole number from 1 to 50" in p.stderr
    assert not (tmp_path / "big.toml").exists() and not (tmp_path / "big-airfoils").exists()


# The bundles `airplane export avl` wrote and AVL 3.32 read (tests/data/avl-export/run_avl.sh,
# README.md): each imports back to its model's geometry and masses.
EXPORTS = ROOT / "tests" / "data" / "avl-export"
EXPORTED = {"cessna150": "cessna150", "cessna150-controls": "cessna150-controls",
            "cessna150-elliptic": "cessna150-elliptic",
            "cessna150-triangular": "cessna150-triangular",
            "winglet-glider": EXPORTS / "winglet-glider.toml"}


@pytest.mark.parametrize("name", sorted(EXPORTED))
def test_the_bundles_avl_read_import_to_the_same_geometry(name):
    bundle = EXPORTS / name
    log = (bundle / f"{name}-avl.log").read_text()
    assert "Reading file: " + name + ".avl" in log and "End of file" not in log
    assert (bundle / f"{name}-st.txt").read_text().count("Stability-axis derivatives") == 1
    a = run_json("info", EXPORTED[name])
    b = run_json("info", bundle / f"{name}.avl")
    for key in ["panel_count", "mass_count"]:
        assert b[key] == a[key]
    for key in ["mass_kg", "wing_area_ft2", "span_ft", "htail_area_ft2", "fin_area_ft2"]:
        assert b[key] == pytest.approx(a[key], rel=1e-9), key
    assert b["cg_ft"] == pytest.approx(a["cg_ft"], abs=1e-9)
    assert [s["name"] for s in b["surfaces"]] == [s["name"] for s in a["surfaces"]]


def test_a_body_goes_out_as_a_bfile_and_comes_back(tmp_path):
    # navion's fuselage ([[body]]) as an AVL BODY with its outline in a BFILE beside the .avl;
    # imported back, it is a [[body]] of the same length (docs/model-format.md, "Bodies").
    e = run_json("export", "avl", "navion", "-o", tmp_path)
    text = (tmp_path / "navion.avl").read_text()
    assert "BODY\nfuselage\n" in text and "BFILE\nnavion-fuselage-body.dat\n" in text
    assert str(tmp_path / "navion-fuselage-body.dat") in e["airfoils"]
    out = tmp_path / "back.toml"
    p = run("import", tmp_path / "navion.avl", "-o", out)
    assert "BODY 'fuselage'" in p.stderr and "a [[body]] from navion-fuselage-body.dat" in p.stderr
    back = out.read_text()
    assert back.count("\n[[body]]") == 1
    length = float(back.split("\nlength_m = ")[1].split("\n")[0])
    assert length == pytest.approx(27.4 * 0.3048, rel=1e-9)
