"""airplane trim with a target (--cas-kt, --alpha-deg, --cl; --turn-bank-deg, --turn-rate-deg-s):
the general trim of docs/equations.md, "General trim", end to end."""

import math

import pytest

from test_cli import MODELS, run, run_json

CONTROLS = str(MODELS / "cessna150-controls.toml")
SAILPLANE = str(MODELS.parent / "examples" / "sailplane.avl")


def test_without_a_target_trim_is_the_notes_glide():
    t = run_json("trim")
    assert t["alpha_deg"] == pytest.approx(-1.89579666765, abs=1e-10)
    assert "controls_deg" not in t


@pytest.mark.parametrize("aero", ["strip", "vortex-lattice"])
def test_glides_at_three_speeds(aero):
    elevators = []
    for kt in (60, 83, 110):
        t = run_json("trim", CONTROLS, "--cas-kt", kt, "--aero", aero)
        # Today's keys keep their meaning beside the new ones.
        for key in ("alpha_deg", "gamma_deg", "theta_deg", "cas_kt", "cl", "cd", "residual",
                    "controls_deg", "control_limits_deg", "load_factor", "bank_deg",
                    "residuals", "within_limits"):
            assert key in t, key
        assert t["throttle"] == 0  # a glide: power off
        assert t["cas_kt"] == pytest.approx(kt, rel=1e-10)
        assert t["residual"] < 1e-10
        assert max(abs(r) for r in t["residuals"].values()) < 1e-10
        assert t["within_limits"] is True
        assert t["gamma_deg"] < 0
        assert t["control_limits_deg"]["elevator"] == {"min": -25, "max": 15, "within": True}
        elevators.append(t["controls_deg"]["elevator"])
    # Trailing edge up (negative) as the speed falls.
    assert elevators[0] < elevators[1] < elevators[2]


def test_turn_at_30_deg_of_bank():
    t = run_json("trim", CONTROLS, "--cas-kt", 83, "--turn-bank-deg", 30)
    assert t["bank_deg"] == pytest.approx(30.0, abs=1e-12)
    assert t["sideslip_deg"] == 0
    assert abs(t["controls_deg"]["aileron"]) < 1 and abs(t["controls_deg"]["rudder"]) < 2
    mu, gamma = math.radians(30), math.radians(t["gamma_deg"])
    assert t["load_factor"] == pytest.approx(
        math.cos(gamma) / math.cos(mu) + t["side_force_per_weight"] * math.tan(mu), rel=1e-9)
    assert t["turn_rate_deg_s"] > 0
    text = run("trim", CONTROLS, "--cas-kt", 83, "--turn-bank-deg", 30).stdout
    assert "coordinated turn" in text and "aileron" in text and "travel -16 ... 16 deg" in text


def test_no_trim_says_why():
    p = run("trim", CONTROLS, "--cas-kt", 35, check=False)
    assert p.returncode == 1 and "stall" in p.stderr, p.stderr
    p = run("trim", CONTROLS, "--cas-kt", 50, "--set", "mass.engine.mass_lb=500", check=False)
    assert p.returncode == 1 and "elevator would need" in p.stderr, p.stderr
    t = run_json("trim", CONTROLS, "--cas-kt", 50, "--set", "mass.engine.mass_lb=500",
                 "--ignore-limits")
    assert t["within_limits"] is False and t["controls_deg"]["elevator"] < -25
    assert t["control_limits_deg"]["elevator"]["within"] is False


@pytest.mark.parametrize("args,message", [
    (["--cas-kt", 80, "--cl", 0.5], "--cas-kt excludes --cl"),
    (["--alpha-deg", 2, "--cl", 0.5], "--alpha-deg excludes --cl"),
    (["--cas-kt", -80], "--cas-kt: expected a finite number > 0 kt, found -80"),
    (["--cl", 0], "--cl: expected a finite number > 0, found 0"),
    (["--turn-bank-deg", 30], "--turn-bank-deg: expected it with the trim's speed"),
    (["--cas-kt", 80, "--turn-bank-deg", 30, "--turn-rate-deg-s", 5],
     "--turn-bank-deg excludes --turn-rate-deg-s"),
    (["--cas-kt", 80, "--turn-bank-deg", 95], "--turn-bank-deg: expected a number from -89"),
])
def test_bad_trim_options(args, message):
    p = run("trim", CONTROLS, *args, check=False)
    assert p.returncode == 2 and message in p.stderr, p.stderr


def test_level_flight():
    levels = [run_json("trim", CONTROLS, "--cas-kt", kt, "--level") for kt in (60, 83, 110)]
    for t in levels:
        assert t["gamma_deg"] == 0 and 0 < t["throttle"] < 1 and t["residual"] < 1e-10
    assert [t["throttle"] for t in levels] == sorted(t["throttle"] for t in levels)
    p = run("trim", CONTROLS, "--cas-kt", 200, "--level", check=False)
    assert p.returncode == 1 and "not enough power" in p.stderr, p.stderr
    # The sailplane has an elevator and no engine.
    p = run("trim", SAILPLANE, "--cas-kt", 45, "--level", check=False)
    assert p.returncode == 2 and "has no propulsion: level flight needs thrust" in p.stderr


def test_an_imported_avl_model_trims_with_its_elevator():
    t = run_json("trim", SAILPLANE, "--cl", 0.6, "--turn-bank-deg", 20)
    assert t["cl"] == pytest.approx(0.6, rel=1e-9)
    assert set(t["controls_deg"]) >= {"elevator", "aileron", "rudder"}
    assert t["residual"] < 1e-10


def test_a_model_without_an_elevator_says_so():
    p = run("trim", "--cas-kt", 80, check=False)
    assert p.returncode == 2
    assert "expected the control elevator" in p.stderr and "found the controls: none" in p.stderr
