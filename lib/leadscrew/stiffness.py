"""Axial stiffness of a screw axis: shaft, nut and support bearings in series. SI units."""

import functools

import numpy as np

from . import checks
from .data import material
from .errors import InputError
from .formula import formula, pi
from .supports import end_supports

__all__ = ["shaft_stiffness", "series_stiffness", "axial_lost_motion"]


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
def _in_series(k1, k2):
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
    return functools.reduce(_in_series, parts)


@checks.guarded
def axial_lost_motion(force, stiffness):
    """Elastic axial displacement of the nut under a force, δ = F/k [m] (HIWIN)."""
    return checks.finite("force", force, "N") / checks.positive("stiffness", stiffness, "N/m")
