"""The axis, its move profile and the phases of a round trip (leadscrew.motion).

The kinematics are checked against the equations of uniform acceleration (v = a·t,
s = v²/(2a)), the forces against Newton's second law on the free body of the moving mass and
against THK's worked example; every number is worked out here from those.
"""

import math

import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew.motion import (ORIENTATIONS, PHASE_NAMES, Axis, MoveProfile, phases, round_trip,
                              time_rms)
from leadscrew.units import g


def test_a_trapezoidal_move_by_the_equations_of_uniform_acceleration():
    """s = 1 m, v = 1 m/s, a = 1/0.15 m/s²: ramp t = v/a = 0.15 s covering v²/(2a) = 0.075 m;
    the run covers 1 − 2·0.075 = 0.85 m in 0.85 s; the move takes 0.15 + 0.85 + 0.15 = 1.15 s."""
    p = MoveProfile(1.0, 1.0, acceleration=1 / 0.15)
    assert p.peak_speed == 1.0
    assert p.ramp == pytest.approx(0.15)
    assert p.run_time == pytest.approx(0.85)
    assert p.move_time == pytest.approx(1.15)
    t = phases(Axis(10.0), p)
    assert t["out accelerate"].distance == pytest.approx(0.075)
    assert t["out run"].distance == pytest.approx(0.85)
    assert p.cycle_time == pytest.approx(2 * 1.15)


def test_a_short_move_is_triangular_and_never_reaches_the_feed_speed():
    """s = 10 mm at a = 10 m/s²: half the stroke accelerating, v_peak = sqrt(a·s) = 0.3162 m/s,
    below the 1 m/s asked; each ramp v/a = 0.03162 s, no run."""
    p = MoveProfile(0.010, 1.0, acceleration=10.0)
    assert p.peak_speed == pytest.approx(math.sqrt(10.0 * 0.010))
    assert p.ramp == pytest.approx(math.sqrt(0.010 / 10.0))
    assert p.run_time == 0.0
    t = phases(Axis(1.0), p)
    assert t["out accelerate"].distance + t["out decelerate"].distance == pytest.approx(0.010)


def test_the_phases_cover_the_stroke_out_and_back_in_order():
    t = phases(Axis(5.0), MoveProfile(0.3, 0.5, ramp_time=0.1, dwell=0.4))
    assert tuple(p.name for p in t) == PHASE_NAMES and len(t) == 8
    assert [p.direction for p in t] == [1, 1, 1, 0, -1, -1, -1, 0]
    assert sum(p.distance for p in t if p.direction > 0) == pytest.approx(0.3)
    assert sum(p.distance for p in t if p.direction < 0) == pytest.approx(0.3)
    # speeds are signed: out positive, back negative; a ramp starts or ends at rest
    assert (t["out run"].speed_start, t["back run"].speed_end) == (0.5, -0.5)
    assert (t["back accelerate"].acceleration, t["back decelerate"].acceleration) == (-5.0, 5.0)
    assert t["out dwell"].time == 0.4 and t["out run"].mean_speed == pytest.approx(0.5)
    assert t.max_speed == 0.5 and t["out dwell"].mean_speed == 0.0
    assert t.cycle_time == pytest.approx(2 * (0.1 + 0.5 + 0.1 + 0.4))


def test_thk_high_speed_transfer_axial_loads():
    """THK General Catalog, Ball Screw, selection example "High-speed Transfer Equipment":
    m = 60 + 20 kg, μ = 0.003, f = 15 N, V = 1 m/s, t1 = 0.15 s. By Newton on the carriage,
    F = m·a + μ·m·g + f: out accelerating 80·6.667 + 2.35 + 15 = 550.7 N (THK: 550 N),
    running 17.4 N (THK: 17 N), decelerating −516.0 N (THK: 516 N, opposite)."""
    m, mu, f, a = 80.0, 0.003, 15.0, 1 / 0.15
    t = phases(Axis(m, friction=mu, guide_resistance=f),
               MoveProfile(1.0, 1.0, ramp_time=0.15, dwell=2.6))
    drag = mu * m * g + f
    assert t["out accelerate"].force == pytest.approx(m * a + drag)
    assert t["out run"].force == pytest.approx(drag)
    assert t["out decelerate"].force == pytest.approx(-m * a + drag)
    assert t["back run"].force == pytest.approx(-drag)     # friction opposes the motion
    assert t["out dwell"].force == 0.0
    assert [round(t[n].force) for n in PHASE_NAMES[:3]] == pytest.approx([550, 17, -516], abs=1)


def test_gravity_on_vertical_and_inclined_axes():
    """The nut holds m·g·sin θ along the screw in every phase, dwells included; the guide
    friction is μ·m·g·cos θ against the motion (none on a vertical axis)."""
    m, mu = 20.0, 0.01
    profile = MoveProfile(0.2, 0.2, ramp_time=0.1)
    up = phases(Axis(m, "vertical-up", friction=mu), profile)
    assert up["out run"].force == pytest.approx(m * g, rel=1e-12)
    assert up["back run"].force == pytest.approx(m * g, rel=1e-12)
    assert up["out dwell"].force == pytest.approx(m * g, rel=1e-12)
    down = phases(Axis(m, "vertical-down"), profile)
    assert down["out dwell"].force == pytest.approx(-m * g)
    slope = phases(Axis(m, "inclined", incline=30.0, friction=mu), profile)
    assert slope["out run"].force == pytest.approx(m * g * (0.5 + mu * math.cos(math.pi / 6)))
    assert slope["back run"].force == pytest.approx(m * g * (0.5 - mu * math.cos(math.pi / 6)))
    assert ORIENTATIONS["vertical-up"] == 90.0 and ORIENTATIONS["inclined"] is None
    assert Axis(1.0, "inclined", incline=-45.0).angle == pytest.approx(-math.pi / 4)


def test_a_process_force_acts_on_the_outbound_moves_or_on_the_phases_named():
    profile = MoveProfile(0.2, 0.2, ramp_time=0.1)
    pushed = phases(Axis(1.0, external_force=300.0), profile)   # 1 kg at a = 0.2/0.1 = 2 m/s²
    assert [p.force for p in pushed if p.direction > 0] == pytest.approx([302.0, 300.0, 298.0])
    assert [p.force for p in pushed if p.direction <= 0] == pytest.approx(
        [0.0, -2.0, 0.0, 2.0, 0.0])
    named = phases(Axis(1.0, external_force={"back dwell": -50.0}), profile)
    assert named["back dwell"].force == -50.0 and named["out run"].force == 0.0
    with pytest.raises(UnknownNameError, match="^external_force phase: got 'out cruise'"):
        Axis(1.0, external_force={"out cruise": 10.0})


def test_the_rms_force_is_the_root_of_the_time_weighted_mean_square():
    """sqrt(Σ F²·t / Σ t), worked out phase by phase; never above the peak."""
    t = phases(Axis(50.0, "vertical-up", friction=0.01),
               MoveProfile(0.4, 0.5, ramp_time=0.2, dwell=1.0))
    by_hand = math.sqrt(sum(p.force ** 2 * p.time for p in t) / sum(p.time for p in t))
    assert t.rms_force == pytest.approx(by_hand, rel=1e-12)
    assert t.peak_force == max(abs(p.force) for p in t) >= t.rms_force
    assert time_rms(t.forces, t.times) == pytest.approx(by_hand, rel=1e-12)


def test_cycles_per_hour_set_the_dwell():
    """60 round trips an hour: a 60 s cycle; two 1.1 s moves leave (60 − 2.2)/2 = 28.9 s at each
    end."""
    p = MoveProfile(1.0, 1.0, ramp_time=0.1, cycles_per_hour=60)
    assert p.move_time == pytest.approx(1.1)
    assert p.dwell_time == pytest.approx(28.9)
    assert p.cycle_time == pytest.approx(60.0)
    with pytest.raises(InputError, match=r"^cycles_per_hour: got 2000.0, leaves no time: the "
                                         r"two moves take 2.2 s, so it must be <= 1636"):
        MoveProfile(1.0, 1.0, ramp_time=0.1, cycles_per_hour=2000)


def test_a_profile_needs_one_of_acceleration_and_ramp_time_and_ramps_that_fit():
    with pytest.raises(InputError, match="^acceleration: got None, give exactly one of"):
        MoveProfile(1.0, 1.0)
    with pytest.raises(InputError, match="^acceleration: got 5.0, give exactly one of"):
        MoveProfile(1.0, 1.0, acceleration=5.0, ramp_time=0.2)
    # 2 m/s for 0.6 s of ramps needs 1.2 m, more than the 1 m stroke: at most 0.5 s
    with pytest.raises(InputError, match=r"^ramp_time: got 0.6 s, is too long: .* must be "
                                         r"<= 0.5 s"):
        MoveProfile(1.0, 2.0, ramp_time=0.6)
    assert MoveProfile(1.0, 2.0, ramp_time=0.5).run_time == pytest.approx(0.0)


def test_bad_axes_and_arguments_are_named():
    with pytest.raises(InputError, match=r"^incline: got 120.0 deg, must lie in \[-90, 90\]"):
        Axis(1.0, "inclined", incline=120.0)
    with pytest.raises(InputError, match="^mass: got"):
        Axis(0.0)
    with pytest.raises(InputError, match="^axis: got 'dict', must be an Axis"):
        phases({"mass": 1.0}, MoveProfile(1.0, 1.0, ramp_time=0.1))
    with pytest.raises(InputError, match="^profile: got 'tuple', must be a MoveProfile"):
        phases(Axis(1.0), (1.0, 1.0))
    with pytest.raises(UnknownNameError, match="^phase: got 'out cruise'"):
        phases(Axis(1.0), MoveProfile(1.0, 1.0, ramp_time=0.1))["out cruise"]


def test_round_trip_states_each_phase_once_for_numbers():
    rows = round_trip(0.1, 0.8, 0.5, 1.0, 10.0)
    assert [r[0] for r in rows] == list(PHASE_NAMES)
    assert rows[4] == ("back accelerate", -1, 0.1, pytest.approx(0.05), 0.0, -1.0, -10.0)


def test_the_phase_table_shows_the_screw_speed_of_its_lead():
    """Mean screw speed = mean linear speed / lead × 60 rpm: 0.5 m/s on a 10 mm lead, 3000 rpm."""
    frame = phases(Axis(1.0), MoveProfile(1.0, 0.5, ramp_time=0.1), lead=0.010).to_frame()
    assert frame.loc["out run", "mean screw speed [rpm]"] == pytest.approx(3000.0)
    assert "mean screw speed [rpm]" not in phases(
        Axis(1.0), MoveProfile(1.0, 0.5, ramp_time=0.1)).to_frame()
