"""What an aircraft designer meets (issue 24): the vortex lattice by default and every output
naming its aerodynamics, every command at a flight condition, and the smaller defects, each
case a test, on the two example airplanes (examples/high-wing-single.toml,
examples/two-seat-sailplane.toml).

AIRPLANE_BIN names the program (CTest sets it); without it, build/airplane is used.
"""

import json
import math
import os
import pathlib
import re
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("AIRPLANE_BIN", str(ROOT / "build" / "airplane"))
SINGLE = ROOT / "examples" / "high-wing-single.toml"
SAILPLANE = ROOT / "examples" / "two-seat-sailplane.toml"

# A model that names no aerodynamics: one wing, a tail and a fin of sections.
PLAIN = """
[[airfoil]]
name = "naca0012"
naca = "0012"

[[mass]]
name = "nose"
mass_kg = 120.0
position_m = [0.8, 0.0, 0.1]

[[mass]]
name = "left"
mass_kg = 60.0
position_m = [-0.3, -2.0, 0.0]

[[mass]]
name = "right"
mass_kg = 60.0
position_m = [-0.3, 2.0, 0.0]

[[mass]]
name = "tail"
mass_kg = 20.0
position_m = [-4.0, 0.0, -0.3]

[[surface]]
name = "wing"
role = "wing"
airfoil = "naca0012"
strips = 8
[[surface.section]]
leading_edge_m = [0.0, 0.0, 0.0]
chord_m = 1.0
incidence_deg = 4.0
[[surface.section]]
leading_edge_m = [0.0, 5.0, -0.2]
chord_m = 1.0
incidence_deg = 4.0

[[surface]]
name = "htail"
role = "htail"
airfoil = "naca0012"
strips = 3
[[surface.section]]
leading_edge_m = [-4.0, 0.0, 0.0]
chord_m = 0.6
[[surface.section]]
leading_edge_m = [-4.0, 1.2, 0.0]
chord_m = 0.6

[[surface]]
name = "fin"
role = "fin"
airfoil = "naca0012"
mirror = false
strips = 3
[[surface.section]]
leading_edge_m = [-4.0, 0.0, 0.0]
chord_m = 0.8
[[surface.section]]
leading_edge_m = [-4.2, 0.0, -1.0]
chord_m = 0.6
"""


def run(*args, check=True):
    p = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"{args} exited {p.returncode}: {p.stderr}")
    return p


def run_json(*args):
    return json.loads(run(*args, "--json").stdout)


@pytest.fixture
def plain(tmp_path):
    path = tmp_path / "plain.toml"
    path.write_text(PLAIN)
    return path


# ---- 1. The right physics by default, and every output names it ----


def test_a_model_that_names_no_aerodynamics_flies_the_lattice(plain):
    info = run_json("info", plain)
    assert info["aerodynamics"] == "vortex-lattice"
    assert info["lattice_strips"] > 0 and info["lattice_horseshoes"] >= info["lattice_strips"]
    # --aero still overrides it, and the bundled models name strip theory in their files.
    assert run_json("info", plain, "--aero", "strip")["aerodynamics"] == "strip"
    for model in ["cessna150", "cessna150-controls", "cessna150-elliptic",
                  "cessna150-triangular"]:
        assert 'aerodynamics = "strip"' in (ROOT / "models" / f"{model}.toml").read_text()
        assert run_json("info", model)["aerodynamics"] == "strip"


def test_the_lattice_gives_other_numbers_than_strip_theory(plain):
    lattice = run_json("trim", plain)
    strip = run_json("trim", plain, "--aero", "strip")
    assert lattice["aerodynamics"] == "vortex-lattice" and strip["aerodynamics"] == "strip"
    assert lattice["alpha_deg"] != pytest.approx(strip["alpha_deg"], abs=0.05)


@pytest.mark.parametrize("sub, args", [
    ("trim", []), ("modes", []), ("rule", []), ("info", []),
    ("sweep", ["--dihedral-deg", "2:4:2"]), ("envelope", ["--cas-kt", "90"]),
    ("converge", ["--duration", "2"]),
])
def test_every_command_names_its_aerodynamics(sub, args):
    j = run_json(sub, SINGLE, *args)
    assert j["aerodynamics"] == "vortex-lattice"
    text = run(sub, SINGLE, *args).stdout
    assert re.search(r"vortex lattice, \d+ horseshoes on \d+ strips", text), text


def test_csv_headers_and_the_page_name_the_aerodynamics(tmp_path):
    csv = run("simulate", SINGLE, "--duration", "0.1").stdout.splitlines()
    assert csv[0].startswith("# airplane simulate high-wing-single: vortex lattice")
    assert csv[1].startswith("# start: ")
    assert csv[2].startswith("t_s,")
    sweep = run("sweep", "cessna150", "--dihedral-deg", "0:1:1", "--csv").stdout.splitlines()
    assert sweep[0].startswith("# ") and "strip theory, 12 panels" in sweep[0]
    assert sweep[1].startswith("dihedral_deg,")
    page = run_json("view", SINGLE, "-o", tmp_path / "v.html")
    assert page["aerodynamics"] == "vortex-lattice"
    assert "vortex lattice" in (tmp_path / "v.html").read_text()


# ---- 3. Every command at any flight condition ----


def test_sweep_at_a_flight_condition_differs_from_the_glide():
    level = run_json("sweep", SINGLE, "--dihedral-deg", "0:4:4", "--cas-kt", "90", "--level")
    glide = run_json("sweep", SINGLE, "--dihedral-deg", "0:4:4")
    assert "level flight at 90 kt CAS" in level["flight_condition"]
    assert all(c["ok"] for c in level["cases"])
    assert [c["trim"]["cas_kt"] for c in level["cases"]] == pytest.approx([90.0, 90.0])
    assert level["cases"][0]["trim"]["gamma_deg"] == pytest.approx(0.0, abs=1e-6)
    assert level["neutral_dihedral_deg"] != pytest.approx(glide["neutral_dihedral_deg"], abs=0.1)


def test_rule_and_planforms_take_the_flight_condition():
    glide = run_json("rule", SINGLE)
    slow = run_json("rule", SINGLE, "--cas-kt", "65", "--level")
    assert slow["model_inputs"]["alpha_w_deg"] > glide["model_inputs"]["alpha_w_deg"]
    p = run_json("planforms", SINGLE, SAILPLANE, "--cas-kt", "60")
    assert "60 kt" in p["flight_condition"] and len(p["planforms"]) == 2


def test_view_of_a_run_animates_the_modes_about_its_own_trim(tmp_path):
    history = tmp_path / "level.csv"
    run("simulate", SINGLE, "--cas-kt", "90", "--level", "--duration", "2", "-o", history)
    page = run_json("view", SINGLE, "--run", history, "-o", tmp_path / "v.html")
    assert "level flight at 90 kt CAS" in page["modes_about"]
    # Without a run, the glide.
    assert "glide" in run_json("view", SINGLE, "-o", tmp_path / "w.html")["modes_about"]


def test_converge_chooses_its_steps_from_the_fastest_mode():
    note = run_json("converge", "--duration", "1")
    rk4 = [r["dt_s"] for r in note["rows"] if r["integrator"] == "rk4"]
    assert rk4 == [0.16, 0.08, 0.04, 0.02, 0.001]  # the note's airframe keeps the note's steps
    single = run_json("converge", SINGLE, "--duration", "1")
    fastest = max(abs(complex(m["real_per_s"], m["imag_rad_s"]))
                  for m in run_json("modes", SINGLE)["modes"])
    largest = max(r["dt_s"] for r in single["rows"] if r["integrator"] == "rk4")
    assert fastest * largest <= 2.5
    assert not any(r.get("diverged") for r in single["rows"])


# ---- 7. The smaller defects ----


def test_simulate_json_without_output_prints_json_only():
    p = run("simulate", "--duration", "1", "--json")
    j = json.loads(p.stdout)  # the whole of stdout is one JSON object
    assert j["rows"] == 101 and j["output"] is None


def test_section_numbers_in_messages_are_the_set_keys_numbers(tmp_path):
    bad = SINGLE.read_text().replace('''[[surface.section.control]]
name = "aileron"
hinge_xc = 0.75
mirror_sign = -1.0
min_deg = -15.0
max_deg = 15.0

[[surface.section]]
leading_edge_ft = [-3.833''', '''[[surface.section]]
leading_edge_ft = [-3.833''', 1)
    path = tmp_path / "bad.toml"
    path.write_text(bad)
    p = run("info", path, check=False)
    assert p.returncode == 2
    # The aileron now starts on the tip section, index 2 as --set counts: surface.wing.section.2.
    assert "surface 'wing' section 2: control 'aileron'" in p.stderr
    assert run("info", SINGLE, "--set", "surface.wing.section.2.chord_ft=3.5").returncode == 0


def test_a_flap_trim_past_the_flapped_sections_stall_says_so():
    # 20 and 30 deg of flap at 55 kt: no steady flight to report. At 20 deg a balance exists
    # (alpha 15.7 deg, elevator -26.8 deg) with flapped strips past their table's peak, one of
    # several the stalled strips allow: the sanitized build's Newton path found it, the
    # release build's did not. The trim refuses it in every build, saying why.
    for flap in ["20", "30"]:
        p = run("trim", SINGLE, "--cas-kt", "55", "--level", "--control", f"flap={flap}",
                check=False)
        assert p.returncode == 1, flap
        # Past the stall: the flapped strips' check, the lattice's or the trim's own lift-curve
        # check says so (which fires first depends on the lattice), never "not symmetric".
        assert "stall" in p.stderr and "not symmetric" not in p.stderr, (flap, p.stderr)
    # Less flap trims, level and symmetric. (At 60 kt the lattice with camber in the normals
    # trims the clean wing at alpha 12 deg: 10 deg of flap, tau delta = 6.6 deg, puts the
    # flapped strips past the table's peak, and the check above says so; 5 deg trims.)
    t = run_json("trim", SINGLE, "--cas-kt", "60", "--level", "--control", "flap=5")
    assert t["residual"] < 1e-9 and t["controls_deg"]["aileron"] == pytest.approx(0.0, abs=1e-9)


def test_modes_b_matrix_has_no_round_off_noise():
    j = run_json("modes", "cessna150-controls")
    B = j["input_matrix"]
    col = {s["name"]: k for k, s in enumerate(j["inputs"])}
    row = {s["name"]: i for i, s in enumerate(j["states"])}
    # Symmetric flight: the elevator moves nothing lateral, the aileron and rudder nothing
    # longitudinal, exactly.
    for s in ["v_m_s", "p_rad_s", "r_rad_s"]:
        assert B[row[s]][col["elevator"]] == 0.0
    for s in ["u_m_s", "w_m_s", "q_rad_s"]:
        assert B[row[s]][col["aileron"]] == 0.0 and B[row[s]][col["rudder"]] == 0.0
    assert B[row["q_rad_s"]][col["elevator"]] < -1.0  # and the real ones stay
    assert "e-10" not in run("modes", "cessna150-controls").stdout


def test_export_avl_writes_no_17_digit_numbers(tmp_path):
    run("export", "avl", SINGLE, "-o", tmp_path)
    out = tmp_path / "high-wing-single.avl"
    digits = [len(re.sub(r"[^0-9]", "", n.split("e")[0].lstrip("-0.")))
              for n in re.findall(r"-?\d+\.\d+(?:e[-+]?\d+)?", out.read_text())]
    assert digits and max(digits) <= 12
    assert "0.30479999999999996" not in out.read_text()


def test_info_says_per_panel_only_for_an_opposed_pair_fin():
    single = [l for l in run("info", SINGLE).stdout.splitlines() if "S_v" in l]
    note = [l for l in run("info").stdout.splitlines() if "S_v" in l]
    assert "per panel" not in single[0]
    assert "per panel of the opposed pair" in note[0]


def test_the_docs_no_longer_say_control_aerodynamics_are_to_come():
    assert "still to come" not in (ROOT / "README.md").read_text()
    assert "come with the controls issue" not in (ROOT / "docs" / "avl.md").read_text()


# ---- 6. Gliders: the sink rate and the speed polar ----


def test_envelope_gives_the_speed_polar_with_best_glide_and_minimum_sink():
    e = run_json("envelope", SAILPLANE, "--cas-kt", "40:80:5")
    trimmed = [c for c in e["cases"] if c["trimmed"]]
    assert len(trimmed) >= 6
    best = max(trimmed, key=lambda c: c["lift_to_drag"])
    least = min(trimmed, key=lambda c: c["sink_rate_ft_min"])
    assert e["best_glide_cas_kt"] == best["cas_kt"] and e["min_sink_cas_kt"] == least["cas_kt"]
    assert e["min_sink_cas_kt"] <= e["best_glide_cas_kt"]  # a polar's minimum sink is slower
    assert all(c["sink_rate_ft_min"] > 0 for c in trimmed)
    text = run("envelope", SAILPLANE, "--cas-kt", "40:80:5").stdout
    assert "best glide" in text and "minimum sink" in text


def test_trim_gives_the_sink_rate():
    t = run_json("trim", SAILPLANE)
    v_ft_min = t["tas_kt"] * 6076.12 / 60.0
    assert t["sink_rate_ft_min"] == pytest.approx(-v_ft_min * math.sin(math.radians(t["gamma_deg"])),
                                                  rel=1e-6)
    assert "sink rate" in run("trim", SAILPLANE).stdout


# ---- 2. paper --model for any model ----


@pytest.mark.parametrize("model, envelope", [(SINGLE, True),
                                             (ROOT / "examples" / "sailplane.avl", False)])
def test_paper_of_another_model_writes_a_page(tmp_path, model, envelope):
    out = tmp_path / "paper"
    summary = run_json("paper", "--model", model, "--out", out)
    page = (out / "index.html").read_text()
    assert summary["files"] and (out / "fig4-yaw-rate-family.svg").is_file()
    # Sections that compare the note's own airframe are left out with one line each.
    # Without an envelope model the design chart (it flies the envelope's model) is left out too.
    assert page.count("Left out: ") == (2 if envelope else 4)
    assert (out / "fig-envelope-gamma0-speed.svg").is_file() == envelope
    # The step-size study ran with steps from the model's own fastest mode, none diverging.
    table = json.loads((out / "table-a1-full.json").read_text())
    assert not any(r.get("diverged") for r in table["rows"])
    # What the page says of how the note's model was made is not said of this one.
    assert "the one the note's own trim figures imply" not in page
    assert "its masses sit where a Cessna 150 carries them" not in page
    assert "This model is not the note's airframe" in page
