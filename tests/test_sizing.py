"""The duty cycle and the sizing report, against THK's worked chain.

Source: THK General Catalog, Ball Screw, selection example "High-speed Transfer Equipment"
(horizontal), model WTF2040-2.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from leadscrew import InputError
from leadscrew.backlash import flank_held
from leadscrew.drive import Motor, drive_torques
from leadscrew.life import equivalent_load, life_revolutions
from leadscrew.motion import Axis, MoveProfile, phases
from leadscrew.sizing import Installation, Requirements, Screw, size_axis
from leadscrew.thrust import drive_torque
from leadscrew.units import g, kg_cm2, mm, rpm

from conftest import examples


@pytest.fixture
def thk():
    """THK high-speed transfer equipment: inputs as published in THK's example."""
    axis = Axis(80, friction=0.003, guide_resistance=15)
    profile = MoveProfile(1000 * mm, 1.0, ramp_time=0.15, dwell=2.6)
    screw = Screw("ball", "WTF2040-2", 20 * mm, 17.5 * mm, 40 * mm, 1200 * mm,
                  ball_center_diameter=20.75 * mm, dynamic_rating=5400, static_rating=13600,
                  efficiency=0.9, inertia=1.23e-3 * kg_cm2 * 1200, material="steel-thk")
    inst = Installation(1100 * mm, 1100 * mm, "fixed-fixed", "fixed-supported",
                        convention="thk", form="euler")
    motor = Motor(1e-3, max_speed=3000 * rpm, counts_per_rev=2000)
    req = Requirements(load_factor=1.5, resolution=0.02 * mm, torque_model="catalogue")
    return axis, profile, screw, inst, motor, req


def test_thk_chain_end_to_end(thk):
    axis, profile, screw, inst, motor, req = thk
    r = size_axis(axis, profile, screw, inst, motor, req, name="THK transfer")
    q = {k: v[0] for k, v in r.quantities.items()}
    # axial loads per phase: 550 / 17 / -516 N out, mirrored back (published to the newton)
    F = r.phase_table.forces
    assert F[:3] == pytest.approx([550, 17, -516], abs=1.0)
    assert F[4:7] == pytest.approx([-550, -17, 516], abs=1.0)
    assert q["buckling_load"] == pytest.approx(15_500, rel=0.005)      # THK eta2 = 20 rounding
    assert q["allowable_speed"] / rpm == pytest.approx(2180, rel=0.005)
    assert q["dn_speed"] / rpm == pytest.approx(3370, rel=0.002)
    assert q["equivalent_load"] == pytest.approx(225, abs=0.5)
    assert q["life_revolutions"] == pytest.approx(4.1e9, rel=0.01)
    assert q["load_inertia"] - motor.coupling_inertia == pytest.approx(3.39e-3, abs=0.005e-3)
    assert r.drive.acceleration == pytest.approx(1047.2, abs=0.05)      # THK rounds to 1050
    # THK's acceleration torque 4.61 N m uses alpha = 1050; ours uses the exact 1047.2 (0.27 %)
    Ta = (q["load_inertia"] + motor.rotor_inertia) * r.drive.acceleration
    assert Ta == pytest.approx(4.61, rel=0.004)
    # RMS over 0.15 / 0.85 / 0.15 / 2.6 s: 1305 N mm with THK's alpha = 1050
    assert q["rms_torque"] == pytest.approx(1.305, rel=0.004)
    assert q["resolution"] == pytest.approx(0.02 * mm)
    assert r.check("static_safety").value == pytest.approx(13600 / 550.69, rel=1e-4)


def test_thk_uniform_friction_torque(thk):
    # 120 N mm published, from the rounded 17 N; the unrounded 17.35 N gives 122.7 N mm
    assert drive_torque(17, 40 * mm, 0.9) == pytest.approx(0.120, rel=0.005)
    axis, profile, screw, inst, motor, req = thk
    d = drive_torques(phases(axis, profile), axis, 40 * mm, 0.9, motor)
    assert d.torque[1] == pytest.approx(drive_torque(17.354, 40 * mm, 0.9), rel=1e-4)


def test_thk_equivalent_load_methods(thk):
    axis, profile, *_ = thk
    t = phases(axis, profile)
    # 225 N per direction (THK's method); a single all-phase cube mean over the same phases
    # gives 283.5 N
    assert equivalent_load(t.forces, t.distances) == pytest.approx(225, abs=0.5)
    assert equivalent_load(t.forces, t.distances, "all-phase") == pytest.approx(283.5, abs=0.5)


def test_report_names_the_governing_check(thk):
    axis, profile, screw, inst, motor, req = thk
    tight = Motor(1e-3, rated_torque=1.0, peak_torque=9.0, max_speed=3000 * rpm,
                  counts_per_rev=2000)          # the resolution required needs the counts
    r = size_axis(axis, profile, screw, inst, tight, req)
    assert r.governing.key == "rms_torque"
    assert not r.passed
    frame = r.to_frame("inch")
    assert frame.loc["motor RMS torque", "result"] == "FAIL"
    assert frame.loc["motor RMS torque", "unit"] == "lbf·in"
    assert bool(frame["governing"].sum() == 1)
    assert min(c.margin for c in r.checks if c.limit is not None) == r.governing.margin


def _profiles():
    return st.builds(lambda s, v, a, d: MoveProfile(s, v, acceleration=a, dwell=d),
                     st.floats(0.01, 2.0), st.floats(0.01, 2.0), st.floats(0.1, 30.0),
                     st.floats(0.0, 5.0))


@settings(max_examples=examples(60), deadline=None)
@given(st.floats(0.5, 500.0), st.sampled_from(["horizontal", "vertical-up", "vertical-down"]),
       st.floats(0.0, 0.3), st.floats(0.0, 50.0), _profiles())
def test_rms_never_exceeds_peak(mass, orientation, mu, f, profile):
    t = phases(Axis(mass, orientation, friction=mu, guide_resistance=f), profile)
    assert t.rms_force <= t.peak_force * (1 + 1e-12)
    assert np.all(np.isfinite(t.forces))


@given(st.floats(100.0, 1e5), st.floats(10.0, 1e4), st.floats(1.0, 2.0))
def test_doubling_the_load_divides_life_by_eight(Ca, Fm, fw):
    assert life_revolutions(Ca, 2 * Fm, fw) == pytest.approx(life_revolutions(Ca, Fm, fw) / 8)


@given(st.floats(0.5, 500.0), _profiles(), st.floats(1e-3, 0.05))
def test_frictionless_horizontal_axis_runs_with_zero_torque(mass, profile, lead):
    axis = Axis(mass)
    t = phases(axis, profile)
    d = drive_torques(t, axis, lead, 0.9, Motor(1e-4))
    run = [i for i, p in enumerate(t) if p.name.endswith("run") and p.time > 0]
    assert np.allclose(d.torque[run], 0.0, atol=1e-12)


@given(st.floats(0.5, 500.0), st.floats(0.01, 2.0), st.floats(0.01, 2.0),
       st.floats(0.05, 0.99))
def test_vertical_axis_keeps_its_flank_below_1g(mass, stroke, speed, a_over_g):
    axis = Axis(mass, "vertical-up")
    t = phases(axis, MoveProfile(stroke, speed, acceleration=a_over_g * g))
    assert flank_held(t.forces) == "positive"


@pytest.mark.parametrize("build, message", [
    (lambda: Axis(-5.0), r"mass: got -5.0 kg, must be a finite number >= 0.001"),
    (lambda: Axis(10, friction=-0.1), r"friction: got -0.1, must be a finite number >= 0"),
    (lambda: Axis(10, orientation="sideways"),
     r"orientation: got 'sideways', must be one of 'horizontal', 'vertical-up'"),
    (lambda: MoveProfile(0.1, 1.0, ramp_time=0.5),
     r"ramp_time: got 0.5 s, is too long: .* must be <= 0.1 s"),
    (lambda: MoveProfile(0.1, 1.0), r"acceleration: got None, give exactly one of"),
    (lambda: MoveProfile(1.0, 1.0, ramp_time=0.1, cycles_per_hour=5000),
     r"cycles_per_hour: got 5000.0, leaves no time"),
    (lambda: equivalent_load([1, 2], [1, 1], method="median"),
     r"method: got 'median', must be one of 'per-direction', 'all-phase'"),
    (lambda: Installation(1.0, 1.0, "fixed-fixd"), r"supports: got 'fixed-fixd'"),
    (lambda: Screw("roller", "x", 0.02, 0.017, 0.005, 1.0), r"kind: got 'roller'"),
    (lambda: Screw("ball", "x", 0.02, 0.017, 0.005, 1.0), r"ball_center_diameter: got None"),
])
def test_bad_duty_cycle_input_is_named(build, message):
    with pytest.raises(InputError, match=message):
        build()


def test_vertical_axis_holding_torque_from_energy_balance():
    # no published numeric example was found (docs/worked-examples-found.md); independent
    # derivation: lowering the weight W by one lead l releases W*l, of which eta2 reaches the
    # screw shaft, so the brake holds T = W*l*eta2/(2*pi)
    axis = Axis(25, "vertical-up", friction=0.0)
    profile = MoveProfile(0.3, 0.2, acceleration=2.0, dwell=1.0)
    screw = Screw("ball", "R20-05", 20 * mm, 16.9 * mm, 5 * mm, 600 * mm,
                  ball_center_diameter=20.5 * mm, dynamic_rating=13_400, static_rating=32_740,
                  back_efficiency=0.85)
    r = size_axis(axis, profile, screw, Installation(0.5, 0.55))
    T = r.check("holding").value
    assert T == pytest.approx(25 * g * 5e-3 * 0.85 / (2 * math.pi), rel=1e-12)
    assert r.quantities["self_locking"][0] == "no"
    # the dwell phases carry the weight, so the nut stays on one flank
    assert r.quantities["flank_held"][0] == "positive"


def test_acme_screw_self_locks_on_a_vertical_axis():
    # 1-in Acme, 0.2-in lead, f = 0.15: lead angle 4.0 deg < friction angle: self-locking
    from leadscrew.units import inch
    axis = Axis(20, "vertical-up")
    profile = MoveProfile(0.2, 0.02, acceleration=0.5)
    screw = Screw("acme", "1-5 2-start", 1 * inch, 0.78 * inch, 0.4 * inch / 2, 0.5,
                  friction=0.15, nut_rating=1250 * 4.4482216152605)
    r = size_axis(axis, profile, screw, Installation(0.4, 0.45))
    assert r.quantities["self_locking"][0] == "yes"
    assert r.check("nut_rating").passed


# --- the reader's letter: critical speed under the peak axial force -------------------------
def _letter_case(screw_length=None, **inst_kw):
    from leadscrew.cases import load_case
    from leadscrew.data import data_dir
    ax = load_case(data_dir() / "cases" / "thk_transfer.toml").axis()
    inst = replace(ax.installation, **inst_kw) if inst_kw else ax.installation
    # a longer shaft has its inertia per length (THK's 1.23e-3 kg·cm²/mm), not the 1.2 m one's
    screw = replace(ax.screw, length=screw_length,
                    inertia=ax.screw.inertia * screw_length / ax.screw.length) \
        if screw_length else ax.screw
    return ax, size_axis(ax.axis, ax.profile, screw, inst, ax.motor, ax.requirements)


def test_loaded_critical_speed_pinned_pinned_is_the_exact_formula():
    from leadscrew.speed import critical_speed_article, critical_speed_under_axial_load
    from leadscrew.thrust import buckling_load_article
    ax, rep = _letter_case(speed_supports="supported-supported", convention="article",
                           form="article")
    d, L = ax.screw.root_diameter, ax.installation.speed_span
    Pcr = buckling_load_article(d, L, "supported-supported")          # S = 1: theoretical
    assert rep.quantities["speed_span_buckling_load"][0] == Pcr
    w0 = critical_speed_article(d, L, "supported-supported")
    expected = critical_speed_under_axial_load(w0, rep.quantities["peak_force"][0], Pcr)
    assert rep.quantities["critical_speed_loaded"][0] == expected
    assert expected < w0


def test_loaded_critical_speed_euler_form_uses_pi_cubed_e_over_64():
    from leadscrew.data import material
    from leadscrew.speed import critical_speed_under_axial_load
    from leadscrew.thrust import buckling_load_euler
    ax, rep = _letter_case(speed_supports="supported-supported", convention="euler")
    d, L = ax.screw.root_diameter, ax.installation.speed_span
    E = material(ax.screw.material)["modulus"]
    Pcr = buckling_load_euler(d, L, "supported-supported", modulus=E)
    assert rep.quantities["speed_span_buckling_load"][0] == pytest.approx(
        math.pi**3 * E / 64 * d**4 / L**2, rel=1e-15)
    assert rep.quantities["critical_speed_loaded"][0] == critical_speed_under_axial_load(
        rep.quantities["critical_speed"][0], rep.quantities["peak_force"][0], Pcr)


def test_thk_case_unchanged_by_default_and_lower_limit_when_asked():
    ax, rep = _letter_case()
    assert ax.installation.axial_load_on_whirl is False
    ck = rep.check("critical_speed")
    assert ck.limit == rep.quantities["allowable_speed"][0]      # 0.8 N_c, THK's 2180 rpm
    assert round(ck.limit / rpm) == 2182
    loaded = rep.quantities["critical_speed_loaded"][0]
    assert loaded < rep.quantities["critical_speed"][0]
    _, on = _letter_case(axial_load_on_whirl=True)
    assert on.check("critical_speed").limit == pytest.approx(0.8 * loaded, rel=1e-15)
    assert on.check("critical_speed").margin < ck.margin
    assert {c.key: c.margin for c in on.checks if c.key != "critical_speed"} == \
        {c.key: c.margin for c in rep.checks if c.key != "critical_speed"}


def test_loaded_critical_speed_left_out_with_the_reason():
    # THK publishes no buckling factor for supported-supported
    _, rep = _letter_case(speed_supports="supported-supported", axial_load_on_whirl=True)
    assert "critical_speed_loaded" not in rep.quantities
    assert "speed_span_buckling_load" not in rep.quantities
    assert "no buckling factor for supported-supported" in rep.quantities["critical_speed"][2]
    ck = rep.check("critical_speed")
    assert ck.limit == rep.quantities["allowable_speed"][0]
    assert "axial load not applied" in ck.source
    # a force at or above the speed span's buckling load: no loaded speed, the report stands
    _, rep = _letter_case(screw_length=30.0, speed_span=30.0, axial_load_on_whirl=True)
    assert "critical_speed_loaded" not in rep.quantities
    assert "not below P_cr" in rep.quantities["critical_speed"][2]
    assert rep.check("critical_speed").limit == rep.quantities["allowable_speed"][0]


def test_case_file_axial_load_on_whirl():
    from leadscrew.case_writer import dumps_case
    from leadscrew.cases import CaseError, loads_case
    from leadscrew.data import data_dir
    text = (data_dir() / "cases" / "thk_transfer.toml").read_text()
    on = loads_case(text.replace('form = "euler"', 'form = "euler"\naxial_load_on_whirl = true'))
    assert on.axis().installation.axial_load_on_whirl is True
    assert loads_case(dumps_case(on)).axis().installation.axial_load_on_whirl is True
    with pytest.raises(CaseError, match="axial_load_on_whirl.*true or false"):
        loads_case(text.replace('form = "euler"', 'form = "euler"\naxial_load_on_whirl = "yes"'))


def test_a_preload_lifted_off_by_the_peak_load_fails_its_check():
    """A preloaded nut keeps zero backlash only while the peak force stays below 2^(3/2)·F_pr
    (Hertz contact, deflection ∝ F^(2/3): the loaded half at twice the preload deflection
    carries 2^(3/2)·F_pr when the other half comes free; HIWIN's preload-lost load). The
    vertical axis's 300 N preload is lost at 848.5 N: its 318 N peak keeps it, four times
    the mass lifts it off and the axis fails, whatever the backlash requirement says."""
    from leadscrew.cases import load_case
    from leadscrew.data import data_dir
    ax = load_case(data_dir() / "cases" / "vertical_axis.toml").axis()
    objs = [ax.axis, ax.profile, ax.screw, ax.installation, ax.motor, ax.requirements]
    rep = size_axis(*objs)
    kept = rep.check("preload_lift_off")
    assert kept.limit == pytest.approx(2 ** 1.5 * 300.0) == pytest.approx(848.528, abs=1e-3)
    assert kept.value == pytest.approx(rep.quantities["peak_force"][0]) and kept.passed
    objs[0] = replace(ax.axis, mass=4 * ax.axis.mass)
    heavy = size_axis(*objs)
    lost = heavy.check("preload_lift_off")
    assert lost.value > lost.limit == kept.limit and not lost.passed and not heavy.passed
    assert lost.margin == pytest.approx(1 - lost.value / lost.limit)
