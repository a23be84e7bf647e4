"""The one declaration of the sizing (leadscrew.model) and its three evaluations.

Each physics added to the declaration reaches the report, the screen and the workbook by
construction; these tests check each against the public function that states it on its own
(an independent path to the same number), and that the three evaluations agree.
"""

from dataclasses import replace

import numpy as np
import pytest

from leadscrew import export
from leadscrew.excel import cells
from leadscrew.excel import calculation
from leadscrew.accuracy import error_budget
from leadscrew.cases import example_cases, load_case
from leadscrew.life import equivalent_load, equivalent_load_preloaded
from leadscrew.motion import phases
from leadscrew.nuts import bearing_pressure, pressure_velocity, sliding_velocity, \
    thread_bearing_area
from leadscrew.selection import CHECKS, screen
from leadscrew.stiffness import minimum_shaft_stiffness, natural_frequency, \
    screw_spring_mass, series_stiffness
from leadscrew.units import inch

KEYS = [k for k, _ in CHECKS]


def case(stem):
    return load_case([p for p in example_cases() if p.stem == stem][0])


def own_candidate(ax):
    """The screen of the case's own screw on its own mounting: one candidate."""
    inst = ax.installation
    return screen(ax, [ax.screw], supports=[(inst.buckling_supports, inst.speed_supports)],
                  spans=[(inst.buckling_length, inst.speed_span)])


def assert_screen_equals_report(ax, rep):
    result = own_candidate(ax)
    for c in rep.checks:
        if c.limit is None:
            continue
        assert result.margins[0, KEYS.index(c.key)] == pytest.approx(c.margin, abs=1e-12), c.key


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.stem)
def test_every_cell_of_the_workbook_equals_the_report(path, tmp_path, monkeypatch):
    """The workbook's cells are the declaration evaluated with formulas; every value they
    compute alongside equals the report's (to 1e-9)."""
    made = []

    class Recording(cells.Cells):
        def __init__(self, axis):
            super().__init__(axis)
            made.append(self)

    monkeypatch.setattr(calculation, "Cells", Recording)
    export.export_case(load_case(path), tmp_path / "book.xlsx")
    assert made
    for evaluation in made:
        assert evaluation.differences == []
        rep = evaluation.report
        written = set(evaluation.axis.names)
        assert set(rep.quantities) <= written          # every quantity of the report
        assert {c.key for c in rep.checks} <= set(evaluation.checks)


def test_preload_raises_the_equivalent_load_and_shortens_the_life():
    """vertical_axis.toml: a 300 N preload; the report's equivalent load is that of the
    phases' loads on the preloaded nut half (life.equivalent_load_preloaded), and the life
    falls by the cube of the load ratio (about 5.7x)."""
    ax = case("vertical_axis").axis()
    rep = ax.design.size()
    table = phases(ax.axis, ax.profile)
    Fm = rep.quantities["equivalent_load"].value
    assert Fm == pytest.approx(equivalent_load_preloaded(table.forces, table.distances, 300.0),
                               rel=1e-12)
    plain = replace(ax.screw, preload=0.0)
    rep0 = ax.design._replace(screw=plain).size()
    assert rep0.quantities["equivalent_load"].value == pytest.approx(
        equivalent_load(table.forces, table.distances), rel=1e-12)
    ratio = rep0.quantities["life_revolutions"].value / rep.quantities["life_revolutions"].value
    assert ratio == pytest.approx((Fm / rep0.quantities["equivalent_load"].value) ** 3,
                                  rel=1e-12)
    assert 5.0 < ratio < 6.5
    assert_screen_equals_report(ax, rep)


def test_a_rating_on_inches_of_travel_is_converted_to_revolutions():
    """The same number as a rating per 10^6 in of travel: the life in revolutions is that of
    10^6 in divided by the lead instead of 10^6 revolutions, (1 in / lead) times the ISO one
    (for the THK case's 40 mm lead: 0.635)."""
    ax = case("thk_transfer").axis()
    rev = ax.design.size()
    on_travel = replace(ax.screw, rating_basis="1e6 in")
    ax2 = replace(ax, screw=on_travel)
    per_inch = ax2.design.size()
    ratio = per_inch.quantities["life_revolutions"].value / \
        rev.quantities["life_revolutions"].value
    assert ratio == pytest.approx(inch / ax.screw.lead, rel=1e-12)
    assert_screen_equals_report(ax2, per_inch)


def test_the_accuracy_budget_includes_the_travel_variation():
    """A JIS C5 screw: the report's positioning error equals error_budget's worst case at the
    end of the stroke, travel variation vu included (two paths to one number)."""
    ax = case("vertical_axis").axis()
    ax = replace(ax, screw=replace(ax.screw, accuracy_grade="C5", accuracy_standard="JIS"))
    rep = ax.design.size()
    vu = rep.quantities["travel_variation"].value
    assert vu > 0
    req = ax.requirements
    budget = error_budget(ax.profile.stroke, "C5", standard="JIS", delta_t=req.delta_t)
    assert rep.quantities["positioning_error"].value == pytest.approx(
        budget.summary()["accuracy (worst case)"], rel=1e-12)
    assert_screen_equals_report(ax, rep)


def test_a_bronze_nut_gets_its_bearing_pressure_and_pv_checked():
    """article_acme.toml: a 1.5-in bronze nut; pressure and PV from the nut functions."""
    ax = case("article_acme").axis()
    rep = ax.design.size()
    s = ax.screw
    area = thread_bearing_area(s.nominal_diameter, s.mean_diameter, s.nut_length, s.lead,
                               s.starts)
    p = bearing_pressure(rep.quantities["peak_force"].value, area)
    v = sliding_velocity(rep.quantities["max_screw_speed"].value, s.lead, s.mean_diameter)
    assert rep.check("nut_pressure").value == pytest.approx(p, rel=1e-12)
    assert rep.check("nut_pv").value == pytest.approx(pressure_velocity(p, v), rel=1e-12)
    assert rep.check("nut_pressure").limit == pytest.approx(5e6)          # bronze, 5 MPa
    assert_screen_equals_report(ax, rep)
    # without a nut length the checks are left out
    bare = replace(ax, screw=replace(s, nut_length=None)).design.size()
    assert {"nut_pressure", "nut_pv"}.isdisjoint(c.key for c in bare.checks)


def test_the_natural_frequency_is_checked_against_the_servo_bandwidth():
    """vertical_axis.toml (40 Hz bandwidth, no nut or bearing stiffness): the shaft's least
    stiffness over the travel with the moving mass and a third of the shaft's."""
    ax = case("vertical_axis").axis()
    rep = ax.design.size()
    s, inst = ax.screw, ax.installation
    far = min(inst.buckling_length, inst.speed_span)
    k = minimum_shaft_stiffness(s.root_diameter, far, inst.buckling_supports,
                                span=inst.speed_span, near=max(far - ax.profile.stroke, 0.0))
    f = natural_frequency(k, ax.axis.mass, screw_spring_mass(s.root_diameter, far))
    ck = rep.check("natural_frequency")
    assert ck.value == pytest.approx(f, rel=1e-12) and ck.limit == 40.0 and ck.sense == "min"
    assert_screen_equals_report(ax, rep)
    # with a nut and bearing stiffness the axial stiffness is the three in series
    stiff = replace(ax, screw=replace(s, nut_stiffness=400e6),
                    installation=replace(inst, bearing_stiffness=600e6))
    rep2 = stiff.design.size()
    assert rep2.quantities["axial_stiffness"].value == pytest.approx(
        series_stiffness(k, 400e6, 600e6), rel=1e-12)
    assert rep2.check("natural_frequency").value < ck.value
    assert_screen_equals_report(stiff, rep2)


def test_the_screen_is_the_report_on_a_grid_of_candidates():
    """Every check of every candidate of a mixed screen (ball and thread screws, two support
    pairs, two spans) equals the report of that candidate."""
    ax = case("teaching").axis()
    result = screen(ax, spans=[(0.3, 0.35), (0.6, 0.7)])
    rng = np.random.default_rng(1)
    for i in rng.choice(result.count, size=12, replace=False):
        if not result.fits[i]:
            continue
        rep = result.report(i)
        for c in rep.checks:
            if c.limit is not None:
                assert result.margins[i, KEYS.index(c.key)] == pytest.approx(c.margin,
                                                                             abs=1e-12)


@pytest.mark.parametrize("stem", ["vertical_axis", "thk_transfer"])
def test_the_energy_the_load_gives_back_per_cycle(stem):
    """Regeneration: the negative work of the motor's phases, Σ min(0, ∫T·ω dt), integrated
    here from each phase's start and end speeds (ω linear in a ramp); bounded by the energy
    the load can give: its drop in height and its kinetic energy on the two stops."""
    ax = case(stem).axis()
    rep = ax.design.size()
    lead, gear = ax.screw.lead, ax.motor.gear_ratio
    work = []
    for p, T in zip(rep.phase_table, rep.drive.torque):
        omega_dt = (p.speed_start + p.speed_end) / 2 * p.time * 2 * np.pi / lead * gear
        work.append(T * omega_dt)
    regen = -sum(w for w in work if w < 0)
    assert rep.quantities["regenerated_energy"].value == pytest.approx(regen, rel=1e-9)
    assert rep.quantities["regeneration"].value == ("yes" if regen > 0 else "no")
    m, g = ax.axis.mass, 9.80665
    height = ax.profile.stroke if ax.axis.orientation != "horizontal" else 0.0
    J = rep.quantities["load_inertia"].value + ax.motor.rotor_inertia
    w_max = rep.quantities["max_motor_speed"].value
    assert 0 < regen <= m * g * height + 2 * 0.5 * J * w_max**2
