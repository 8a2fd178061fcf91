"""The bundled real airplanes (issue 22 item 4): each loads, trims at its published flight
condition with both aerodynamics models, and has the published sign of C_l_beta (< 0, stable
in roll due to sideslip) and C_n_beta (> 0, weathercock stable). The values beside the
published ones are in docs/validation.md. With their fuselages ([[body]], issue 22 item 5),
the body's share of C_l_beta has DATCOM's sign (the low wing's less stable, the high wing's
more), and the high-wing Cessna 182's spiral is stable, on the published side."""

import pytest

from pathlib import Path

from test_cli import MODELS, run, run_json

# name, published weight lb, published flight condition: CAS kt, altitude ft
# (Navion: Nelson App. B, sea level, 176 ft/s; Cessna 182: Roskam App. B, 5000 ft,
# 220.1 ft/s TAS = 121.15 kt CAS in the standard atmosphere).
AIRPLANES = [("navion", 2750.0, 104.3, 0.0), ("cessna182", 2650.0, 121.15, 5000.0)]


@pytest.mark.parametrize("aero", ["strip", "vortex-lattice"])
@pytest.mark.parametrize("name,weight_lb,cas_kt,altitude_ft", AIRPLANES)
def test_real_airplane_trims_with_published_lateral_signs(name, weight_lb, cas_kt, altitude_ft,
                                                         aero):
    model = MODELS / f"{name}.toml"
    info = run_json("info", model)
    assert info["weight_lb"] == pytest.approx(weight_lb)
    d = run_json("modes", model, "--aero", aero, "--cas-kt", cas_kt, "--altitude-ft",
                 altitude_ft)
    assert d["trim"]["cas_kt"] == pytest.approx(cas_kt, rel=1e-6)
    assert d["trim"]["residual"] < 1e-9
    states = [s["name"] for s in d["states"]]
    a = d["matrix"]
    v, p, r = states.index("v_m_s"), states.index("p_rad_s"), states.index("r_rad_s")
    # Ixz = 0 in both models and the trim has no rates: p_dot/v = L_v / Ixx, r_dot/v = N_v /
    # Izz, and the trim's angle of attack (a few degrees) cannot turn their signs.
    assert abs(d["trim"]["alpha_deg"]) < 5.0
    assert a[p][v] < 0.0  # C_l_beta < 0
    assert a[r][v] > 0.0  # C_n_beta > 0


def without_bodies(name, folder):
    """A copy of bundled model `name` with its [[body]] items (its last ones) cut off."""
    text = (MODELS / f"{name}.toml").read_text()
    path = Path(folder) / f"{name}.toml"
    path.write_text(text[:text.index("\n[[body]]")])
    return path


def stability(model, aero, cas_kt, altitude_ft):
    d = run_json("derivatives", model, "--aero", aero, "--cas-kt", cas_kt, "--altitude-ft",
                 altitude_ft)
    return d["stability_axes"]["derivatives"]


@pytest.mark.parametrize("aero", ["strip", "vortex-lattice"])
@pytest.mark.parametrize("name,weight_lb,cas_kt,altitude_ft", AIRPLANES)
def test_the_fuselage_shares_of_the_lateral_derivatives(name, weight_lb, cas_kt, altitude_ft,
                                                       aero, tmp_path):
    with_body = stability(MODELS / f"{name}.toml", aero, cas_kt, altitude_ft)
    bare = stability(without_bodies(name, tmp_path), aero, cas_kt, altitude_ft)
    d_clb = with_body["Cl"]["beta"] - bare["Cl"]["beta"]
    # DATCOM 5.1.2.1: a low wing (the Navion) destabilising, a high wing (the 182) stabilising.
    # Strip theory's share (DATCOM's term and the body's own loads) is +0.053 and -0.037; the
    # lattice's (its own coupling instead of DATCOM's term) +0.029 and -0.0197, where AVL's body
    # gives +0.020 and -0.014 on the same geometry: at least 0.01 the right way.
    least = 0.02 if aero == "strip" else 0.01
    assert (d_clb > least) if name == "navion" else (d_clb < -least)
    # The fuselage's Munk moment in yaw is destabilising.
    assert with_body["Cn"]["beta"] < bare["Cn"]["beta"] - 0.02
    # With strip theory its friction adds side force. In the lattice the body's cross-flow also
    # moves the surfaces' side force (docs/equations.md, "Bodies in the lattice"), by more and
    # the other way: C_Y_beta -0.1953 -> -0.1858 (Navion; AVL's body -0.2020 -> -0.1948, the
    # same way), -0.2157 -> -0.2073 (182; AVL's -0.2236 -> -0.2631), docs/validation.md.
    if aero == "strip":
        assert with_body["CY"]["beta"] < bare["CY"]["beta"]
    else:
        assert abs(with_body["CY"]["beta"] - bare["CY"]["beta"]) < 0.02


def test_the_high_wing_spiral_is_stable_with_its_fuselage(tmp_path):
    spiral = {}
    for label, model in [("body", MODELS / "cessna182.toml"),
                         ("bare", without_bodies("cessna182", tmp_path))]:
        d = run_json("modes", model, "--aero", "vortex-lattice", "--cas-kt", 121.15,
                     "--altitude-ft", 5000.0)
        spiral[label] = next(m for m in d["modes"] if m["name"] == "spiral")["real_per_s"]
    # Without the fuselage the lattice's spiral diverges (docs/validation.md); with it, it
    # converges, as Roskam's derivative set's does (-0.0178 /s).
    assert spiral["bare"] > 0.0
    assert spiral["body"] < 0.0



def test_set_reaches_a_body_and_the_model_drag_area():
    """--set body.NAME.length_ft stretches the body along its axis (every station with it),
    body.NAME.nose_ft[K] moves it, model.profile_drag_area_ft2 adds a drag area at the CG;
    a body that does not exist and a length out of range are bad input (exit 2)."""
    model = MODELS / "navion.toml"
    args = ("trim", model, "--cas-kt", 100, "--level")
    trim = run_json(*args)
    # A longer body has more wetted area: more friction drag, a lower L/D.
    longer = run_json(*args, "--set", "body.fuselage.length_ft=34")
    assert longer["lift_to_drag"] < trim["lift_to_drag"]
    info = run_json("info", model)["bodies"]
    assert [b["name"] for b in info] == ["fuselage"]
    assert info[0]["length_ft"] == pytest.approx(27.4)
    stretched = run_json("info", model, "--set", "body.fuselage.length_ft=34")["bodies"][0]
    assert stretched["length_ft"] == pytest.approx(34.0)
    # Stretched along its axis, its sections kept: the volume grows with the length.
    assert stretched["volume_ft3"] == pytest.approx(info[0]["volume_ft3"] * 34 / 27.4, rel=1e-9)
    # The body 2 ft further forward: its nose is there, and its destabilising pitching moment
    # takes more elevator.
    moved = run_json("info", model, "--set", "body.fuselage.nose_ft[0]=2")["bodies"][0]
    assert moved["nose_ft"][0] == pytest.approx(info[0]["nose_ft"][0] + 2.0)
    forward = run_json(*args, "--set", "body.fuselage.nose_ft[0]=2")
    assert forward["controls_deg"]["elevator"] != trim["controls_deg"]["elevator"]
    dragged = run_json(*args, "--set", "model.profile_drag_area_ft2=2")
    assert dragged["lift_to_drag"] < 0.8 * trim["lift_to_drag"]
    bad = run("trim", model, "--set", "body.nobody.length_ft=30", check=False)
    assert bad.returncode == 2 and "nobody" in bad.stderr, bad.stderr
    bad = run("trim", model, "--set", "body.fuselage.length_ft=-1", check=False)
    assert bad.returncode == 2 and "length" in bad.stderr, bad.stderr
