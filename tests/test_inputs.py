"""What a sizing takes (leadscrew.inputs): the Screw, its Installation and the Requirements.

Each refuses a bad value on construction with an InputError that names the field, repeats the
value and says what is allowed (the schema's limits, worked out here); a Screw's mean diameter
and efficiencies are checked against Shigley's power-screw torques (Mechanical Engineering
Design, sec. 8-2) and the classical ball-screw forms, recomputed here from the geometry.
"""

import dataclasses
import math

import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew.inputs import Installation, Requirements, Screw, thread_mean_diameter
from leadscrew.units import inch, mm


def acme(**kw):
    """1-5 Acme (ASME B1.5: 1 in major, 0.2 in lead, 0.78 in minor), f = 0.15."""
    args = dict(kind="acme", designation="1-5 ACME", nominal_diameter=1 * inch,
                root_diameter=0.78 * inch, lead=0.2 * inch, length=1.0, friction=0.15) | kw
    return Screw(**args)


def ball(**kw):
    """THK WTF2040-2 as the THK selection example gives it: 20 mm shaft, 40 mm lead,
    ball-centre diameter 20.75 mm, Ca 5400 N, C0a 13600 N."""
    args = dict(ball_center_diameter=20.75 * mm, dynamic_rating=5400, static_rating=13600) | kw
    return Screw("ball", "WTF2040-2", 20 * mm, 17.5 * mm, 40 * mm, 1.2, **args)


# --- Screw: refusals ---------------------------------------------------------------------------

@pytest.mark.parametrize("build, message", [
    # the schema's limits: a lead of at least 1 µm and at most 1 m, a length at most 30 m
    (lambda: acme(lead=0.0), r"^lead: got 0\.0 m, must be a finite number >= 1e-06 and <= 1$"),
    (lambda: acme(length=31.0), r"^length: got 31\.0 m, must be a finite number >= 1e-06 "
                                r"and <= 30$"),
    (lambda: acme(starts=2.5), r"^starts: got 2\.5, must be a whole number >= 1 and <= 12$"),
    (lambda: acme(starts=13), r"^starts: got 13\.0, must be a whole number >= 1 and <= 12$"),
    (lambda: acme(efficiency=1.2), r"^efficiency: got 1\.2, must be a finite number >= 0\.01 "
                                   r"and <= 1$"),
    (lambda: acme(friction=-0.1), r"^friction: got -0\.1, must be a finite number >= 0"),
    (lambda: acme(nominal_diameter=math.nan), r"^nominal_diameter: got nan m"),
    (lambda: acme(lead="5 mm"), r"^lead: got '5 mm'.*, must be a finite number"),
    (lambda: acme(kind="roller"), r"^kind: got 'roller', must be one of 'ball', "),
    (lambda: acme(material="wood"), r"^material: got 'wood', must be one of 'steel', "),
    (lambda: acme(rating_basis="1e6 km"), r"^rating_basis: got '1e6 km', must be one of "
                                          r"'1e6 rev', '1e6 in'$"),
    (lambda: acme(designation="bell\x07"), r"^designation: got 'bell\\x07', must be text "
                                           r"without control characters"),
])
def test_a_bad_screw_field_is_refused_by_name_and_value(build, message):
    with pytest.raises(InputError, match=message):
        build()


def test_a_choice_field_is_refused_with_the_list_of_choices():
    with pytest.raises(UnknownNameError) as e:
        acme(preload_method="glue")
    assert e.value.parameter == "preload_method" and e.value.value == "glue"
    assert "none" in e.value.choices


def test_the_root_must_be_below_the_nominal_diameter_equal_is_refused_too():
    """A root diameter at or above the nominal diameter is no thread: the message names both."""
    with pytest.raises(InputError, match=r"^root_diameter: got 0\.021 m, must be < "
                                         r"nominal_diameter 0\.02 m$"):
        Screw("acme", "x", 0.020, 0.021, 0.005, 1.0, friction=0.1)
    with pytest.raises(InputError, match=r"^root_diameter: got 0\.02 m"):
        Screw("acme", "x", 0.020, 0.020, 0.005, 1.0, friction=0.1)
    assert Screw("acme", "x", 0.020, 0.0199, 0.005, 1.0, friction=0.1).root_diameter == 0.0199


@pytest.mark.parametrize("missing", ["ball_center_diameter", "dynamic_rating", "static_rating"])
def test_a_ball_screw_needs_its_ball_circle_and_its_ratings(missing):
    with pytest.raises(InputError, match=rf"^{missing}: got None, must be given for a ball "):
        ball(**{missing: None})


def test_a_thread_screw_needs_a_friction_or_an_efficiency():
    with pytest.raises(InputError, match=r"^friction: got None, or efficiency must be given"):
        acme(friction=None)
    assert acme(friction=None, efficiency=0.3).forward_efficiency == 0.3
    # a ball screw needs neither: its rolling friction defaults to THK's 0.005 (below)
    assert ball().friction is None


def test_a_screw_is_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        acme().lead = 0.01


# --- Screw: the geometry and the efficiencies ---------------------------------------------------

def test_the_mean_diameter_is_the_pitch_diameter_or_the_mean_of_nominal_and_root():
    """Thread without a pitch diameter: (1 + 0.78)/2 = 0.89 in; given one (ISO 2904 Tr20x4:
    d2 = 20 − 4/2 = 18 mm) it is used; a ball screw's is its ball-centre diameter."""
    assert acme().mean_diameter == pytest.approx(0.89 * inch, rel=1e-15)
    assert thread_mean_diameter(1 * inch, 0.78 * inch) == pytest.approx(0.89 * inch, rel=1e-15)
    tr = Screw("trapezoidal", "Tr20x4", 20 * mm, 15.5 * mm, 4 * mm, 1.0, friction=0.1,
               pitch_diameter=18 * mm)
    assert tr.mean_diameter == pytest.approx(18 * mm, rel=1e-15)
    assert ball().mean_diameter == pytest.approx(20.75 * mm, rel=1e-15)


def test_the_thread_half_angle_is_acmes_14_5_degrees_or_the_trapezoidal_15():
    """ASME B1.5: 29° included; ISO 2904: 30°."""
    assert acme().thread_half_angle == pytest.approx(math.radians(14.5), rel=1e-15)
    tr = Screw("trapezoidal", "Tr20x4", 20 * mm, 15.5 * mm, 4 * mm, 1.0, friction=0.1)
    assert tr.thread_half_angle == pytest.approx(math.radians(15.0), rel=1e-15)


def shigley_torques(F, l, dm, f, alpha):
    """Shigley eq. 8-5 with the thread angle (sec. 8-2): the torques to raise and to lower F."""
    sec = 1 / math.cos(alpha)
    raise_ = F * dm / 2 * (l + math.pi * f * dm * sec) / (math.pi * dm - f * l * sec)
    lower = F * dm / 2 * (math.pi * f * dm * sec - l) / (math.pi * dm + f * l * sec)
    return raise_, lower


def test_acme_efficiencies_follow_shigleys_raising_and_lowering_torques():
    """Forward e = F·l/(2π·T_R); backward, the work the load gives the shaft per unit of its
    own work, −2π·T_L/(F·l): negative for this self-locking thread (π·f·d_m·secα > l)."""
    s = acme()
    l, dm, f, alpha = 0.2 * inch, 0.89 * inch, 0.15, math.radians(14.5)
    T_R, T_L = shigley_torques(1.0, l, dm, f, alpha)
    assert s.forward_efficiency == pytest.approx(l / (2 * math.pi * T_R), rel=1e-12)
    assert s.backward_efficiency == pytest.approx(-2 * math.pi * T_L / l, rel=1e-12)
    assert math.pi * f * dm / math.cos(alpha) > l and s.backward_efficiency < 0


def test_a_trapezoidal_thread_uses_its_15_degree_flank_and_pitch_diameter():
    s = Screw("trapezoidal", "Tr20x4", 20 * mm, 15.5 * mm, 4 * mm, 1.0, friction=0.1,
              pitch_diameter=18 * mm)
    T_R, T_L = shigley_torques(1.0, 4 * mm, 18 * mm, 0.1, math.radians(15))
    assert s.forward_efficiency == pytest.approx(4 * mm / (2 * math.pi * T_R), rel=1e-12)
    assert s.backward_efficiency == pytest.approx(-2 * math.pi * T_L / (4 * mm), rel=1e-12)


def test_a_ball_screw_efficiency_is_tan_beta_over_tan_beta_plus_rho():
    """THK's η1 = (1 − μ tanβ)/(1 + μ/tanβ) = tanβ/tan(β + ρ), η2 = tan(β − ρ)/tanβ, ρ = atan μ,
    tanβ = l/(π·D); μ defaults to 0.005 (THK: 0.003-0.01)."""
    for mu, s in ((0.005, ball()), (0.01, ball(friction=0.01))):
        beta, rho = math.atan(40 / (math.pi * 20.75)), math.atan(mu)
        assert s.forward_efficiency == pytest.approx(math.tan(beta) / math.tan(beta + rho),
                                                     rel=1e-12)
        assert s.backward_efficiency == pytest.approx(math.tan(beta - rho) / math.tan(beta),
                                                      rel=1e-12)


def test_given_efficiencies_win_and_a_lone_forward_one_gives_two_minus_its_inverse():
    """A catalogue's efficiencies are used as given; a forward one alone gives the backward
    η2 = 2 − 1/η1 (η1 = 0.4: 2 − 2.5 = −0.5, self-locking)."""
    assert ball(efficiency=0.9, back_efficiency=0.8).forward_efficiency == 0.9
    assert ball(efficiency=0.9, back_efficiency=0.8).backward_efficiency == 0.8
    s = Screw("acme", "x", 20 * mm, 17 * mm, 4 * mm, 1.0, efficiency=0.4)
    assert s.backward_efficiency == pytest.approx(-0.5, rel=1e-15)
    # with a friction too, the friction gives the backward efficiency, not the estimate
    with_f = acme(efficiency=0.4)
    T_R, T_L = shigley_torques(1.0, 0.2 * inch, 0.89 * inch, 0.15, math.radians(14.5))
    assert with_f.backward_efficiency == pytest.approx(-2 * math.pi * T_L / (0.2 * inch),
                                                       rel=1e-12)


# --- Installation --------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, message", [
    (dict(buckling_length=0.0), r"^buckling_length: got 0\.0 m, must be a finite number "
                                r">= 1e-06 and <= 30$"),
    (dict(speed_span=40.0), r"^speed_span: got 40\.0 m, must be a finite number >= 1e-06 "
                            r"and <= 30$"),
    (dict(buckling_supports="fixed-fixd"), r"^buckling_supports: got 'fixed-fixd'"),
    (dict(convention="nasa"), r"^convention: got 'nasa', must be one of 'article', 'euler', "),
    (dict(form="bogus"), r"^form: got 'bogus', must be one of 'article', 'euler'$"),
    (dict(buckling_safety=0.5), r"^buckling_safety: got 0\.5, must be a finite number >= 1 "
                                r"and <= 100$"),
    (dict(speed_margin=1.5), r"^speed_margin: got 1\.5, must be a finite number >= 0\.01 "
                             r"and <= 1$"),
    (dict(bearing_torque=-1), r"^bearing_torque: got -1\.0 N·m, must be a finite number >= 0"),
    (dict(bearing_stiffness=0.5), r"^bearing_stiffness: got 0\.5 N/m, must be a finite number "
                                  r">= 1 "),
])
def test_a_bad_installation_field_is_refused_by_name_and_value(kwargs, message):
    args = dict(buckling_length=1.0, speed_span=1.0) | kwargs
    with pytest.raises(InputError, match=message):
        Installation(**args)


def test_axial_load_on_whirl_must_be_a_bool():
    with pytest.raises(InputError, match="axial_load_on_whirl.*True or False"):
        Installation(buckling_length=1.0, speed_span=1.0, axial_load_on_whirl="yes")


def test_the_installation_defaults_and_the_spellings_of_supports():
    """Defaults: fixed-supported both ways, the article's convention and form, buckling safety
    2, the whirl unloaded; a support case may be spelled loosely and is kept as spelled."""
    inst = Installation(1.0, 1.2)
    assert (inst.buckling_supports, inst.speed_supports) == ("fixed-supported",) * 2
    assert (inst.convention, inst.form, inst.buckling_safety) == ("article", "article", 2.0)
    assert inst.axial_load_on_whirl is False and inst.bearing_torque == 0.0
    assert Installation(1.0, 1.0, "fixed - free").buckling_supports == "fixed - free"


def test_the_euler_form_uses_exact_theory_in_place_of_the_articles_rounded_factors():
    """convention_used: the article's factors give way to 'euler' in the Euler form only; any
    other convention is kept in either form."""
    assert Installation(1, 1).convention_used == "article"
    assert Installation(1, 1, form="euler").convention_used == "euler"
    assert Installation(1, 1, form="euler", convention="thk").convention_used == "thk"
    assert Installation(1, 1, form="article", convention="hiwin").convention_used == "hiwin"


# --- Requirements --------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, message", [
    (dict(life_hours=-10), r"life_hours: got -10.0 h, must be a finite number >= 0.01"),
    (dict(load_factor=0.8), r"load_factor: got 0.8, must be a finite number >= 1"),
    (dict(reliability=0.93), r"reliability: got 0.93, must be one of"),
    (dict(equivalent_load_method="cubic"),
     r"equivalent_load_method: got 'cubic', must be one of 'per-direction', 'all-phase'"),
    (dict(resolution=0.0), r"resolution: got 0.0 m, must be a finite number >= 1e-09"),
])
def test_bad_requirements_are_named(kwargs, message):
    with pytest.raises(InputError, match=message):
        Requirements(**kwargs)


@pytest.mark.parametrize("kwargs, message", [
    (dict(torque_model="magic"), r"^torque_model: got 'magic', must be one of 'physical', "
                                 r"'catalogue'$"),
    (dict(delta_t=2000), r"^delta_t: got 2000\.0 K, must be a finite number >= -1000 and "
                         r"<= 1000$"),
    # 0 means none; above 0 a backlash or repeatability starts at 1 nm
    (dict(backlash=1e-12), r"^backlash: got 1e-12 m, .*\(0, or at least 1e-09\)$"),
    (dict(repeatability=-1e-6), r"^repeatability: got -1e-06 m"),
    (dict(static_safety=0.05), r"^static_safety: got 0\.05, must be a finite number >= 0\.1"),
    (dict(servo_bandwidth=0), r"^servo_bandwidth: got 0\.0 Hz, must be a finite number "
                              r">= 0\.001"),
    (dict(reliability=1.0), r"^reliability: got 1\.0, must be a finite number > 0 and <= 0\.99"),
])
def test_more_bad_requirements_are_named(kwargs, message):
    with pytest.raises(InputError, match=message):
        Requirements(**kwargs)


def test_a_reliability_must_be_one_the_life_table_lists():
    """ISO 281 / HIWIN a1: 90 % 1.00, 95 % 0.63, 96 % 0.53, 97 % 0.44, 98 % 0.33, 99 % 0.21;
    those are accepted, a value between them is refused with the list."""
    for r in (0.90, 0.95, 0.96, 0.97, 0.98, 0.99):
        assert Requirements(reliability=r).reliability == r
    with pytest.raises(UnknownNameError) as e:
        Requirements(reliability=0.925)
    assert e.value.parameter == "reliability"
    assert set(e.value.choices) >= {0.9, 0.95, 0.99}


def test_requirements_leave_checks_out_by_default_and_allow_zero_backlash():
    """The defaults leave the life, accuracy, backlash and resolution checks out (None); a
    required backlash of exactly 0 is a requirement (a zero-backlash nut), not 'none'."""
    r = Requirements()
    assert (r.life_hours, r.accuracy, r.backlash, r.resolution, r.servo_bandwidth) == (None,) * 5
    assert (r.load_factor, r.reliability, r.torque_model) == (1.2, 0.90, "physical")
    assert Requirements(backlash=0.0).backlash == 0.0
    assert Requirements(backlash=1e-9).backlash == 1e-9
