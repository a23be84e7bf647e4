"""The sizing, declared once: every quantity and check of an axis, and how to evaluate them.

:func:`declare` states the whole sizing in one place: each quantity (its key, which is the JSON
key and the workbook's defined name, its unit kind, what it is, and the kernel and inputs it
is computed from) and each check (value, limit and the declared sense of
:data:`CHECK_DECLARATIONS`), with the branches that leave a quantity out (a thread screw has no
rating life, an axis without a motor no drive checks). It runs on an *evaluation*, which says
what the inputs are and what to do with each quantity and check:

* :class:`leadscrew.evaluations.Report` evaluates one design in floats:
  :func:`leadscrew.sizing.size_axis`.
* :class:`leadscrew.evaluations.Candidates` evaluates numpy arrays over every screened
  candidate (screw × support pair × spans): :func:`leadscrew.selection.screen`.
* :class:`leadscrew.cells.Cells` writes the workbook's Calculation sheet (a section for each
  ``ev.sheet``), each quantity a named cell whose formula is the kernel written with cell
  names (:mod:`leadscrew.excel`).

All three run the same declaration through the same kernels (:mod:`leadscrew.formula`), so a
candidate's margins and the workbook's cells are those of the report by construction, and a
new quantity or check is written once, here (README, developer section).

Inputs are named ``group.field`` (``screw.lead``, ``installation.speed_span``) after the
dataclasses of a design (:class:`leadscrew.sizing.Design`); a few values of a screw that come
from a table or a property (its material's modulus, its efficiencies, its accuracy class's
lead deviation) are *derived inputs* (:data:`DERIVED`), evaluated per screw.
"""

from .accuracy import elastic, lead_deviation, thermal, travel_variation, worst_case_varied
from .backlash import FLANKS, drag, effective_backlash, flank_sign, preload_coefficient, \
    preload_limit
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
    """Every quantity and check of a sizing, on the evaluation ``ev`` (:class:`Report`,
    :class:`Candidates` or the workbook's cells).

    ``ev.quantity`` is a result of the sizing (the report lists it); ``ev.step`` an
    intermediate the workbook shows in its own cell; ``ev.check`` a check of
    :data:`CHECK_DECLARATIONS`. ``ev.sheet`` and ``ev.section`` place what follows in the
    workbook and mean nothing to the other evaluations. Branches that leave quantities out go
    through ``ev.only`` (per candidate in the screen) or ``ev.any``/``ev.given`` (the same for
    every candidate); no plain ``if`` on a computed value.

    References
    ----------
    .. [1] Machine Design (2009), "Choosing the Best Lead Screw for a Linear Motion Application".
    .. [2] THK General Catalog, Ball Screw, "Selecting a ball screw" (procedure and example).
    .. [3] HIWIN Ball Screws Technical Information, design procedure.
    """
    v, q, step, check = ev.value, ev.quantity, ev.step, ev.check
    F, t, dist = ev.phase("force"), ev.phase("time"), ev.phase("distance")
    direction = ev.phase("direction")
    per = ev.per_phase
    lead = v("screw.lead")
    d = v("screw.root_diameter")
    mass = v("axis.mass")
    ball = ev.text("screw.kind") == "ball"
    thread = ev.text("screw.kind") != "ball"
    article = ev.text("installation.form") == "article"

    ev.sheet("Phases")
    q("cycle_time", "time", "round-trip time with dwells", cycle_time(t))

    # --- thrust: buckling, the root section, static safety ----------------------------------
    ev.sheet("Thrust", "Peak and continuous thrust, column buckling, root section, static "
             "safety")
    peak = q("peak_force", "force", "largest axial force of the cycle", peak_abs(F))
    rms = q("rms_force", "force", "RMS (continuous) axial force over the cycle",
            time_rms(F, t))
    if ev.any(rms > 0):                       # no ratio to a cycle without force
        q("peak_to_rms", "ratio", "peak / continuous thrust", _ratio(peak, rms))
    ev.section("Material")
    E = v("screw.modulus")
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
    Pb = q("buckling_load", "force", "permissible compressive load (buckling, with safety)",
           permissible_column_load(K_buckling, f_buckling, d, v("installation.buckling_length"),
                                   safety))
    check("buckling", peak, Pb, "force", lambda: (
        f"{ev.text('installation.form')} form, {ev.text('installation.convention')} factors, "
        f"{end_supports(ev.text('installation.buckling_supports'))}, S = {safety:g}"))
    stress = v("requirements.allowable_stress")
    P2 = q("root_section_load", "force", "permissible load of the root section",
           root_load(stress, d))
    check("root_section", peak, P2, "force", lambda: f"σ = {stress / 1e6:g} MPa")
    with ev.only(ball) as on:
        if on:
            need = v("requirements.static_safety")
            fs = q("static_safety", "ratio", "static safety factor C0a / Fmax",
                   static_safety(v("screw.static_rating"), peak))
            check("static_safety", fs, need, "ratio", "THK: >= 2 smooth, >= 5 with impact")
            q("required_static_rating", "force", "static rating the required static safety "
              "needs", _required_static_rating(peak, need))

    ev.section("Efficiency")
    eta = q("efficiency", "ratio", "forward efficiency of the screw", v("screw.efficiency"))
    eta2 = step("back_efficiency", "ratio", "backward efficiency η2 (given, or from the lead "
                "angle and friction; <= 0: self-locking)", v("screw.back_efficiency"))
    preload = v("screw.preload")
    preload_T = q("preload_torque", "torque", "preload drag torque",
                  where(preload > 0, drag(preload, lead, preload_coefficient(eta, eta2)), 0.0))

    # --- holding, backlash, stiffness -------------------------------------------------------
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
                      axis_weight(mass, v("axis.angle")))
        Th = q("holding_torque", "torque", "brake torque to hold the load at the screw",
               holding(weight, lead, eta2, 1))
        check("holding", Th, None, "torque",
              lambda: "self-locking" if locks else "back-drives: a brake is needed")
    if ev.given("requirements.backlash"):
        check("backlash", backlash, v("requirements.backlash"), "small_length",
              lambda: "load keeps one flank" if held != "none" else "load reverses on the nut")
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
            k_shaft = step("shaft_stiffness", "stiffness", "least shaft stiffness over the nut "
                           "travel (A·E/x; fixed-fixed A·E·L/(x·(L − x)))",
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
        check("natural_frequency", f_n, v("requirements.servo_bandwidth"), "frequency",
              lambda: "Rayleigh, m + m_s/3" + ("" if stiff else "; shaft alone (upper bound)"))

    # --- speed: whirl with the reader's letter's axial load, the DN limit -------------------
    ev.sheet("Speed", "Screw speed against the critical (whirl) speed and the ball-nut DN "
             "limit")
    w_max = q("max_screw_speed", "speed", "highest screw speed",
              screw_speed_kernel(largest(ev.phase("max_speed")), lead))
    K_speed = step("speed_constant", "ratio", "critical-speed constant K [(rad/s)·m] (article: "
                   "4.76e6 rpm·in)", where(article, ARTICLE_SPEED_CONSTANT,
                                           beam_constant(E, v("screw.density"))))
    margin_ = v("installation.speed_margin")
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

    check("critical_speed", w_max, limit, "speed", basis)
    with ev.only(ball) as on:
        if on:
            dn_speed = q("dn_speed", "speed", "ball recirculation (DN) speed limit",
                         dn(v("screw.dn_limit"), v("screw.ball_center_diameter")))
            check("dn_limit", w_max, dn_speed, "speed",
                  lambda: f"DN = {v('screw.dn_limit'):g} mm·rpm")

    # --- life of a ball nut, its preload; a thread nut's rating -----------------------------
    with ev.only(ball) as on:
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
    with ev.only(both(thread, ev.known(v("screw.nut_rating")))) as on:
        if on:
            check("nut_rating", peak, v("screw.nut_rating"), "force",
                  lambda: ev.text("screw.nut_material") or "nut rating")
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

    # --- accuracy ----------------------------------------------------------------------------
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
                           thermal(v("screw.expansion"), v("requirements.delta_t"), stroke))
                deflection = q("elastic_deflection", "small_length", "elastic lost motion at "
                               "the peak force, F/k (0 without an axial stiffness)",
                               where(stiff, elastic(peak, ev.fill(k_axis, 1.0)), 0.0))
                worst = q("positioning_error", "small_length", "worst-case positioning error "
                          "over the stroke, |lead| + |variation| + |thermal| + |elastic|",
                          worst_case_varied(lead_dev, vu, growth, deflection))
                check("accuracy", worst, v("requirements.accuracy"), "small_length",
                      lambda: (f"class {ev.text('screw.accuracy_grade')}, "
                               f"ΔT = {v('requirements.delta_t'):g} K"))

    # --- the drive ----------------------------------------------------------------------------
    if not ev.has("motor"):
        return
    ev.sheet("Drive", "Inertia, motor torque per phase, peak and RMS torque, speed and power")
    gear = v("motor.gear_ratio")
    rotor = v("motor.rotor_inertia")
    Js = q("screw_inertia", "inertia", "screw inertia", v("screw.inertia"))
    J_load = q("load_inertia", "inertia", "inertia at the motor, rotor excluded",
               inertia_at_motor(v("motor.coupling_inertia"), Js, mass, lead, gear))
    J_total = step("total_inertia", "inertia", "total inertia at the motor",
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
    if ev.given("requirements.resolution") and ev.given("motor.counts_per_rev"):
        res = q("resolution", "small_length", "linear resolution per count",
                resolution(lead, v("motor.counts_per_rev"), v("motor.microsteps"), gear))
        check("resolution", res, v("requirements.resolution"), "small_length", "")
    q("windup_lost_motion", "small_length", "lost motion from shaft wind-up at peak torque over "
      "the full length", windup_motion(Tp * gear, v("screw.length"), d,
                                       v("screw.shear_modulus"), lead))
