"""The drive torque follows the power flow (the physical model) or THK's procedure (the
catalogue model), each checked against an independent derivation.

The physical model is checked against Shigley's power-screw torques written out here in their
textbook form (Shigley's Mechanical Engineering Design, sec. 8-2: raising
T_R = F·d_m/2·(l + π·f·d_m·secα)/(π·d_m − f·l·secα), lowering
T_L = F·d_m/2·(π·f·d_m·secα − l)/(π·d_m + f·l·secα)), not with the library's own formulas.
"""

import math
from dataclasses import replace

import pytest

from leadscrew.cases import catalogue_screw
from leadscrew.drive import Motor, drive_torques
from leadscrew.errors import InputError
from leadscrew.motion import Axis, MoveProfile, phases
from leadscrew.sizing import Installation, Requirements, size_axis
from leadscrew.threads import ACME_HALF_ANGLE
from leadscrew.units import g


def _shigley(force, screw, raising):
    dm, l, f = screw.mean_diameter, screw.lead, screw.friction
    sec = 1 / math.cos(ACME_HALF_ANGLE)
    if raising:
        return force * dm / 2 * (l + math.pi * f * dm * sec) / (math.pi * dm - f * l * sec)
    return force * dm / 2 * (math.pi * f * dm * sec - l) / (math.pi * dm + f * l * sec)


def _vertical_acme(mass=100.0):
    screw = catalogue_screw("1-5 ACME", 1.0)               # μ 0.15, bronze nut
    axis = Axis(mass, orientation="vertical-up")
    profile = MoveProfile(0.5, 0.05, acceleration=0.5, dwell=1.0)
    return screw, axis, profile


def _by_name(table, drive):
    return {p.name: (p, T) for p, T in zip(table, drive.torque)}


def test_lowering_a_self_locking_acme_load_needs_shigleys_lowering_torque():
    """A vertical 1-5 Acme axis, 100 kg: going down at constant speed the motor must drive the
    screw down with Shigley's lowering torque (the old model showed a braking torque of
    F·l/(2π·η) against the motion)."""
    screw, axis, profile = _vertical_acme()
    assert screw.backward_efficiency < 0                     # self-locking
    table = phases(axis, profile, screw.lead)
    d = drive_torques(table, axis, screw.lead, screw.forward_efficiency, Motor(1e-5),
                      back_efficiency=screw.backward_efficiency)
    p, T = _by_name(table, d)["back run"]
    W = axis.mass * g
    assert p.direction == -1 and p.force == pytest.approx(W)
    T_L = _shigley(W, screw, raising=False)
    assert T_L > 0                                           # it must be driven down
    assert T == pytest.approx(-T_L, rel=1e-9)                # in the direction of motion
    p, T = _by_name(table, d)["out run"]                     # raising: Shigley's T_R
    assert T == pytest.approx(_shigley(W, screw, raising=True), rel=1e-9)
    p, T = _by_name(table, d)["out dwell"]                   # holding: self-locking, no torque
    assert T == 0.0
    # the catalogue model brakes against the motion with F·l/(2π·η), the sign the issue found
    cat = drive_torques(table, axis, screw.lead, screw.forward_efficiency, Motor(1e-5),
                        model="catalogue")
    assert _by_name(table, cat)["back run"][1] == pytest.approx(
        W * screw.lead / (2 * math.pi * screw.forward_efficiency), rel=1e-9)


def test_the_loads_inertia_force_passes_through_the_thread():
    """Horizontal Acme axis accelerating: the nut force m·a + friction goes through 1/η; only
    the rotating inertia (rotor + coupling + screw) adds J·α directly."""
    screw = catalogue_screw("1-5 ACME", 1.0)
    axis = Axis(50.0, friction=0.1)
    profile = MoveProfile(0.5, 0.1, acceleration=2.0)
    motor = Motor(2e-5, coupling_inertia=1e-5)
    Js = 3e-5
    table = phases(axis, profile, screw.lead)
    eta = screw.forward_efficiency
    d = drive_torques(table, axis, screw.lead, eta, motor, screw_inertia=Js,
                      back_efficiency=screw.backward_efficiency)
    p, T = _by_name(table, d)["out accelerate"]
    alpha = p.acceleration * 2 * math.pi / screw.lead
    expected = p.force * screw.lead / (2 * math.pi * eta) + (2e-5 + 1e-5 + Js) * alpha
    assert T == pytest.approx(expected, rel=1e-9)
    # decelerating outbound, the load's momentum drives the screw back through η2 (< 0 here:
    # the thread is self-locking, so the motor must still push)
    p, T = _by_name(table, d)["out decelerate"]
    assert p.force * p.direction < 0
    expected = (p.force * screw.lead * screw.backward_efficiency / (2 * math.pi)
                + (2e-5 + 1e-5 + Js) * p.acceleration * 2 * math.pi / screw.lead)
    assert T == pytest.approx(expected, rel=1e-9)


def test_self_locking_from_a_given_efficiency():
    """η = 0.4 given with no friction: η2 = 2 − 1/η = −0.5, so the screw self-locks and
    holds its load without a brake (it was reported as back-driving with 0 holding torque)."""
    screw, axis, profile = _vertical_acme(20.0)
    only_eta = replace(screw, friction=None, efficiency=0.4)
    rep = size_axis(axis, profile, only_eta, Installation(0.5, 0.6), Motor(1e-5),
                    Requirements())
    assert only_eta.backward_efficiency == pytest.approx(-0.5)
    assert rep.quantities["self_locking"].value == "yes"
    assert rep.quantities["holding_torque"].value == 0.0
    assert rep.quantities["torque_model"].value == "physical"


def test_the_torque_model_is_named_and_checked():
    screw, axis, profile = _vertical_acme()
    table = phases(axis, profile, screw.lead)
    with pytest.raises(InputError, match="model: got 'thk'"):
        drive_torques(table, axis, screw.lead, 0.5, Motor(1e-5), model="thk")
    with pytest.raises(InputError, match="torque_model: got 'thk'"):
        Requirements(torque_model="thk")


def test_a_ball_screw_lowering_is_braked_with_the_backward_efficiency():
    """A ball screw back-drives (η2 > 0): lowering, the load drives the screw and the motor
    brakes with F·l·η2/(2π), opposite to the motion."""
    screw = catalogue_screw("HIWIN R20-10K3-FSCDIN", 1.0)
    axis = Axis(30.0, orientation="vertical-up")
    profile = MoveProfile(0.5, 0.2, acceleration=1.0)
    table = phases(axis, profile, screw.lead)
    d = drive_torques(table, axis, screw.lead, screw.forward_efficiency, Motor(1e-5),
                      back_efficiency=screw.backward_efficiency)
    p, T = _by_name(table, d)["back run"]
    W = axis.mass * g
    assert T == pytest.approx(W * screw.lead * screw.backward_efficiency / (2 * math.pi),
                              rel=1e-9)
    assert T > 0 and p.direction < 0                          # braking, against the motion
