"""Ball-screw life: equivalent load over a cycle, L10 life, the rating a life needs.

ISO 3408-5 rating life with the load factor fw and a reliability factor. All values in SI.
"""

import numpy as np

from . import checks
from .backlash import lost
from .data import table
from .errors import InputError, UnknownNameError
from .formula import absolute, formula, maximum, pi, range_abs, sumproduct, total, where
# the equivalent-load methods and the rating bases (each basis's travel and its sources) are
# the input schema's vocabulary
from .schema import EQUIVALENT_LOAD_METHODS, RATING_BASES

__all__ = ["EQUIVALENT_LOAD_METHODS", "equivalent_load", "life_revolutions", "life_hours",
           "life_distance", "required_dynamic_rating", "reliability_factor", "load_factors",
           "combined_life", "mean_speed", "RATING_BASES", "ISO_RATING_BASIS",
           "rating_basis_travel", "rating_on_revolution_basis", "rating_on_basis",
           "preloaded_load", "equivalent_load_preloaded"]


@formula
def equivalent_per_direction(forces, distances):
    """THK's per-direction cube mean: the larger direction's Σ F³ℓ over the whole distance."""
    out = sumproduct((forces > 0) * forces**3, distances)
    back = sumproduct((forces < 0) * (-forces) ** 3, distances)
    return (maximum(out, back) / total(distances)) ** (1 / 3)


@formula
def equivalent_all_phase(forces, distances):
    """One cube mean of |F| over every phase, weighted by distance."""
    return (sumproduct(range_abs(forces) ** 3, distances) / total(distances)) ** (1 / 3)


@formula
def time_mean(values, times):
    """Time-weighted mean of |x| over a cycle, Σ|x_i| t_i / Σ t_i."""
    return sumproduct(range_abs(values), times) / total(times)


@formula
def life_hours_kernel(revolutions, mean_screw_speed):
    """Rating life in hours, revolutions/(3600·n_m/(2π)), n_m the mean speed [rad/s] [h]."""
    return revolutions / (3600 * mean_screw_speed / (2 * pi))


@formula
def life_distance_kernel(revolutions, lead):
    """Rating life as distance travelled, revolutions·lead [m]."""
    return revolutions * lead


@formula
def revolutions_in(hours, mean_screw_speed):
    """Screw revolutions in ``hours`` of operation at a mean speed [rad/s]."""
    return hours * 3600 * mean_screw_speed / (2 * pi)


@formula
def required_rating(equivalent_load, revolutions, load_factor, a1):
    """Dynamic load rating that gives a life of ``revolutions``, fw·Fm·(L/(a1·10⁶))^(1/3) [N]."""
    return load_factor * equivalent_load * (revolutions / (a1 * 1e6)) ** (1 / 3)


@checks.guarded
def equivalent_load(forces, distances, method="per-direction"):
    r"""Equivalent (cube-mean) axial load of a cycle for life [N].

    .. math::
        F_m = \left(\frac{\sum |F_i|^3 \, \ell_i}{\sum \ell_i}\right)^{1/3}

    Parameters
    ----------
    forces : sequence of float
        Axial force of each phase F_i [N] (signed)
    distances : sequence of float
        Distance travelled (or revolutions) in each phase ℓ_i >= 0
    method : str
        'per-direction' (THK; sums over the phases loading each direction, over the whole
        distance, and returns the larger) or 'all-phase' (one cube mean of |F|)

    Examples
    --------
    THK's transfer axis: 550 / 17 / -516 N over 75 / 850 / 75 mm, mirrored on the way back:
    225 N per direction, 283.5 N as one all-phase mean:

    >>> F = [550.7, 17.35, -515.9, -550.7, -17.35, 515.9]
    >>> l = [75, 850, 75, 75, 850, 75]
    >>> round(equivalent_load(F, l)), round(equivalent_load(F, l, "all-phase"), 1)
    (225, 283.7)

    References
    ----------
    .. [1] ISO 3408-5:2006, Ball screws - Static and dynamic axial load ratings and
       operational life.
    .. [2] THK General Catalog, Ball Screw, "Average axial load" (per-direction method).
    """
    F = np.atleast_1d(checks.finite("forces", forces, "N"))
    l = np.atleast_1d(checks.non_negative("distances", distances))
    if F.shape != l.shape:
        raise InputError("distances", f"{l.size} values", f"must match forces ({F.size} values)")
    if l.sum() <= 0:
        raise InputError("distances", 0.0, "must add up to more than 0")
    checks.choice("method", method, EQUIVALENT_LOAD_METHODS)
    if method == "all-phase":
        return float(equivalent_all_phase(F, l))
    if method == "per-direction":
        return float(equivalent_per_direction(F, l))
    raise UnknownNameError("method", method, EQUIVALENT_LOAD_METHODS)


@checks.guarded
def mean_speed(speeds, times):
    """Time-weighted mean of |screw speed| over a cycle, dwell included [rad/s]."""
    w = np.abs(np.atleast_1d(checks.finite("speeds", speeds, "rad/s")))
    t = np.atleast_1d(checks.non_negative("times", times, "s"))
    return float(time_mean(w, t))


@checks.guarded
def load_factors():
    """Load factors fw by service condition (``data/load_factors.csv``)."""
    return {r["condition"]: (float(r["fw_min"]), float(r["fw_max"]), r["source"])
            for r in table("load_factors")}


@checks.guarded
def reliability_factor(reliability=0.90):
    """Life adjustment factor a1 for a reliability (HIWIN: 90 % 1.00 ... 99 % 0.21).

    >>> reliability_factor(0.95)
    0.63
    """
    rows = {float(r["reliability"]): float(r["a1"]) for r in table("reliability_factors")}
    R = checks.fraction("reliability", reliability)
    for key, a1 in rows.items():
        if abs(key - R) < 1e-9:
            return a1
    raise UnknownNameError("reliability", R, sorted(rows))


@formula
def life(dynamic_rating, load_factor, equivalent_load, a1):
    """Rating life in revolutions, a1·(Ca/(fw·Fm))³·10⁶ (ISO 3408-5)."""
    return a1 * (dynamic_rating / (load_factor * equivalent_load)) ** 3 * 1e6


@checks.guarded
def life_revolutions(dynamic_rating, equivalent_load, load_factor=1.2, reliability=0.90):
    r"""Rating life of a ball screw in revolutions.

    .. math::
        L = a_1 \left(\frac{C_a}{f_w F_m}\right)^3 \times 10^6

    Parameters
    ----------
    dynamic_rating : float or array
        Basic dynamic axial load rating Ca [N]
    equivalent_load : float or array
        Equivalent axial load Fm [N] (:func:`equivalent_load`)
    load_factor : float
        fw >= 1 (smooth 1.0-1.2, normal 1.2-1.5, impact 1.5-2.0) [-]
    reliability : float
        0.90 for L10; 0.95 ... 0.99 apply HIWIN's a1

    Examples
    --------
    THK's WTF2040: Ca = 5.4 kN, Fm = 225 N, fw = 1.5: 4.1e9 revolutions:

    >>> f"{life_revolutions(5400, 225, 1.5):.3g}"
    '4.1e+09'

    References
    ----------
    .. [1] ISO 3408-5:2006; THK General Catalog, Ball Screw, "Service life".
    .. [2] HIWIN Ball Screws Technical Information (reliability factor).
    """
    Ca = checks.positive("dynamic_rating", dynamic_rating, "N")
    Fm = checks.positive("equivalent_load", equivalent_load, "N")
    fw = checks.at_least("load_factor", load_factor, 1.0)
    return life(Ca, fw, Fm, reliability_factor(reliability))


@checks.guarded
def life_hours(revolutions, mean_screw_speed):
    """Life in hours of operation, L_h = L / (3600·n_mean) with n in rev/s [h].

    >>> from leadscrew.units import rpm
    >>> round(life_hours(4.1e9, 600 * rpm))
    113889
    """
    L = checks.positive("revolutions", revolutions, "rev")
    w = checks.positive("mean_screw_speed", mean_screw_speed, "rad/s")
    return life_hours_kernel(L, w)


@checks.guarded
def life_distance(revolutions, lead):
    """Life as distance travelled, L·l [m]."""
    return life_distance_kernel(checks.positive("revolutions", revolutions),
                                checks.positive("lead", lead, "m"))


@checks.guarded
def required_dynamic_rating(equivalent_load, revolutions, load_factor=1.2, reliability=0.90):
    r"""Dynamic rating a target life needs, Ca = fw·Fm·(L/(a1·10⁶))^(1/3) [N].

    >>> round(required_dynamic_rating(225, 4.096e9, 1.5))
    5400
    """
    Fm = checks.positive("equivalent_load", equivalent_load, "N")
    L = checks.positive("revolutions", revolutions, "rev")
    fw = checks.at_least("load_factor", load_factor, 1.0)
    return required_rating(Fm, L, fw, reliability_factor(reliability))


@checks.guarded
def combined_life(life_one_way, life_other_way):
    r"""Life of a single nut loaded in both directions (HIWIN).

    .. math:: L = \left(L_1^{-10/9} + L_2^{-10/9}\right)^{-9/10}

    >>> round(combined_life(1e9, 1e9) / 1e9, 3)
    0.536
    """
    L1 = checks.positive("life_one_way", life_one_way)
    L2 = checks.positive("life_other_way", life_other_way)
    return (L1 ** (-10 / 9) + L2 ** (-10 / 9)) ** (-9 / 10)


# -- rating bases -------------------------------------------------------------------------

#: The basis of every life formula here (ISO 3408-5: L = (Ca/Fm)^3 x 10^6 revolutions)
ISO_RATING_BASIS = "1e6 rev"


@formula
def basis_travel(basis, lead):
    """Travel per million of a rating basis [m]: 1 in for '1e6 in', else one lead (the
    revolution basis). ``basis`` is the basis's name (a text cell in the workbook)."""
    return where(basis == "1e6 in", RATING_BASES["1e6 in"], lead)


@formula
def rating_on_revolutions(rating, lead, basis_travel):
    """A dynamic rating stated for 10^6 units of ``basis_travel`` [m of travel each], on the
    ISO basis of 10^6 revolutions: C_rev = C · (basis_travel / lead)^(1/3) [N]."""
    return rating * (basis_travel / lead) ** (1 / 3)


@checks.guarded
def rating_basis_travel(basis, lead):
    """Travel per million of the rating basis ``basis`` [m]: 25.4 mm for '1e6 in' (10^6 inches
    of travel), one ``lead`` for '1e6 rev' (ISO 3408-5, 10^6 revolutions).

    >>> round(rating_basis_travel("1e6 in", 0.005) * 1e3, 6), rating_basis_travel("1e6 rev", 0.005)
    (25.4, 0.005)

    References
    ----------
    .. [1] ISO 3408-5:2006 (10^6 revolutions); :data:`RATING_BASES` names each basis's source.
    """
    checks.choice("rating_basis", basis, RATING_BASES)
    return float(basis_travel(basis, checks.positive("lead", lead, "m")))


@checks.guarded
def rating_on_revolution_basis(rating, lead, basis=ISO_RATING_BASIS):
    r"""A dynamic load rating stated on ``basis``, converted to the ISO basis of 10^6
    revolutions, the basis of :func:`life_revolutions` [N].

    A rating C_b is the load a nut carries for 10^6 units of the basis, each unit a travel
    s_b (one inch on the inch basis; one lead on the revolution basis). Under a load F the
    rating life as travel is then (C_b/F)^3 · 10^6 · s_b (the cube law of rolling contact,
    the exponent 3 of ball bearings and ball screws). That is a life of
    (C_b/F)^3 · 10^6 · s_b / l revolutions of a screw of lead l. A rating C_rev on the
    revolution basis gives (C_rev/F)^3 · 10^6 revolutions. The two lives are one life, so

    .. math::
        C_{rev} = C_b \left(\frac{s_b}{l}\right)^{1/3}

    The factor is 1 on the revolution basis (s_b = l). A 0.250-in lead screw rated on the
    inch basis gives 4× the revolutions (1 in / 0.25 in): its rating is 4^(1/3) = 1.587×
    the same number on the revolution basis.

    Parameters
    ----------
    rating : float or array
        Dynamic rating as the catalogue states it, C_b [N]
    lead : float or array
        Screw lead l [m]
    basis : str or array of str
        The catalogue's rating basis, one of :data:`RATING_BASES` ('1e6 rev': ISO 3408-5,
        10^6 revolutions; '1e6 in': 10^6 inches of travel)

    Examples
    --------
    >>> from leadscrew.units import inch, lbf
    >>> round(rating_on_revolution_basis(1000 * lbf, 0.25 * inch, "1e6 in") / lbf, 1)
    1587.4

    References
    ----------
    .. [1] ISO 3408-5:2006 (ratings for a basic rating life of 10^6 revolutions, cube law);
       HIWIN Ballscrews & Accessories BS-08-2-EN-1704-K, §3.7.1 (p. 24): "90 % of all
       ballscrews reach a life expectancy of 1 × 10^6 revolutions".
    .. [2] Nook Industries, "Ball Screw Technical Definitions" (dynamic load: metric screws
       per ISO 3408 "in newtons for 1 million revolutions").
    """
    C = checks.positive("rating", rating, "N")
    l = checks.positive("lead", lead, "m")
    if isinstance(basis, np.ndarray):              # one basis per candidate (the screen)
        for b in np.unique(basis):
            checks.choice("rating_basis", str(b), RATING_BASES)
    else:
        checks.choice("rating_basis", basis, RATING_BASES)
    return rating_on_revolutions(C, l, basis_travel(basis, l))


@checks.guarded
def rating_on_basis(rating, lead, basis=ISO_RATING_BASIS):
    r"""A dynamic rating on the ISO basis of 10^6 revolutions, stated on ``basis`` [N]: the
    inverse of :func:`rating_on_revolution_basis`,
    C_b = C_rev · (l / s_b)^(1/3) (the same kernel with the travels swapped).

    For a required rating (:func:`required_dynamic_rating`) to set beside a catalogue number
    printed on the inch basis:

    >>> from leadscrew.units import inch
    >>> round(rating_on_basis(1587.4, 0.25 * inch, "1e6 in"), 1)
    1000.0

    References
    ----------
    .. [1] As :func:`rating_on_revolution_basis`.
    """
    C = checks.positive("rating", rating, "N")
    l = checks.positive("lead", lead, "m")
    if isinstance(basis, np.ndarray):
        for b in np.unique(basis):
            checks.choice("rating_basis", str(b), RATING_BASES)
    else:
        checks.choice("rating_basis", basis, RATING_BASES)
    return rating_on_revolutions(C, basis_travel(basis, l), l)


# -- preload ------------------------------------------------------------------------------

@formula
def preloaded_load_kernel(force, preload):
    """Axial load on the loaded half of a preloaded nut, signed as ``force`` [N]:
    F_b = (1 + |F|/(2^(3/2)·F_pr))^(3/2) · F_pr while |F| < 2^(3/2)·F_pr, else |F|. A phase of
    no force counts as the outbound direction (both halves carry F_pr)."""
    F = absolute(force)
    lift = lost(preload)                  # 2^(3/2)·F_pr, where the preload is lost
    Fb = where(F < lift, (1 + F / lift) ** 1.5 * preload, F)
    return where(force < 0, -Fb, Fb)


@checks.guarded
def preloaded_load(forces, preload):
    r"""Effective axial load of each phase on a preloaded ball nut [N], signed as the force.

    .. math::
        F_b = \begin{cases} \left(1 + \dfrac{|F|}{2^{3/2} F_{pr}}\right)^{3/2} F_{pr}
        & |F| < 2^{3/2} F_{pr} \\ |F| & |F| \ge 2^{3/2} F_{pr} \end{cases}

    Two nut halves (or the two ball tracks of an offset-lead nut) pressed against each other
    with the preload F_pr each carry F_pr with no external load. An external load F adds to
    the contact of one half and relieves the other, until at F_lim = 2^(3/2)·F_pr the relieved
    half is unloaded (contact deflection ∝ F^(2/3), so the loaded half, at twice the preload
    deflection, carries 2^(3/2)·F_pr = F; :func:`leadscrew.backlash.preload_lost_load`).
    From there on the loaded half carries F alone. The formula is HIWIN's interpolation
    between those two exact points. The exact Hertz split
    solves (1+u)^(3/2) − (1−u)^(3/2) = F/F_pr for F_b = (1+u)^(3/2)·F_pr. The two agree at
    F = 0 and at F_lim; between, HIWIN's value is the higher, by at most 2.5 % (near
    F = 1.6·F_pr), so a life from it errs short.

    Parameters
    ----------
    forces : float or sequence of float
        Axial force of each phase F [N] (signed)
    preload : float
        Preload F_pr [N] (0: no preload, the forces are returned)

    Returns
    -------
    float or ndarray
        F_b per phase, with the sign of F (a phase of no force: +F_pr)

    Examples
    --------
    >>> [round(float(f), 1) for f in preloaded_load([0.0, 300.0, -1000.0], 300.0)]
    [300.0, 472.4, -1000.0]

    References
    ----------
    .. [1] HIWIN Ballscrews & Accessories BS-08-2-EN-1704-K, §3.7.2 b) "Preload", formulas
       F 3.6 (F_lim = 2^(3/2) × F_pr) and F 3.7 (operating axial loading F_bn of phase n), p. 24;
       HIWIN bases its calculations on DIN ISO 3408 (§3.7).
    """
    F = checks.finite("forces", forces, "N")
    Fpr = checks.non_negative("preload", preload, "N")
    if Fpr == 0:
        return F
    return preloaded_load_kernel(F, Fpr)


@checks.guarded
def equivalent_load_preloaded(forces, distances, preload, method="per-direction"):
    r"""Equivalent axial load of a cycle on a preloaded nut [N]: :func:`equivalent_load` of the
    phases' effective loads :func:`preloaded_load`.

    .. math::
        F_m = \left(\frac{\sum |F_{b,i}|^3 \, \ell_i}{\sum \ell_i}\right)^{1/3}

    With no preload it is :func:`equivalent_load` itself. The methods are those of
    :data:`EQUIVALENT_LOAD_METHODS`.

    Examples
    --------
    One phase of 255 N under a 300 N preload: (1 + 255/848.5)^1.5 × 300 = 444.9 N, so the
    life is (444.9/255)^3 = 5.3 times shorter than without the preload:

    >>> round(equivalent_load_preloaded([255.0], [1.0], 300.0), 1)
    444.9

    References
    ----------
    .. [1] HIWIN Ballscrews & Accessories BS-08-2-EN-1704-K, §3.7.2 b) and c), formulas F 3.7
       and F 3.8 (the average operating load F_bm from the phases' F_bn), p. 24-25.
    .. [2] THK General Catalog, Ball Screw, "Average axial load" (per-direction method).
    """
    F = np.atleast_1d(checks.finite("forces", forces, "N"))
    return equivalent_load(np.atleast_1d(preloaded_load(F, preload)), distances, method)
