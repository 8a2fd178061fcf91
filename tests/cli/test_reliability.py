"""The cases of the bad-input run (issue 23) and their kin: each a defect that was found, as
the program must now behave. docs/reliability.md lists the classes of bad input these stand for.
"""

import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import threading

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("AIRPLANE_BIN", str(ROOT / "build" / "airplane"))
AVL = ROOT / "tests" / "data" / "avl-models"


def run(*args, cwd=None, timeout=120, **kw):
    return subprocess.run([BIN, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, **kw)


def copy_model(tmp_path, name="cessna150"):
    (tmp_path / "airfoils").mkdir(exist_ok=True)
    shutil.copy(ROOT / "models" / "airfoils" / "cambered-note.csv", tmp_path / "airfoils")
    shutil.copy(ROOT / "models" / f"{name}.toml", tmp_path / f"{name}.toml")
    return tmp_path / f"{name}.toml"


# ---- 1. The airfoil hang: an absurd camber line, with file and line -----------------------

def avl_with_airfoil(tmp_path, ordinates):
    """rect-tail.avl with the wing root's NACA 2412 replaced by AIRFOIL coordinates."""
    text = (AVL / "rect-tail.avl").read_text()
    points = [(1.0, 0.0), (0.5, 0.06), (0.0, 0.0), (0.5, -0.02), (1.0, 0.0)]
    points = [(x, ordinates.get(k, y)) for k, (x, y) in enumerate(points)]
    block = "AIRFOIL\n" + "".join(f"{x} {y}\n" for x, y in points)
    text = text.replace("NACA\n2412\n", block, 1)
    (tmp_path / "w.avl").write_text(text)
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "w.mass")
    return tmp_path / "w.avl", text.split("\n").index("AIRFOIL") + 1


@pytest.mark.parametrize("y", ["-5e8", "5e8", "nan", "1e300"])
@pytest.mark.parametrize("command", ["info", "trim", "draw", "import"])
def test_absurd_airfoil_ordinate_is_bad_input_at_its_line(tmp_path, y, command):
    avl, line = avl_with_airfoil(tmp_path, {1: y})
    args = [command, avl] + (["-o", tmp_path / "out.toml"] if command == "import" else [])
    r = run(*args, timeout=30)  # it used to never return
    assert r.returncode == 2, r.stderr
    assert re.search(rf"w\.avl:{line}: ", r.stderr), r.stderr
    assert "expected" in r.stderr
    assert list(tmp_path.iterdir()) == sorted([tmp_path / "w.avl", tmp_path / "w.mass"]) or \
        not (tmp_path / "out.toml").exists()


@pytest.mark.parametrize("y", ["-5e8", "nan"])
@pytest.mark.parametrize("command", ["info", "trim", "draw", "import"])
def test_absurd_afile_ordinate_is_bad_input_at_its_line(tmp_path, y, command):
    """The same camber line read from an AFILE beside the .avl."""
    text = (AVL / "rect-tail.avl").read_text().replace("NACA\n2412\n", "AFILE\nbad.dat\n", 1)
    (tmp_path / "w.avl").write_text(text)
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "w.mass")
    (tmp_path / "bad.dat").write_text(f"bad\n1.0 0.0\n0.5 {y}\n0.0 0.0\n0.5 -0.02\n1.0 0.0\n")
    line = text.split("\n").index("AFILE") + 1
    args = [command, tmp_path / "w.avl"] + (["-o", tmp_path / "out.toml"]
                                            if command == "import" else [])
    r = run(*args, timeout=30)
    assert r.returncode == 2, r.stderr
    assert re.search(rf"w\.avl:{line}: ", r.stderr), r.stderr
    assert "expected" in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.dat", "w.avl", "w.mass"]


# ---- 2. Every write checked, stdout included ----------------------------------------------

@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("args", [
    ["sweep", "--csv", "--dihedral-deg", "0:2:1"],
    ["info"], ["trim"], ["trim", "--json"], ["draw"], ["rule"], ["modes", "--json"],
    ["simulate", "--duration", "1"], ["atmosphere", "--altitude-ft", "5000"], ["--help"],
])
def test_a_full_stdout_is_a_failure_with_a_message(args):
    with open("/dev/full", "w") as full:
        r = subprocess.run([BIN, *args], stdout=full, stderr=subprocess.PIPE, text=True,
                           timeout=120)
    assert r.returncode == 1, (args, r.stderr)
    assert "internal error" not in r.stderr
    assert re.search(r"(writ|No space left)", r.stderr), r.stderr


def test_an_import_that_cannot_be_written_leaves_nothing(tmp_path):
    """Issue 23 item 4: an import on a full disk left its NAME-airfoils/ folder and polars.
    The model file is a link to /dev/full, so the last write fails after the folder of polars
    was made: the import fails with a message and removes what it made."""
    shutil.copy(AVL / "rect-tail.avl", tmp_path / "r.avl")
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "r.mass")
    out = tmp_path / "out"
    out.mkdir()
    (out / "m.toml").symlink_to("/dev/full")
    r = run("import", tmp_path / "r.avl", "-o", out / "m.toml")
    assert r.returncode == 1, r.stderr
    assert "internal error" not in r.stderr and "failed" in r.stderr, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["m.toml"], list(out.iterdir())


# ---- 3. Trims that are not trims ----------------------------------------------------------

def test_a_glide_that_does_not_balance_is_a_failure_with_its_residual():
    r = run("trim", "--aero", "vortex-lattice", "--dihedral-deg", "89.9", "--json")
    assert r.returncode == 1, r.stdout + r.stderr
    # It said the residual; with the decambering's non-convergence reported (its loads NaN,
    # never a result) the lattice says it finds no flow at the angles scanned.
    assert ("residual" in r.stderr and "tolerance" in r.stderr) or "finds no flow" in r.stderr
    assert "nan" not in r.stderr.replace("Decambering", "")
    assert r.stdout == ""


def test_near_zero_lift_table_glide_is_not_printed_as_a_success(tmp_path):
    """Issue 24 item 4: a near-zero-lift table gave a glide with residual 2.02e-02 at exit 0."""
    rows = ["alpha_deg, cl, cd, cm"]
    for k in range(-360, 361):
        a = k * 0.5
        rows.append(f"{a}, {0.001 * math.sin(math.radians(a)):.6g}, 0.02, 0.0")
    (tmp_path / "parasite.csv").write_text("\n".join(rows) + "\n")
    model = copy_model(tmp_path)
    text = model.read_text().replace('file = "airfoils/cambered-note.csv"',
                                     'file = "parasite.csv"')
    model.write_text(text)
    r = run("trim", model, "--json")
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout == ""
    assert re.search(r"residual|below the 1 m/s|Mach|pitching moment", r.stderr), r.stderr


def test_a_glide_slower_than_the_panels_can_fly_is_a_failure(tmp_path):
    model = copy_model(tmp_path)
    # Gravity of a millionth of a m/s^2: the glide would be at a fraction of a knot.
    model.write_text(model.read_text() + "\n[environment]\ngravity_m_s2 = 1e-6\n")
    r = run("trim", model)
    assert r.returncode == 1, r.stdout
    assert "below the 1 m/s" in r.stderr
    # simulate says the same, and blames no option the user did not give.
    s = run("simulate", model, "--duration", "1", "-o", tmp_path / "f.csv")
    assert s.returncode == 1, s.stderr
    assert "--altitude-ft" not in s.stderr
    assert not (tmp_path / "f.csv").exists()


@pytest.mark.parametrize("edit", ["surface.fin.root_ft[0]=1e40", "surface.fin.root_ft[0]=1e300",
                                  "surface.wing.span_ft=1e200",
                                  "surface.htail.root_ft[0]=3.3e200"])  # a tail 1e200 m aft
@pytest.mark.parametrize("command", ["trim", "modes"])
def test_an_absurd_size_is_refused_by_the_model_format_limits(edit, command):
    """Item 3 (a trim at exit 0 with residual 0 or inf) and item 7 (modes: "the eigenvalue
    solver did not converge", an internal error): the edit is bad input at the item."""
    r = run(command, "--set", edit)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "at most" in r.stderr or "within" in r.stderr, r.stderr


# ---- 5. dopri5's step collapse ------------------------------------------------------------

def test_dopri5_crawl_ends_as_a_collapse(tmp_path):
    """It flew 0.14 s in 100 s, its steps held near 8e-6 s by a derivative that is not smooth:
    the stalled lattice's decambering, not converged, used as if it were. That is now reported
    (its loads NaN): the flight ends at once, saying that the lattice finds no flow there, the
    history up to then kept. The crawl check itself: Integrators.ACollapsedAdaptiveStep*."""
    out = tmp_path / "f.csv"
    r = run("simulate", "--sideslip-deg", "89.9", "--aero", "vortex-lattice", "--integrator",
            "dopri5", "--duration", "2", "-o", out, timeout=300)
    assert r.returncode == 1, r.stderr
    assert "finds no flow" in r.stderr or "step size collapsed" in r.stderr, r.stderr
    assert r.stderr.count("finds no flow") <= 1, r.stderr
    rows = out.read_text().splitlines()
    assert len(rows) >= 2 and float(rows[-1].split(",")[0]) < 2.0
    # The note's flight on dopri5 is not stiff: it completes.
    ok = run("simulate", "--integrator", "dopri5", "--duration", "20", "-o", tmp_path / "g.csv")
    assert ok.returncode == 0, ok.stderr


# ---- 6. No NaN in a kept history ----------------------------------------------------------

def test_a_flight_stopped_at_mach_one_keeps_only_finite_rows(tmp_path):
    out = tmp_path / "m.csv"
    r = run("simulate", "--dt", "1", "-o", out)
    assert r.returncode == 1
    assert "Mach" in r.stderr or "atmosphere" in r.stderr, r.stderr
    text = out.read_text()
    assert "nan" not in text.lower() and "inf" not in text.lower()


# ---- 7. Degenerate models say which item and why ------------------------------------------

def test_a_singular_lattice_is_bad_input_naming_the_surface():
    r = run("trim", "--aero", "vortex-lattice", "--set", "surface.wing.span_ft=1e-3")
    assert r.returncode in (1, 2), r.stderr
    assert "internal error" not in r.stderr
    if r.returncode == 2:
        # The surface by its name, at its place in the model file.
        assert "singular" in r.stderr and "surface 'wing'" in r.stderr, r.stderr
        assert "cessna150.toml:" in r.stderr, r.stderr


# ---- 9. Smaller ---------------------------------------------------------------------------

def test_cr_only_line_ends_read_as_line_ends(tmp_path):
    model = copy_model(tmp_path)
    table = tmp_path / "airfoils" / "cambered-note.csv"
    table.write_bytes(table.read_bytes().replace(b"\r\n", b"\n").replace(b"\n", b"\r"))
    model.write_bytes(model.read_bytes().replace(b"\n", b"\r"))
    r = run("trim", model, "--json")
    assert r.returncode == 0, r.stderr
    assert abs(json.loads(r.stdout)["alpha_deg"] - -1.89579666765) < 1e-9
    # An AVL file too.
    avl = tmp_path / "r.avl"
    avl.write_bytes((AVL / "rect-tail.avl").read_bytes().replace(b"\n", b"\r"))
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "r.mass")
    a = run("info", avl)
    assert a.returncode == 0, a.stderr


def test_a_cr_only_error_names_the_right_line(tmp_path):
    model = copy_model(tmp_path)
    lines = model.read_text().split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("mass_lb"))
    lines[k] = "mass_lb = oops"
    model.write_bytes("\r".join(lines).encode())
    r = run("info", model)
    assert r.returncode == 2
    assert f"cessna150.toml:{k + 1}:" in r.stderr, r.stderr


def test_a_huge_bad_token_is_shortened_in_the_message(tmp_path):
    model = copy_model(tmp_path)
    token = "x" * 1_000_000  # an unknown key, which the message names
    model.write_text(model.read_text().replace("mass_lb = ", f"{token} = 1\nmass_lb = ", 1))
    r = run("info", model)
    assert r.returncode == 2
    assert len(r.stderr) < 2000, len(r.stderr)
    assert "bytes left out" in r.stderr
    c = run("trim", "--cas-kt", "y" * 100000)
    assert c.returncode == 2 and len(c.stderr) < 2000


def test_a_fifo_without_a_writer_does_not_block(tmp_path):
    fifo = tmp_path / "m.toml"
    os.mkfifo(fifo)
    r = run("info", fifo, timeout=10)
    assert r.returncode == 2
    assert "FIFO" in r.stderr


def test_a_fifo_with_a_writer_is_read(tmp_path):
    fifo = tmp_path / "inputs.toml"
    os.mkfifo(fifo)
    text = (ROOT / "examples" / "elevator-doublet.toml").read_text()

    def write():
        with open(fifo, "w") as f:
            f.write(text)

    t = threading.Thread(target=write)
    t.start()
    r = run("simulate", "cessna150-controls", "--inputs", fifo, "--duration", "2", "-o",
            tmp_path / "f.csv", timeout=60)
    t.join(timeout=10)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("command", [
    ["draw", "{m}", "-o", "{m}"],
    ["simulate", "{m}", "--duration", "1", "-o", "{m}"],
    ["view", "{m}", "-o", "{m}"],
    ["sweep", "{m}", "--dihedral-deg", "0:1:1", "-o", "{m}"],
    ["simulate", "cessna150-controls", "--inputs", "{i}", "--duration", "1", "-o", "{i}"],
])
def test_output_onto_the_commands_own_input_is_refused(tmp_path, command):
    model = copy_model(tmp_path)
    inputs = tmp_path / "in.toml"
    shutil.copy(ROOT / "examples" / "elevator-doublet.toml", inputs)
    before = model.read_bytes(), inputs.read_bytes()
    args = [a.replace("{m}", str(model)).replace("{i}", str(inputs)) for a in command]
    r = run(*args)
    assert r.returncode == 2, r.stderr
    assert "its own input" in r.stderr
    assert (model.read_bytes(), inputs.read_bytes()) == before


def test_import_onto_its_own_input_is_refused(tmp_path):
    shutil.copy(AVL / "rect-tail.avl", tmp_path / "r.avl")
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "r.mass")
    r = run("import", tmp_path / "r.avl", "-o", tmp_path / "r.mass")
    assert r.returncode == 2 and "its own input" in r.stderr


# ---- The flight history reader (view --run) -----------------------------------------------

@pytest.mark.parametrize("name,message", [
    ("nan-value.csv", ":3: column cas_kt: expected a finite number, found 'nan'"),
    ("time-not-increasing.csv", ":3: column t_s: expected a time after 0.1 s, found 0"),
    ("missing-column.csv", ":1: expected the header of `airplane simulate` with the column "
                           "cas_kt"),
    ("short-row.csv", ":3: expected 17 fields as in the header, found 8"),
    ("no-rows.csv", ":1: expected at least one row after the header, found none"),
])
def test_a_bad_flight_history_is_bad_input_at_its_line(tmp_path, name, message):
    path = ROOT / "tests" / "data" / "bad" / "flight" / name
    r = run("view", "--run", path, "-o", tmp_path / "v.html")
    assert r.returncode == 2, r.stderr
    assert f"{path}{message}" in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []


def test_an_avl_line_of_nothing_but_commas_is_blank(tmp_path):
    """Found by the blind fuzzing run (tests/data/fuzz/avl_file/crash-comma-line.avl): a line
    of only separators crashed the AVL reader (the first word of a line without words)."""
    text = (AVL / "rect-tail.avl").read_text().replace("SURFACE\nWing", ",\nSURFACE\n, ,\nWing", 1)
    (tmp_path / "c.avl").write_text(text + "\n,\n")
    shutil.copy(AVL / "rect-tail.mass", tmp_path / "c.mass")
    r = run("info", tmp_path / "c.avl")
    assert r.returncode == 0, r.stderr
    bad = run("info", ROOT / "tests" / "data" / "fuzz" / "avl_file" / "crash-comma-line.avl")
    assert bad.returncode == 2 and "YDUPLICATE" in bad.stderr, bad.stderr
