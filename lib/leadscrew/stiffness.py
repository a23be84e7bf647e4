"""Axial stiffness of a screw axis: shaft, nut and support bearings in series, the elastic lost
motion under a force, and the axis's first axial natural frequency. SI units.

    >>> from leadscrew.units import mm
    >>> k = minimum_shaft_stiffness(20 * mm, 1.0, "fixed-fixed", span=1.0, modulus=2.06e11)
    >>> round(k / 1e6, 1)            # N/µm: 4·A·E/L, the nut at mid-span
    258.9
    >>> round(natural_frequency(k, 50.0), 1)     # Hz, 50 kg on it
    362.1
"""

import functools

import numpy as np

from . import checks
from .data import material
from .errors import InputError
from .formula import formula, maximum, minimum, pi, sqrt, where
from .supports import end_supports

__all__ = ["shaft_stiffness", "series_stiffness", "axial_lost_motion", "worst_nut_distance",
           "minimum_shaft_stiffness", "screw_spring_mass", "natural_frequency",
           "natural_frequency_margin"]


@formula
def _shaft(modulus, root_diameter, length):
    return pi * root_diameter**2 * modulus / (4 * length)


@checks.guarded
def shaft_stiffness(root_diameter, nut_distance, supports="fixed-supported", span=None,
                    modulus=None):
    r"""Axial stiffness of the screw shaft between the fixed bearing and the nut.

    .. math::
        k_s = \frac{\pi d_r^2 E}{4 \, \ell_1} \quad\text{(one end fixed axially)}, \qquad
        k_s = \frac{\pi d_r^2 E}{4 \, \ell_1}\,\frac{\ell_2}{\ell_2 - \ell_1}
        \quad\text{(fixed-fixed)}

    Parameters
    ----------
    root_diameter : float
        Root diameter d_r [m]
    nut_distance : float or array
        Distance from the (first) fixed bearing to the nut, ℓ1 [m]
    supports : str
        End-support case; only 'fixed-fixed' holds the shaft axially at both ends
    span : float, optional
        Distance between the two fixed bearings ℓ2 [m], required for 'fixed-fixed'
    modulus : float, optional
        E [Pa]; default 'steel'

    Examples
    --------
    HIWIN: Rs = π·dc²·E/(4·l1·10³) N/µm; a 16.9 mm root 500 mm from the bearing:

    >>> round(shaft_stiffness(16.9e-3, 0.5, modulus=2.1e11) / 1e6, 1)   # N/µm
    94.2

    References
    ----------
    .. [1] HIWIN Ball Screws Technical Information, stiffness of the screw shaft.
    """
    d = checks.positive("root_diameter", root_diameter, "m")
    l1 = checks.positive("nut_distance", nut_distance, "m")
    E = checks.positive("modulus", material("steel")["modulus"] if modulus is None else modulus,
                        "Pa")
    k = _shaft(E, d, l1)
    if end_supports(supports) == "fixed-fixed":
        if span is None:
            raise InputError("span", None, "must be given (> nut_distance) for fixed-fixed")
        l2 = checks.positive("span", span, "m")
        if np.any(l1 >= l2):
            raise InputError("nut_distance", float(np.max(l1)), f"must be < span {l2:g} m", "m")
        k = k * l2 / (l2 - l1)
    return k


@formula
def in_series(k1, k2):
    """Two springs in series, 1/(1/k1 + 1/k2) [N/m]."""
    return 1 / (1 / k1 + 1 / k2)


@checks.guarded
def series_stiffness(*stiffnesses):
    r"""Stiffness of springs in series, 1/k = Σ 1/k_i [N/m]; ``None`` entries are skipped.

    >>> round(series_stiffness(100e6, 400e6, 1000e6) / 1e6, 1)
    74.1

    Source: HIWIN Ball Screws Technical Information, axial rigidity of the feed system.
    """
    parts = [checks.positive(f"stiffnesses[{i}]", k, "N/m")
             for i, k in enumerate(stiffnesses) if k is not None]
    if not parts:
        raise InputError("stiffnesses", "none", "must hold at least one stiffness")
    return functools.reduce(in_series, parts)


@checks.guarded
def axial_lost_motion(force, stiffness):
    """Elastic axial displacement of the nut under a force, δ = F/k [m] (HIWIN)."""
    return checks.finite("force", force, "N") / checks.positive("stiffness", stiffness, "N/m")


# --- the nut position of least stiffness, the natural frequency -------------------------------

@formula
def _shaft_fixed_fixed(modulus, root_diameter, nut_distance, span):
    """k = A·E·L/(x·(L − x)), A = π·d_r²/4: both ends held axially [N/m]."""
    return pi * root_diameter**2 * modulus * span / (4 * nut_distance * (span - nut_distance))


@formula
def _worst_fixed_fixed(span, near, far):
    """Nut distance of least fixed-fixed stiffness in [near, far]: mid-span, or the travel end
    nearest it [m]."""
    return maximum(near, minimum(far, span / 2))


@formula
def least_shaft(modulus, root_diameter, near, far, span, both_held):
    """Least shaft stiffness over the nut travel [near, far] [N/m]: ``both_held`` true
    (fixed-fixed) A·E·L/(x·(L − x)) at the x nearest mid-span, else A·E/far."""
    x = _worst_fixed_fixed(span, near, far)
    return where(both_held, _shaft_fixed_fixed(modulus, root_diameter, x, span),
                 _shaft(modulus, root_diameter, far))


@formula
def in_series3(k1, k2, k3):
    """Three springs in series, 1/(1/k1 + 1/k2 + 1/k3) [N/m] (shaft, nut, bearings)."""
    return 1 / (1 / k1 + 1 / k2 + 1 / k3)


@formula
def lost_motion(force, stiffness):
    """δ = F/k [m]."""
    return force / stiffness


@formula
def spring_mass(density, root_diameter, length):
    """Mass of the shaft that acts as the spring, ρ·π·d_r²/4·ℓ [kg]."""
    return density * pi * root_diameter**2 / 4 * length


@formula
def natural_frequency_kernel(stiffness, mass, spring_mass):
    """f = √(k / (m + m_s/3)) / 2π [Hz] (Rayleigh: a third of the spring's mass moves with m)."""
    return sqrt(stiffness / (mass + spring_mass / 3)) / 2 / pi


@formula
def _frequency_margin(natural_frequency, servo_bandwidth, ratio):
    """f_n / (ratio · f_bw) [-]: at least 1 passes."""
    return natural_frequency / (ratio * servo_bandwidth)


def _fixed_fixed(supports):
    return end_supports(supports) == "fixed-fixed"


@checks.guarded
def worst_nut_distance(far, supports="fixed-supported", span=None, near=0.0):
    r"""Distance from the fixed bearing at which the nut sees the least shaft stiffness [m],
    for nut travel between ``near`` and ``far``.

    One end held axially (fixed-free, fixed-supported): k = A·E/x falls with x, so the far end
    of the travel. Both ends held (fixed-fixed): k = A·E·L/(x·(L − x)) is least at mid-span,
    x = L/2 (k_min = 4·A·E/L), or at the travel end nearest it.

    >>> worst_nut_distance(0.9, "fixed-fixed", span=1.0, near=0.1)
    0.5
    >>> worst_nut_distance(0.4, "fixed-fixed", span=1.0, near=0.1)
    0.4
    >>> worst_nut_distance(0.9, "fixed-supported")
    0.9

    References
    ----------
    .. [1] THK General Catalog, Ball Screw, "Axial rigidity of the screw shaft": fixed-free and
       fixed-supported k = A·E/L, fixed-fixed k = A·E·L/(a·b), least at a = b = L/2
       (k = 4·A·E/L).
    """
    x2 = checks.positive("far", far, "m")
    x1 = checks.non_negative("near", near, "m")
    if x1 > x2:
        raise InputError("near", x1, f"must be <= far {x2:g} m", "m")
    if not _fixed_fixed(supports):
        return x2
    if span is None:
        raise InputError("span", None, "must be given (> far) for fixed-fixed")
    L = checks.positive("span", span, "m")
    if x2 >= L:
        raise InputError("far", x2, f"must be < span {L:g} m", "m")
    return _worst_fixed_fixed(L, x1, x2)


@checks.guarded
def minimum_shaft_stiffness(root_diameter, far, supports="fixed-supported", span=None, near=0.0,
                            modulus=None):
    r"""Least axial stiffness of the screw shaft over the nut travel [N/m].

    .. math::
        k_{min} = \frac{A E}{x_{far}} \quad\text{(one end fixed)}, \qquad
        k_{min} = \frac{4 A E}{L} \quad\text{(fixed-fixed, mid-span within the travel)},
        \qquad A = \frac{\pi d_r^2}{4}

    Parameters
    ----------
    root_diameter : float
        d_r [m]
    far : float
        Farthest distance of the nut from the (first) fixed bearing [m]; for fixed-fixed the
        span L itself is allowed here and then means the whole span is travelled
    supports : str
        End supports; only 'fixed-fixed' holds the shaft at both ends
    span : float, optional
        Distance between the fixed bearings L [m], for 'fixed-fixed'
    near : float
        Nearest distance of the nut from the fixed bearing [m]
    modulus : float, optional
        E [Pa]; default 'steel'

    Examples
    --------
    Fixed-fixed, the nut crossing mid-span: exactly 4 times the stiffness A·E/L of the whole
    span held at one end:

    >>> minimum_shaft_stiffness(0.02, 1.0, "fixed-fixed", span=1.0, modulus=2e11) \
    ...     / shaft_stiffness(0.02, 1.0, modulus=2e11)
    4.0

    References
    ----------
    .. [1] THK General Catalog, Ball Screw, "Axial rigidity of the screw shaft".
    .. [2] HIWIN Ball Screws Technical Information, stiffness of the screw shaft.
    """
    d = checks.positive("root_diameter", root_diameter, "m")
    E = checks.positive("modulus", material("steel")["modulus"] if modulus is None else modulus,
                        "Pa")
    if _fixed_fixed(supports):
        if span is None:
            raise InputError("span", None, "must be given for fixed-fixed")
        L = checks.positive("span", span, "m")
        x2 = checks.positive("far", far, "m")
        x1 = checks.non_negative("near", near, "m")
        if x2 > L:
            raise InputError("far", x2, f"must be <= span {L:g} m", "m")
        if x1 > x2 or x1 > L / 2 and x1 >= L:
            raise InputError("near", x1, f"must be <= far {x2:g} m and < span {L:g} m", "m")
        return _shaft_fixed_fixed(E, d, _worst_fixed_fixed(L, x1, x2), L)
    return _shaft(E, d, worst_nut_distance(far, supports, span, near))


@checks.guarded
def screw_spring_mass(root_diameter, length, density=None):
    """Mass of the length of shaft that acts as the axial spring, ρ·π·d_r²/4·ℓ [kg]: the
    fixed bearing to the nut (one end fixed), or the whole span (fixed-fixed).

    >>> round(screw_spring_mass(0.02, 1.0, 7850.0), 3)
    2.466
    """
    rho = checks.positive("density", material("steel")["density"] if density is None
                          else density, "kg/m³")
    return spring_mass(rho, checks.positive("root_diameter", root_diameter, "m"),
                       checks.positive("length", length, "m"))


@checks.guarded
def natural_frequency(stiffness, mass, spring_mass=0.0):
    r"""First axial natural frequency of the moving mass on the axial stiffness [Hz].

    .. math:: f_n = \frac{1}{2\pi}\sqrt{\frac{k}{m + m_s/3}}

    Rayleigh's energy method: a spring (here the shaft) whose velocity grows linearly from the
    fixed end to the mass moves with a third of its own mass. For a steel rod fixed at one end
    with an end mass ten times its own, this is within 0.01 % of the exact solution
    β·tan β = m_s/m (``tests/test_stiffness.py``). Rotating inertia is left out: the mode is
    that of the mass on the screw with the screw's angle held by the motor.

    Parameters
    ----------
    stiffness : float or array
        Axial stiffness k [N/m] (shaft, nut and bearings in series: :func:`series_stiffness`)
    mass : float
        Moving mass m [kg]
    spring_mass : float
        Mass of the shaft acting as spring m_s [kg] (:func:`screw_spring_mass`); 0 leaves it out

    >>> round(natural_frequency(1e8, 100.0), 2)
    159.15

    References
    ----------
    .. [1] W. T. Thomson, M. D. Dahleh, Theory of Vibration with Applications, 5th ed. (1998),
       sec. 2.3 Rayleigh energy method: the effective mass of a spring is a third of its mass.
    .. [2] HIWIN Ball Screws Technical Information: shaft, nut and bearing stiffnesses in
       series give the axial rigidity of the feed system.
    """
    k = checks.positive("stiffness", stiffness, "N/m")
    m = checks.positive("mass", mass, "kg")
    ms = checks.non_negative("spring_mass", spring_mass, "kg")
    return natural_frequency_kernel(k, m, ms)


@checks.guarded
def natural_frequency_margin(natural_frequency, servo_bandwidth, ratio=1.0):
    r"""f_n / (ratio · f_bw): how far the first axial natural frequency lies above the servo
    (velocity-loop) bandwidth, as a multiple of the required ``ratio`` (>= 1 passes).

    No published rule for the multiple was found in the sources this workbook draws on: the
    default asks only that the resonance lie above the bandwidth (ratio 1). Give the multiple
    the drive maker recommends as ``ratio``.

    >>> natural_frequency_margin(150.0, 50.0, ratio=2.0)
    1.5
    """
    return _frequency_margin(checks.positive("natural_frequency", natural_frequency, "Hz"),
                             checks.positive("servo_bandwidth", servo_bandwidth, "Hz"),
                             checks.at_least("ratio", ratio, 1.0))
