"""The sizing, declared once: every quantity and check of an axis, and how to evaluate them.

:func:`declare` states the whole sizing in one place: each quantity (its key, which is the JSON
key and the workbook's defined name, its unit kind, what it is, and the kernel and inputs it
is computed from) and each check (value, limit and the declared sense of
:data:`CHECK_DECLARATIONS`), with the branches that leave a quantity out (a thread screw has no
rating life, an axis without a motor no drive checks). It runs on an *evaluation*, which says
what the inputs are and what to do with each quantity and check:

* :class:`leadscrew.evaluations.DesignEvaluation` evaluates one design in floats:
  :func:`leadscrew.sizing.size_axis`.
* :class:`leadscrew.evaluations.Candidates` evaluates numpy arrays over every screened
  candidate (screw × support pair × spans): :func:`leadscrew.selection.screen`.
* :class:`leadscrew.excel.cells.Cells` writes the workbook's Calculation sheet (a section for each
  ``ev.sheet``, a sub-heading for each ``ev.section``), each quantity a named cell whose
  formula is the kernel written with cell names (:mod:`leadscrew.excel`).

What an evaluation must give is one interface, :class:`leadscrew.evaluations.Evaluation`:
each of its methods says what it takes and returns and how each of the three gives it.

:func:`declare` is split by the workbook's sections and sub-headings, one function each
(``_thrust``, ``_column_buckling``, ``_critical_speed``, ``_life``, ``_drive`` ...), each
naming its sources; it calls them in the order of the workbook's cells, and what one section
computes for a later one is its return value, passed on as an argument.

All three run the same declaration through the same kernels (:mod:`leadscrew.formula`), so a
candidate's margins and the workbook's cells are those of the report by construction, and a
new quantity or check is written once, here (README, developer section).

Inputs are named ``group.field`` (``screw.lead``, ``installation.speed_span``) after the
dataclasses of a design (:class:`leadscrew.sizing.Design`); a few values of a screw that come
from a table or a property (its material's modulus, its efficiencies, its accuracy class's
lead deviation) are *derived inputs* (:data:`DERIVED`), evaluated per screw.
"""

from .accuracy import elastic, lead_deviation, thermal, travel_variation, worst_case_varied
from .backlash import FLANKS, drag, effective_backlash, flank_sign, lost, \
    preload_coefficient, preload_limit
from .data import material
from .drive import inertia_at_motor, inertia_ratio, motor_speed, \
    phase_energy, phase_power, phase_torque, regenerated, total_inertia, \
    screw_inertia as cylinder_inertia
from .formula import absolute, both, either, formula, largest, maximum, minimum, peak_abs, pi, sin, \
    where
from .life import (basis_travel, equivalent_all_phase, equivalent_per_direction, life,
                   life_distance_kernel, life_hours_kernel, preloaded_load_kernel,
                   rating_on_revolution_basis, rating_on_revolutions, required_rating,
                   revolutions_in, time_mean)
from .nuts import bearing_area, nut_limits, pressure, pressure_limit, pv, pv_limit_load, \
    sliding_velocity_kernel
from .motion import cycle_time, time_rms
from .resolution import resolution, windup_motion
from .speed import allowable, beam_constant, dn, loaded_whirl, screw_speed_kernel, whirl
from .stiffness import in_series, least_shaft, lost_motion, natural_frequency_kernel, \
    spring_mass
from .supports import convention_used, end_supports
from .thrust import ARTICLE_BUCKLING_CONSTANT, column_load, euler_constant, \
    permissible_column_load, root_load, static_safety
from .speed import ARTICLE_SPEED_CONSTANT
from .threads import holding
from .units import g as GRAVITY

__all__ = ["CHECK_DECLARATIONS", "DERIVED", "declare"]

#: Every check a sizing can have, in the report's order: (key, name, sense). 'max': the
#: value must not exceed the limit; 'min': it must reach it.
CHECK_DECLARATIONS = (
    ("buckling", "column buckling", "max"),
    ("root_section", "root section stress", "max"),
    ("critical_speed", "critical speed", "max"),
    ("dn_limit", "ball nut DN limit", "max"),
    ("static_safety", "static safety factor", "min"),
    ("life", "rating life", "min"),
    ("preload", "preload within limit", "max"),
    ("preload_lift_off", "preload kept under the peak load", "max"),
    ("nut_rating", "nut load rating", "max"),
    ("nut_pressure", "nut bearing pressure", "max"),
    ("nut_pv", "nut PV (pressure × sliding speed)", "max"),
    ("holding", "brake torque to hold", "max"),
    ("backlash", "backlash (effective)", "max"),
    ("accuracy", "positioning accuracy", "max"),
    ("natural_frequency", "axial natural frequency", "min"),
    ("peak_torque", "motor peak torque", "max"),
    ("rms_torque", "motor RMS torque", "max"),
    ("motor_speed", "motor speed", "max"),
    ("inertia_ratio", "inertia ratio", "max"),
    ("resolution", "resolution", "max"),
)
SENSE = {key: sense for key, _, sense in CHECK_DECLARATIONS}
#: each check's place in the report's order
ORDER = {key: j for j, (key, _, _) in enumerate(CHECK_DECLARATIONS)}


@formula
def _required_static_rating(peak_force, static_safety):
    """Static rating C0a the required static safety factor needs at the peak force [N]."""
    return peak_force * static_safety


@formula
def _ratio(numerator, denominator):
    return numerator / denominator


@formula
def phase_screw_speed(distance, time, lead):
    """Mean screw speed of a phase [rad/s] (0 for a dwell)."""
    return distance / maximum(time, 1e-300) * 2 * pi / lead


@formula
def axis_weight(mass, angle):
    """Weight component along the screw, |m·g·sin θ| [N]: what a brake holds."""
    return absolute(mass * GRAVITY * sin(angle))


def _accuracy_deviation(screw, stroke):
    """ep of the screw's accuracy class over the stroke; None without a class."""
    if screw.accuracy_grade is None:
        return None
    return lead_deviation(stroke, screw.accuracy_grade, screw.accuracy_standard)


def _travel_variation(screw, stroke):
    """vu of the screw's accuracy class over the stroke; None without a class."""
    if screw.accuracy_grade is None:
        return None
    return travel_variation(stroke, screw.accuracy_grade, screw.accuracy_standard)


def _preload_limit(screw, stroke):
    """The preload limit of the method, a fraction of the rating on the ISO basis."""
    if screw.kind != "ball" or not screw.preload > 0:
        return None
    return preload_limit(rating_on_revolution_basis(screw.dynamic_rating, screw.lead,
                                                    screw.rating_basis), screw.preload_method)


def _nut_limit(key):
    def limit(screw, stroke):
        if screw.kind == "ball" or screw.nut_material is None:
            return None
        return nut_limits(screw.nut_material)[key]
    return limit


def _inertia(screw, stroke):
    """The screw's inertia: given, or a solid cylinder of the nominal diameter and length."""
    if screw.inertia is not None:
        return screw.inertia
    return cylinder_inertia(screw.nominal_diameter, screw.length,
                            material(screw.material)["density"])


#: Values of a screw that come from a table or from the screw's properties, by name:
#: ``f(screw, stroke)``; None where the screw has none (no accuracy class ...).
DERIVED = {
    "modulus": lambda s, _: material(s.material)["modulus"],
    "density": lambda s, _: material(s.material)["density"],
    "expansion": lambda s, _: material(s.material)["expansion"],
    "shear_modulus": lambda s, _: material(s.material)["shear_modulus"],
    "efficiency": lambda s, _: s.forward_efficiency,
    "back_efficiency": lambda s, _: s.backward_efficiency,
    "lead_deviation": _accuracy_deviation,
    "travel_variation": _travel_variation,
    "mean_diameter": lambda s, _: s.mean_diameter,
    "nut_allowable_pressure": _nut_limit("allowable_pressure"),
    "nut_pv_limit": _nut_limit("pv_limit"),
    "preload_limit": _preload_limit,
    "inertia": _inertia,
}


def declare(ev):
    """Every quantity and check of a sizing, on the evaluation ``ev`` (an
    :class:`leadscrew.evaluations.Evaluation`: :class:`~leadscrew.evaluations.DesignEvaluation`,
    :class:`~leadscrew.evaluations.Candidates` or the workbook's
    :class:`~leadscrew.excel.cells.Cells`), section by section in the workbook's order.

    ``ev.quantity`` is a result of the sizing (the report lists it); ``ev.step`` an
    intermediate the workbook shows in its own cell; ``ev.check`` a check of
    :data:`CHECK_DECLARATIONS`. ``ev.sheet`` and ``ev.section`` place what follows in the
    workbook and mean nothing to the other evaluations. Branches that leave quantities out go
    through ``ev.only`` (per candidate in the screen) or ``ev.any``/``ev.given`` (the same for
    every candidate); no plain ``if`` on a computed value.

    Each section is a function of its own (``_thrust``, ``_column_buckling`` ...) that reads its
    inputs from ``ev`` and takes what an earlier section computed as arguments; the order
    below is the order of the workbook's cells (a derived input's cells are written where it
    is first asked for).

    References
    ----------
    .. [1] Machine Design (2009), "Choosing the Best Lead Screw for a Linear Motion Application".
    .. [2] THK General Catalog, Ball Screw, "Selecting a ball screw" (procedure and example).
    .. [3] HIWIN Ball Screws Technical Information, design procedure.
    """
    _duty_cycle(ev)
    # the Thrust section: thrust, material, column buckling, efficiency, holding, stiffness
    peak = _thrust(ev)
    E = _material(ev)
    f_speed, K_buckling = _column_buckling(ev, peak, E)
    _root_section(ev, peak)
    _static_safety(ev, peak)
    eta, eta2, preload_T = _efficiency(ev)
    _holding_and_backlash(ev, eta2)
    stiff, k_axis = _stiffness(ev, peak, E)
    # the Speed section
    w_max = _critical_speed(ev, peak, E, f_speed, K_buckling)
    _dn_limit(ev, w_max)
    # the nut: a ball nut's life (the Life section), a thread nut's rating and flanks (Nut)
    _life(ev, peak)
    _nut_rating(ev, peak)
    _nut(ev, peak, w_max)
    _accuracy(ev, peak, stiff, k_axis)
    if not ev.has("motor"):
        return
    # the Drive section
    peak_torque = _drive(ev, eta, eta2, preload_T)
    _resolution(ev)
    _windup(ev, peak_torque)


def _duty_cycle(ev):
    """The Phases sheet: the cycle time of the duty cycle (the phase table is the
    evaluation's).

    Sources: THK, selection example "high-speed transfer equipment" (the phases of a round
    trip) (:mod:`leadscrew.motion`)."""
    ev.sheet("Phases")
    ev.quantity("cycle_time", "time", "round-trip time with dwells",
                cycle_time(ev.phase("time")))


def _thrust(ev):
    """The Calculation sheet's Thrust section, its head: the peak and the RMS (continuous)
    thrust of the cycle and their ratio. Returns the peak force.

    Sources: Machine Design (2009), section Thrust; THK, "Selecting a ball screw" (axial
    loads per phase)."""
    F, t = ev.phase("force"), ev.phase("time")
    q = ev.quantity
    ev.sheet("Thrust", "Peak and continuous thrust, column buckling, root section, static "
             "safety")
    peak = q("peak_force", "force", "largest axial force of the cycle", peak_abs(F))
    rms = q("rms_force", "force", "RMS (continuous) axial force over the cycle",
            time_rms(F, t))
    if ev.any(rms > 0):                       # no ratio to a cycle without force
        q("peak_to_rms", "ratio", "peak / continuous thrust", _ratio(peak, rms))
    return peak


def _material(ev):
    """The Material sub-heading (Thrust section): the screw material's modulus (the workbook
    looks the material's properties up on Tables). Returns it.

    Sources: ``data/materials.csv`` (:func:`leadscrew.data.material`)."""
    ev.section("Material")
    return ev.value("screw.modulus")


def _column_buckling(ev, peak, E):
    """The Column buckling sub-heading (Thrust section): the convention and the end-fixity
    factors, the buckling constant and the permissible column load of the buckling length,
    checked against the peak force ``peak``; ``E`` is the screw's modulus. Returns the
    critical-speed fixity factor and the buckling constant, for the speed.

    Sources: Machine Design (2009), section Thrust (the article's constant and factors);
    Timoshenko & Gere, Theory of Elastic Stability (Euler); THK, "Permissible axial load"
    (:mod:`leadscrew.thrust`, :mod:`leadscrew.supports`)."""
    v, step = ev.value, ev.step
    d = v("screw.root_diameter")
    article = ev.text("installation.form") == "article"
    ev.section("Column buckling")
    step("convention_used", "text", "factor set used (Euler form: exact theory for 'article')",
         convention_used(ev.text("installation.form"), ev.text("installation.convention")))
    f_buckling = step("fixity_buckling", "ratio", "end-fixity factor, buckling (Tables)",
                      ev.fixity("buckling_supports", "buckling"))
    f_speed = step("fixity_critical_speed", "ratio", "end-fixity factor, critical speed "
                   "(Tables)", ev.fixity("speed_supports", "critical_speed"))
    K_buckling = step("buckling_constant", "stress", "buckling constant K (article: 14.03e6 "
                      "psi; Euler: π³E/64)", where(article, ARTICLE_BUCKLING_CONSTANT,
                                                   euler_constant(E)))
    safety = v("installation.buckling_safety")
    Pb = ev.quantity("buckling_load", "force", "permissible compressive load (buckling, with "
                     "safety)", permissible_column_load(K_buckling, f_buckling, d,
                                                        v("installation.buckling_length"),
                                                        safety))
    ev.check("buckling", peak, Pb, "force", lambda: (
        f"{ev.text('installation.form')} form, {ev.text('installation.convention')} factors, "
        f"{end_supports(ev.text('installation.buckling_supports'))}, S = {safety:g}"))
    return f_speed, K_buckling


def _root_section(ev, peak):
    """The root section's permissible load at the allowable stress, checked against the peak
    force ``peak`` (under the Column buckling sub-heading).

    Sources: THK, "Permissible tensile/compressive load" (:func:`leadscrew.thrust.root_load`)."""
    stress = ev.value("requirements.allowable_stress")
    P2 = ev.quantity("root_section_load", "force", "permissible load of the root section",
                     root_load(stress, ev.value("screw.root_diameter")))
    ev.check("root_section", peak, P2, "force", lambda: f"σ = {stress / 1e6:g} MPa")


def _static_safety(ev, peak):
    """A ball screw's static safety factor C0a / Fmax at the peak force ``peak``, checked
    against the required one, and the static rating that one needs (under the Column
    buckling sub-heading).

    Sources: THK, "Static safety factor"; ISO 3408-5 (:func:`leadscrew.thrust.static_safety`)."""
    v, q = ev.value, ev.quantity
    with ev.only(ev.text("screw.kind") == "ball") as on:
        if on:
            need = v("requirements.static_safety")
            fs = q("static_safety", "ratio", "static safety factor C0a / Fmax",
                   static_safety(v("screw.static_rating"), peak))
            ev.check("static_safety", fs, need, "ratio", "THK: >= 2 smooth, >= 5 with impact")
            q("required_static_rating", "force", "static rating the required static safety "
              "needs", _required_static_rating(peak, need))


def _efficiency(ev):
    """The Efficiency sub-heading (Thrust section): the forward and backward efficiencies of
    the screw and the preload's drag torque. Returns (forward efficiency, backward efficiency,
    preload torque), for the holding and the drive.

    Sources: THK, "Lead angle and efficiency"; Shigley's, power screws
    (:mod:`leadscrew.threads`); HIWIN, preload torque (:func:`leadscrew.backlash.drag`)."""
    v = ev.value
    ev.section("Efficiency")
    eta = ev.quantity("efficiency", "ratio", "forward efficiency of the screw",
                      v("screw.efficiency"))
    eta2 = ev.step("back_efficiency", "ratio", "backward efficiency η2 (given, or from the "
                   "lead angle and friction; <= 0: self-locking)", v("screw.back_efficiency"))
    preload = v("screw.preload")
    preload_T = ev.quantity("preload_torque", "torque", "preload drag torque",
                            where(preload > 0, drag(preload, v("screw.lead"),
                                                    preload_coefficient(eta, eta2)), 0.0))
    return eta, eta2, preload_T


def _holding_and_backlash(ev, eta2):
    """The Holding, backlash, stiffness sub-heading (Thrust section), first part: whether the
    load keeps the nut on one flank and the backlash the axis then sees, the brake torque that
    holds a vertical or inclined axis (``eta2``: the backward efficiency; self-locking at
    <= 0), and the backlash check.

    Sources: Machine Design (2009), section Backlash; ISO 230-2 (reversal value)
    (:mod:`leadscrew.backlash`); THK, "Lead angle and efficiency" (reverse efficiency,
    :func:`leadscrew.threads.holding`)."""
    v, q, step, check = ev.value, ev.quantity, ev.step, ev.check
    F, direction = ev.phase("force"), ev.phase("direction")
    ev.section("Holding, backlash, stiffness")
    sign = step("flank_sign", "ratio", "+1 / -1: every moving-phase force keeps one flank; 0: "
                "the load reverses", flank_sign(F, direction ** 2))
    held = q("flank_held", "text", "does the load keep the nut on one flank?",
             ev.pick(FLANKS, sign + 1))
    backlash = step("backlash_effective", "small_length", "backlash the axis sees (0 when the "
                    "load keeps one flank)", effective_backlash(sign, v("screw.backlash")))
    if ev.any(ev.text("axis.orientation") != "horizontal"):
        locks = eta2 <= 0      # the load cannot drive the screw back (η2 <= 0)
        q("self_locking", "text", "holds the load without a brake",
          ev.choose(locks, "yes", "no"))
        weight = step("axis_weight", "force", "weight along the screw the brake holds",
                      axis_weight(v("axis.mass"), v("axis.angle")))
        Th = q("holding_torque", "torque", "brake torque to hold the load at the screw",
               holding(weight, v("screw.lead"), eta2, 1))
        check("holding", Th, None, "torque",
              lambda: "self-locking" if locks else "back-drives: a brake is needed")
    if ev.given("requirements.backlash"):
        check("backlash", backlash, v("requirements.backlash"), "small_length",
              lambda: "load keeps one flank" if held != "none" else "load reverses on the nut")


def _stiffness(ev, peak, E):
    """The Holding, backlash, stiffness sub-heading, second part: the least shaft stiffness over
    the nut's travel, the axial stiffness with the nut and the bearings in series, its lost
    motion under the peak force ``peak``, and the axial natural frequency against the servo
    bandwidth; ``E`` is the screw's modulus. Returns (whether a nut or bearing stiffness is
    given, the axial stiffness or None), for the accuracy.

    Sources: THK, "Axial rigidity of the screw shaft"; HIWIN, stiffness of the screw shaft;
    Thomson & Dahleh, Theory of Vibration (Rayleigh) (:mod:`leadscrew.stiffness`)."""
    v, q = ev.value, ev.quantity
    d, mass = v("screw.root_diameter"), v("axis.mass")
    stroke = v("profile.stroke")
    span = v("installation.speed_span")
    k_nut, k_bearing = v("screw.nut_stiffness"), v("installation.bearing_stiffness")
    stiff = either(ev.known(k_nut), ev.known(k_bearing))
    k_axis = None
    # the nut travels [far - stroke, far] from the fixed bearing; both ends hold it axially
    # when the supports are fixed-fixed (the least stiffness is then nearest mid-span)
    far = minimum(v("installation.buckling_length"), span)
    near = maximum(far - stroke, 0.0)
    both_held = ev.text("installation.buckling_supports") == "fixed-fixed"
    bandwidth = ev.given("requirements.servo_bandwidth")
    k_shaft = None
    with ev.only(either(stiff, bandwidth)) as on:
        if on:
            k_shaft = ev.step("shaft_stiffness", "stiffness", "least shaft stiffness over the "
                              "nut travel (A·E/x; fixed-fixed A·E·L/(x·(L − x)))",
                              least_shaft(E, d, near, far, span, both_held))
    with ev.only(stiff) as on:
        if on:
            k = where(ev.known(k_nut), in_series(k_shaft, ev.fill(k_nut, 1.0)), k_shaft)
            k = where(ev.known(k_bearing), in_series(k, ev.fill(k_bearing, 1.0)), k)
            k_axis = q("axial_stiffness", "stiffness", "axial stiffness: shaft, nut, bearings "
                       "in series", k)
            q("axial_lost_motion", "small_length", "lost motion from the axial stiffness "
              "under the peak force, F/k", lost_motion(peak, k_axis))
    if bandwidth:
        k_f = where(stiff, ev.fill(k_axis, 1.0), k_shaft)
        f_n = q("natural_frequency", "frequency", "first axial natural frequency: the moving "
                "mass and a third of the shaft's on the axial stiffness (shaft alone when no "
                "nut or bearing stiffness is given: an upper bound)",
                natural_frequency_kernel(k_f, mass, spring_mass(
                    v("screw.density"), d, where(both_held, span, far))))
        ev.check("natural_frequency", f_n, v("requirements.servo_bandwidth"), "frequency",
                 lambda: "Rayleigh, m + m_s/3" + ("" if stiff else "; shaft alone (upper "
                                                                   "bound)"))
    return stiff, k_axis


def _critical_speed(ev, peak, E, f_speed, K_buckling):
    """The Speed section: the top screw speed against the critical (whirl) speed with its
    margin, and under the peak force ``peak`` (compressive) when the installation applies it
    and the speed span has a buckling factor; ``E`` is the screw's modulus, ``f_speed`` the
    critical-speed fixity factor and ``K_buckling`` the buckling constant of the column
    buckling. Returns the top screw speed, for the DN limit and the nut.

    Sources: Machine Design (2009), section Speed; Machinery's Handbook, "Critical speeds of
    shafts"; Timoshenko, Young & Weaver and Bokaian (whirl under axial load)
    (:mod:`leadscrew.speed`)."""
    v, q, step = ev.value, ev.quantity, ev.step
    lead, d = v("screw.lead"), v("screw.root_diameter")
    article = ev.text("installation.form") == "article"
    ev.sheet("Speed", "Screw speed against the critical (whirl) speed and the ball-nut DN "
             "limit")
    w_max = q("max_screw_speed", "speed", "highest screw speed",
              screw_speed_kernel(largest(ev.phase("max_speed")), lead))
    K_speed = step("speed_constant", "ratio", "critical-speed constant K [(rad/s)·m] (article: "
                   "4.76e6 rpm·in)", where(article, ARTICLE_SPEED_CONSTANT,
                                           beam_constant(E, v("screw.density"))))
    margin_ = v("installation.speed_margin")
    span = v("installation.speed_span")
    Nc = q("critical_speed", "speed", "first critical speed (no margin)",
           whirl(K_speed, f_speed, d, span))
    N_ok = q("allowable_speed", "speed", "critical speed × margin", allowable(Nc, margin_))
    # P_cr theoretical (no safety factor), of the speed span and its supports
    factor = step("fixity_buckling_speed_span", "ratio", "end-fixity factor for buckling of the "
                  "speed supports (Tables; n/a: none)",
                  ev.fixity("speed_supports", "buckling", missing=True))
    has_factor = ev.known(factor)
    Pcr = None
    with ev.only(has_factor, otherwise="n/a: no buckling factor for the speed supports") as on:
        if on:
            Pcr = q("speed_span_buckling_load", "force", "theoretical buckling load of the "
                    "speed span with the speed supports (no safety factor), P_cr",
                    column_load(K_buckling, factor, d, span))
    below = both(has_factor, peak < ev.fill(Pcr, 0.0))
    Nc_loaded = None
    with ev.only(below, otherwise=lambda: where(
            has_factor, "n/a: the peak force is not below P_cr", Pcr)) as on:
        if on:
            Nc_loaded = q("critical_speed_loaded", "speed", "critical speed under the peak "
                          "force (compressive), N_c·√(1 − F/P_cr)",
                          loaded_whirl(Nc, peak, ev.fill(Pcr, 1.0)))

    def why():                 # the report's words for a critical speed not taken under load
        if ev.all(has_factor):
            return (f"the peak force {peak:.6g} N is not below P_cr = {Pcr:.6g} N of the "
                    "speed span")
        return (f"convention {ev.text('installation.convention_used')!r} gives no buckling "
                f"factor for {end_supports(ev.text('installation.speed_supports'))} supports")

    if not ev.all(below):
        ev.note("critical_speed", lambda: "; under axial load not given: " + why())
    on_whirl = ev.flag("installation.axial_load_on_whirl")
    limit = step("critical_speed_limit", "speed", "limit of the critical-speed check: "
                 "margin·N_c, or the lower of it and margin·N_c,loaded when the installation "
                 "applies the axial load",
                 where(both(on_whirl, below),
                       minimum(N_ok, allowable(ev.fill(Nc_loaded, 0.0), margin_)), N_ok))

    def basis():
        pct = f"{margin_:.0%}"
        sup = end_supports(ev.text("installation.speed_supports"))
        if not on_whirl:
            return f"{pct} of N_c, {sup}"
        if below:
            return f"{pct} of the lower of N_c and N_c under {peak:.4g} N, {sup}"
        return f"{pct} of N_c, {sup} (axial load not applied: {why()})"

    ev.check("critical_speed", w_max, limit, "speed", basis)
    return w_max


def _dn_limit(ev, w_max):
    """A ball nut's recirculation (DN) speed limit, checked against the top screw speed
    ``w_max`` (in the Speed section).

    Sources: THK, "DN value"; HIWIN, speed limits of ball nuts (:func:`leadscrew.speed.dn`)."""
    v = ev.value
    with ev.only(ev.text("screw.kind") == "ball") as on:
        if on:
            dn_speed = ev.quantity("dn_speed", "speed", "ball recirculation (DN) speed limit",
                                   dn(v("screw.dn_limit"), v("screw.ball_center_diameter")))
            ev.check("dn_limit", w_max, dn_speed, "speed",
                     lambda: f"DN = {v('screw.dn_limit'):g} mm·rpm")


def _life(ev, peak):
    """The Life section of a ball nut: the equivalent load of the duty cycle (a preloaded nut's
    phase loads with the preload), the rating on the ISO basis, the rating life in
    revolutions, hours and travel against the required life, the dynamic rating that one
    needs, the preload against its limit, and the peak force ``peak`` against the load that
    lifts the preload off (past it the relieved nut half separates and the backlash returns).

    Sources: ISO 3408-5 (ratings, life, reliability factor); THK, "Service life"; HIWIN
    §3.7.2, formulas F 3.7 (a preloaded nut) (:mod:`leadscrew.life`); HIWIN Ball Screws
    Technical Information, preload: the external load 2^(3/2)·F_pr at which a double-nut
    preload is lost, from Hertz contact (deflection ∝ load^(2/3): the loaded half at twice
    the preload's deflection carries 2^(3/2)·F_pr when the other is unloaded;
    :func:`leadscrew.backlash.preload_lost_load`)."""
    v, q, step, check = ev.value, ev.quantity, ev.step, ev.check
    t, dist = ev.phase("time"), ev.phase("distance")
    per = ev.per_phase
    lead = v("screw.lead")
    preload = v("screw.preload")
    with ev.only(ev.text("screw.kind") == "ball") as on:
        if on:
            ev.sheet("Life", "Equivalent load and rating life (ISO 3408-5)")
            a1 = step("reliability_factor", "ratio", "reliability factor a1 (Tables)",
                      ev.lookup("reliability_factor"))
            # a preloaded nut: each phase loads the nut half it presses on by more than the
            # phase force while the preload holds (HIWIN F 3.7; leadscrew.life)
            loaded = ev.phase_column("Fb", lambda p: where(
                per(preload) > 0, preloaded_load_kernel(p["force"], where(per(preload) > 0,
                                                                          per(preload), 1.0)),
                p["force"]))
            method = ev.text("requirements.equivalent_load_method")
            Fm = q("equivalent_load", "force",
                   f"equivalent load ({ev.static('requirements.equivalent_load_method')}"
                   f"{', preload included' if ev.any(preload > 0) else ''})",
                   where(method == "per-direction", equivalent_per_direction(loaded, dist),
                         equivalent_all_phase(loaded, dist)))
            fw = v("requirements.load_factor")
            basis = step("rating_basis_travel", "length", "travel of the rating's basis: "
                         "10⁶ of it (one lead: 10⁶ revolutions, ISO 3408-5)",
                         basis_travel(ev.text("screw.rating_basis"), lead))
            Ca = q("dynamic_rating_iso", "force", "dynamic rating on the ISO basis of 10⁶ "
                   "revolutions, C·(basis travel / lead)^(1/3)",
                   rating_on_revolutions(v("screw.dynamic_rating"), lead, basis))
            L = q("life_revolutions", "revolutions", "rating life in revolutions",
                  life(Ca, fw, Fm, a1))
            w_phase = ev.phase_column("w", lambda p: phase_screw_speed(
                p["distance"], p["time"], per(lead)))
            n_mean = q("mean_screw_speed", "speed", "time-mean screw speed",
                       time_mean(w_phase, t))
            Lh = q("life_hours", "hours", "rating life in hours", life_hours_kernel(L, n_mean))
            q("life_distance", "distance", "rating life as travel", life_distance_kernel(L, lead))
            if ev.given("requirements.life_hours"):
                hours = v("requirements.life_hours")
                check("life", Lh, hours, "hours", lambda: f"ISO 3408-5, fw = {fw:g}")
                q("required_dynamic_rating", "force", "dynamic rating the required life needs",
                  required_rating(Fm, revolutions_in(hours, n_mean), fw, a1))
            with ev.only(preload > 0) as on:
                if on:
                    check("preload", preload, v("screw.preload_limit"), "force",
                          lambda: ev.text("screw.preload_method"))
                    F_lost = q("preload_lost_load", "force", "axial load that unloads the "
                               "relieved nut half, 2^(3/2)·preload (past it the backlash "
                               "returns)", lost(preload))
                    check("preload_lift_off", peak, F_lost, "force",
                          lambda: "HIWIN: preload lost at 2^(3/2)·F_pr")


def _nut_rating(ev, peak):
    """A thread nut's load rating, where one is given, checked against the peak force
    ``peak`` (no cell of its own: the Checks sheet shows it).

    Sources: the nut maker's rating (:attr:`leadscrew.inputs.Screw.nut_rating`)."""
    v = ev.value
    thread = ev.text("screw.kind") != "ball"
    with ev.only(both(thread, ev.known(v("screw.nut_rating")))) as on:
        if on:
            ev.check("nut_rating", peak, v("screw.nut_rating"), "force",
                     lambda: ev.text("screw.nut_material") or "nut rating")


def _nut(ev, peak, w_max):
    """The Nut section of a thread nut of given length: the flank area, the bearing pressure
    at the peak force ``peak``, the sliding speed at the top screw speed ``w_max``, PV, each
    against the nut material's limit and the largest force that limit takes.

    Sources: Shigley's, sec. 8-2 (the unrolled thread, bearing pressure); Thomson Linear,
    "Pressure velocity (PV)" (:mod:`leadscrew.nuts`)."""
    v, q, check = ev.value, ev.quantity, ev.check
    lead = v("screw.lead")
    thread = ev.text("screw.kind") != "ball"
    nut_length = v("screw.nut_length")
    with ev.only(both(thread, ev.known(nut_length))) as on:
        if on:
            ev.sheet("Nut", "A plastic or bronze nut: bearing pressure on the flanks and PV "
                     "(pressure × sliding speed) against the nut material's limits")
            d_m = v("screw.mean_diameter")
            area = q("nut_bearing_area", "area", "flank area carrying the load, π·d_m·h·n_t",
                     bearing_area(v("screw.nominal_diameter"), d_m, nut_length, lead,
                                  v("screw.starts")))
            p_nut = q("nut_pressure", "stress", "bearing pressure at the peak force",
                      pressure(peak, area))
            sliding = q("nut_sliding_speed", "linear_speed", "sliding speed on the flanks at "
                        "the top screw speed", sliding_velocity_kernel(w_max, lead, d_m))
            pv_nut = q("nut_pv", "pv", "PV at the peak force and the top speed",
                       pv(p_nut, sliding))
            p_allowed = v("screw.nut_allowable_pressure")
            with ev.only(ev.known(p_allowed)) as on:
                if on:
                    q("nut_pressure_load", "force", "largest force the allowable pressure "
                      "takes", pressure_limit(p_allowed, area))
                    check("nut_pressure", p_nut, p_allowed, "stress",
                          lambda: f"{ev.text('screw.nut_material')} nut")
            pv_allowed = v("screw.nut_pv_limit")
            with ev.only(ev.known(pv_allowed)) as on:
                if on:
                    q("nut_pv_load", "force", "largest force the PV limit takes at the top "
                      "speed", pv_limit_load(pv_allowed, area, sliding))
                    check("nut_pv", pv_nut, pv_allowed, "pv",
                          lambda: f"{ev.text('screw.nut_material')} nut")


def _accuracy(ev, peak, stiff, k_axis):
    """The Accuracy section, where an accuracy is required and the screw's class is found: the
    positioning error budget at the end of the stroke (lead deviation, travel variation,
    thermal growth, and the elastic lost motion at the peak force ``peak`` on the axial
    stiffness ``k_axis``, none unless ``stiff``), worst case, against the requirement.

    Sources: ISO 3408-3 (ep, vu); THK, "Accuracy of the Ball Screw"; HIWIN §3.5.3, thermal
    expansion; ISO 230-2 (:mod:`leadscrew.accuracy`)."""
    v, q = ev.value, ev.quantity
    if ev.given("requirements.accuracy"):
        ev.sheet("Accuracy", "Positioning error budget at the end of the stroke (the terms "
                 "grow along the travel); the class is looked up on Tables")
        ep = v("screw.lead_deviation")
        with ev.only(ev.known(ep)) as on:
            if on:
                lead_dev = q("lead_deviation", "small_length", "cumulative lead deviation at "
                             "the end of the stroke (class limit ep)", ep)
                vu = q("travel_variation", "small_length", "travel variation vu about the "
                       "mean travel line (0 for a transport class)", v("screw.travel_variation"))
                growth = q("thermal_growth", "small_length", "thermal growth of the screw "
                           "over the stroke, α·ΔT·stroke",
                           thermal(v("screw.expansion"), v("requirements.delta_t"),
                                   v("profile.stroke")))
                deflection = q("elastic_deflection", "small_length", "elastic lost motion at "
                               "the peak force, F/k (0 without an axial stiffness)",
                               where(stiff, elastic(peak, ev.fill(k_axis, 1.0)), 0.0))
                worst = q("positioning_error", "small_length", "worst-case positioning error "
                          "over the stroke, |lead| + |variation| + |thermal| + |elastic|",
                          worst_case_varied(lead_dev, vu, growth, deflection))
                ev.check("accuracy", worst, v("requirements.accuracy"), "small_length",
                         lambda: (f"class {ev.text('screw.accuracy_grade')}, "
                                  f"ΔT = {v('requirements.delta_t'):g} K"))


def _drive(ev, eta, eta2, preload_T):
    """The Drive section of an axis with a motor: the inertias at the motor, the motor's speed,
    torque, power and energy per phase (the phase table's drive columns; ``eta`` and ``eta2``
    the forward and backward efficiencies, ``preload_T`` the preload torque), the peak and RMS
    torque, the top speed and the inertia ratio, each against the motor's. Returns the peak
    motor torque, for the wind-up.

    Sources: THK, "Studying the rotational torque" and the selection example; Shigley's, power
    screws (raising and lowering torque) (:mod:`leadscrew.drive`)."""
    v, q, check = ev.value, ev.quantity, ev.check
    t = ev.phase("time")
    per = ev.per_phase
    lead, mass = v("screw.lead"), v("axis.mass")
    ev.sheet("Drive", "Inertia, motor torque per phase, peak and RMS torque, speed and power")
    gear = v("motor.gear_ratio")
    rotor = v("motor.rotor_inertia")
    Js = q("screw_inertia", "inertia", "screw inertia", v("screw.inertia"))
    J_load = q("load_inertia", "inertia", "inertia at the motor, rotor excluded",
               inertia_at_motor(v("motor.coupling_inertia"), Js, mass, lead, gear))
    J_total = ev.step("total_inertia", "inertia", "total inertia at the motor",
                      total_inertia(rotor, J_load))
    model = q("torque_model", "text", "drive torque model (physical: power flow; catalogue: "
              "THK's procedure)", ev.text("requirements.torque_model"))
    physical = where(model == "physical", 1, 0)
    w_motor = ev.phase_column("wm", lambda p: motor_speed(p["max_speed"], per(lead), gear))
    T = ev.phase_column("T", lambda p: phase_torque(
        p["force"], mass, p["acceleration"], p["direction"], per(lead), per(eta), per(eta2),
        per(preload_T), v("installation.bearing_torque"), gear, v("motor.gear_efficiency"),
        per(J_total), physical))
    P = ev.phase_column("P", lambda p: phase_power(p["T"], p["wm"]))
    Tp = q("peak_torque", "torque", "peak motor torque", peak_abs(T))
    Trms = q("rms_torque", "torque", "RMS motor torque over the cycle", time_rms(T, t))
    wm = q("max_motor_speed", "speed", "highest motor speed", largest(w_motor))
    q("peak_power", "power", "peak motor power", largest(P))
    work = ev.phase_column("E", lambda p: phase_energy(p["T"], p["direction"], p["distance"],
                                                       per(lead), gear))
    regen = q("regenerated_energy", "energy", "energy the load gives back to the drive per "
              "cycle (the braking phases' work at the motor shaft; the motor's own losses "
              "make what reaches the drive less)", regenerated(work))
    q("regeneration", "text", "does the drive take energy back (a braking resistor or the "
      "bus capacitors must absorb it)?", ev.choose(regen > 0, "yes", "no"))
    ev.drive(T, w_motor, J_load)
    no_rotor = not ev.any(rotor > 0)          # no ratio to a rotor of no inertia
    if not no_rotor:
        ratio = q("inertia_ratio", "ratio", "load / rotor inertia", inertia_ratio(J_load, rotor))
    for key, value, limit, kind in (("peak_torque", Tp, "motor.peak_torque", "torque"),
                                    ("rms_torque", Trms, "motor.rated_torque", "torque"),
                                    ("motor_speed", wm, "motor.max_speed", "speed")):
        if ev.given(limit):
            check(key, value, v(limit), kind, "")
    if not no_rotor:
        check("inertia_ratio", ratio, v("motor.inertia_ratio_limit"), "ratio", "")
    return Tp


def _resolution(ev):
    """The linear resolution per count of the motor's encoder (or steps), where one is
    required and the motor's counts are given, against the requirement (in the Drive
    section).

    Sources: Machine Design (2009), section Resolution (:mod:`leadscrew.resolution`)."""
    v = ev.value
    if ev.given("requirements.resolution") and ev.given("motor.counts_per_rev"):
        res = ev.quantity("resolution", "small_length", "linear resolution per count",
                          resolution(v("screw.lead"), v("motor.counts_per_rev"),
                                     v("motor.microsteps"), v("motor.gear_ratio")))
        ev.check("resolution", res, v("requirements.resolution"), "small_length", "")


def _windup(ev, peak_torque):
    """The lost motion from the shaft's wind-up under the peak motor torque ``peak_torque``
    (at the screw: times the gear ratio) over the screw's full length (in the Drive section).

    Sources: Shigley's, eq. 4-35, θ = TL/GJ (:func:`leadscrew.resolution.windup_motion`)."""
    v = ev.value
    ev.quantity("windup_lost_motion", "small_length", "lost motion from shaft wind-up at peak "
                "torque over the full length",
                windup_motion(peak_torque * v("motor.gear_ratio"), v("screw.length"),
                              v("screw.root_diameter"), v("screw.shear_modulus"),
                              v("screw.lead")))
