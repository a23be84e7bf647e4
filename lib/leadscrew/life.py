"""Ball-screw life: equivalent load over a cycle, L10 life, the rating a life needs.

ISO 3408-5 rating life with the load factor fw and a reliability factor. All values in SI.
"""

import numpy as np

from . import checks
from .data import table
from .errors import InputError, UnknownNameError
from .formula import formula, maximum, pi, range_abs, sumproduct, total

__all__ = ["EQUIVALENT_LOAD_METHODS", "equivalent_load", "life_revolutions", "life_hours",
           "life_distance", "required_dynamic_rating", "reliability_factor", "load_factors",
           "combined_life", "mean_speed"]

EQUIVALENT_LOAD_METHODS = {
    "per-direction": "THK: each direction of travel on its own, the phases loading the other "
                     "direction counted as zero, each sum divided by the whole distance; the "
                     "larger of the two is used",
    "all-phase": "cube mean of |F| over every phase, weighted by distance",
}


@formula
def _equivalent_per_direction(forces, distances):
    """THK's per-direction cube mean: the larger direction's Σ F³ℓ over the whole distance."""
    out = sumproduct((forces > 0) * forces**3, distances)
    back = sumproduct((forces < 0) * (-forces) ** 3, distances)
    return (maximum(out, back) / total(distances)) ** (1 / 3)


@formula
def _equivalent_all_phase(forces, distances):
    """One cube mean of |F| over every phase, weighted by distance."""
    return (sumproduct(range_abs(forces) ** 3, distances) / total(distances)) ** (1 / 3)


@formula
def _time_mean(values, times):
    """Time-weighted mean of |x| over a cycle, Σ|x_i| t_i / Σ t_i."""
    return sumproduct(range_abs(values), times) / total(times)


@formula
def _life_hours(revolutions, mean_screw_speed):
    return revolutions / (3600 * mean_screw_speed / (2 * pi))


@formula
def _life_distance(revolutions, lead):
    return revolutions * lead


@formula
def _revolutions_in(hours, mean_screw_speed):
    """Screw revolutions in ``hours`` of operation at a mean speed [rad/s]."""
    return hours * 3600 * mean_screw_speed / (2 * pi)


@formula
def _required_rating(equivalent_load, revolutions, load_factor, a1):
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
        return float(_equivalent_all_phase(F, l))
    if method == "per-direction":
        return float(_equivalent_per_direction(F, l))
    raise UnknownNameError("method", method, EQUIVALENT_LOAD_METHODS)


@checks.guarded
def mean_speed(speeds, times):
    """Time-weighted mean of |screw speed| over a cycle, dwell included [rad/s]."""
    w = np.abs(np.atleast_1d(checks.finite("speeds", speeds, "rad/s")))
    t = np.atleast_1d(checks.non_negative("times", times, "s"))
    return float(_time_mean(w, t))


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
def _life(dynamic_rating, load_factor, equivalent_load, a1):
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
    return _life(Ca, fw, Fm, reliability_factor(reliability))


@checks.guarded
def life_hours(revolutions, mean_screw_speed):
    """Life in hours of operation, L_h = L / (3600·n_mean) with n in rev/s [h].

    >>> from leadscrew.units import rpm
    >>> round(life_hours(4.1e9, 600 * rpm))
    113889
    """
    L = checks.positive("revolutions", revolutions, "rev")
    w = checks.positive("mean_screw_speed", mean_screw_speed, "rad/s")
    return _life_hours(L, w)


@checks.guarded
def life_distance(revolutions, lead):
    """Life as distance travelled, L·l [m]."""
    return _life_distance(checks.positive("revolutions", revolutions),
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
    return _required_rating(Fm, L, fw, reliability_factor(reliability))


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
