"""Resolution: travel per degree, per motor step or encoder count, lead trade-offs, wind-up.

All values in SI units; angles in radians except where a name says degree.
"""

from dataclasses import dataclass

import numpy as np

from . import checks
from .data import material
from .formula import formula, pi

__all__ = ["travel_per_degree", "linear_resolution", "max_lead_for_resolution",
           "LeadTradeoff", "lead_tradeoff", "torsional_windup", "windup_lost_motion"]


@formula
def _per_degree(lead):
    return lead / 360


@checks.guarded
def travel_per_degree(lead):
    r"""Linear travel for one degree of screw rotation, l/360 [m/deg].

    Parameters
    ----------
    lead : float or array
        Lead l [m]

    Examples
    --------
    The article's comparison: 0.5-in lead 0.0014 in, 0.2-in lead 0.0006 in per degree:

    >>> from leadscrew.units import inch
    >>> round(travel_per_degree(0.5 * inch) / inch, 4), round(travel_per_degree(0.2 * inch) / inch, 4)
    (0.0014, 0.0006)

    References
    ----------
    .. [1] Machine Design (2009), section Resolution.
    """
    return _per_degree(checks.positive("lead", lead, "m"))


@formula
def resolution(lead, counts_per_rev, microsteps, gear_ratio):
    """Linear travel per count of the feedback, lead/(counts·microsteps·gear) [m]."""
    return lead / (counts_per_rev * microsteps * gear_ratio)


def _drive(counts_per_rev, microsteps, gear_ratio):
    return (checks.positive("counts_per_rev", counts_per_rev),
            checks.at_least("microsteps", microsteps, 1.0),
            checks.positive("gear_ratio", gear_ratio))


@checks.guarded
def linear_resolution(lead, counts_per_rev, microsteps=1, gear_ratio=1.0):
    r"""Smallest commanded linear increment of a screw drive [m].

    .. math::
        \Delta x = \frac{l}{n_{counts} \, m \, i}

    Parameters
    ----------
    lead : float or array
        Lead l [m]
    counts_per_rev : float
        Full motor steps (200 for a 1.8° stepper) or encoder counts per motor revolution [-]
    microsteps : float
        Microsteps per full step, m >= 1 [-] (1 for a servo encoder)
    gear_ratio : float
        Motor revolutions per screw revolution, i [-] (a reducer of 3:1 is 3)

    Notes
    -----
    A commanded resolution; what the load really achieves is also limited by friction,
    break-away torque, preload, microstep accuracy and shaft wind-up (the article's caution for
    moves under 0.001 in).

    Examples
    --------
    A 1.8° stepper, 10 microsteps, 0.2-in lead: 0.0001 in per microstep:

    >>> from leadscrew.units import inch
    >>> round(linear_resolution(0.2 * inch, 200, 10) / inch, 6)
    0.0001

    References
    ----------
    .. [1] Machine Design (2009), section Resolution.
    """
    l = checks.positive("lead", lead, "m")
    return resolution(l, *_drive(counts_per_rev, microsteps, gear_ratio))


@checks.guarded
def max_lead_for_resolution(resolution, counts_per_rev, microsteps=1, gear_ratio=1.0):
    r"""Largest lead that still meets a required linear resolution, l = Δx·n·m·i [m].

    The inverse of :func:`linear_resolution`.

    >>> from leadscrew.units import inch
    >>> round(max_lead_for_resolution(0.0001 * inch, 200, 10) / inch, 6)
    0.2

    Source: Machine Design (2009), section Resolution (inverse of the increment per count).
    """
    dx = checks.positive("resolution", resolution, "m")
    n, m, i = _drive(counts_per_rev, microsteps, gear_ratio)
    return dx * n * m * i


@dataclass(frozen=True)
class LeadTradeoff:
    """Speed, force and resolution of a drive as functions of the lead (arrays over ``lead``)."""

    lead: np.ndarray            # [m]
    max_speed: np.ndarray       # linear speed at the motor's top speed [m/s]
    max_force: np.ndarray       # thrust at the motor's rated torque [N]
    resolution: np.ndarray      # linear increment per count [m]

    def to_frame(self):
        import pandas as pd
        return pd.DataFrame({"lead [m]": self.lead, "max speed [m/s]": self.max_speed,
                             "max force [N]": self.max_force, "resolution [m]": self.resolution})


@checks.guarded
@checks.guarded
def lead_tradeoff(lead, motor_speed, motor_torque, efficiency, counts_per_rev, microsteps=1,
                  gear_ratio=1.0):
    r"""What a longer lead gains in speed it loses in force and resolution.

    .. math::
        v = \frac{l \, \omega_m}{2\pi i}, \qquad
        F = \frac{2\pi \eta \, i \, T_m}{l}, \qquad \Delta x = \frac{l}{n \, m \, i}

    Parameters
    ----------
    lead : float or array
        Leads to compare [m]
    motor_speed : float
        Top motor speed ω_m [rad/s]
    motor_torque : float
        Available motor torque T_m [N·m]
    efficiency : float
        Screw efficiency η in (0, 1]
    counts_per_rev, microsteps, gear_ratio
        As in :func:`linear_resolution`

    Examples
    --------
    >>> from leadscrew.units import rpm
    >>> t = lead_tradeoff([0.005, 0.010], 3000 * rpm, 1.0, 0.9, 10000)
    >>> [round(float(v), 3) for v in t.max_speed], [round(f) for f in t.max_force]
    ([0.25, 0.5], [1131, 565])

    References
    ----------
    .. [1] Machine Design (2009), sections Speed, Thrust and Resolution.
    """
    l = np.atleast_1d(checks.positive("lead", lead, "m"))
    w = checks.scalar("motor_speed", checks.positive("motor_speed", motor_speed, "rad/s"))
    T = checks.scalar("motor_torque", checks.positive("motor_torque", motor_torque, "N·m"))
    eta = checks.fraction("efficiency", efficiency)
    n, m, i = _drive(counts_per_rev, microsteps, gear_ratio)
    return LeadTradeoff(l, l * w / (2 * pi * i), 2 * pi * eta * i * T / l,
                        resolution(l, n, m, i))


@formula
def _windup(torque, length, diameter, shear_modulus):
    return 32 * torque * length / (shear_modulus * pi * diameter**4)


@checks.guarded
def torsional_windup(torque, length, root_diameter, shear_modulus=None):
    r"""Twist of a screw shaft under its drive torque, θ = T·L/(G·J), J = π·d⁴/32 [rad].

    Parameters
    ----------
    torque : float or array
        Torque carried by the shaft T [N·m]
    length : float or array
        Shaft length from the drive to the nut, L [m]
    root_diameter : float
        Root diameter d [m] (conservative: the threads add some stiffness)
    shear_modulus : float, optional
        G [Pa]; default that of 'steel' in ``data/materials.csv`` (79.3 GPa)

    Examples
    --------
    1 N·m over 1 m of 16 mm root: 0.00196 rad (0.112°):

    >>> round(torsional_windup(1.0, 1.0, 0.016), 5)
    0.00196

    References
    ----------
    .. [1] Shigley's Mechanical Engineering Design, 10th ed., eq. 4-35 (θ = TL/GJ).
    """
    T = checks.finite("torque", torque, "N·m")
    L = checks.positive("length", length, "m")
    d = checks.positive("root_diameter", root_diameter, "m")
    G = checks.positive("shear_modulus",
                        material("steel")["shear_modulus"] if shear_modulus is None
                        else shear_modulus, "Pa")
    return _windup(T, L, d, G)


@formula
def windup_motion(torque, length, diameter, shear_modulus, lead):
    """Linear lost motion from the shaft's wind-up under a torque, θ·lead/(2π) [m]."""
    return _windup.kernel(torque, length, diameter, shear_modulus) * lead / (2 * pi)


@checks.guarded
def windup_lost_motion(torque, length, root_diameter, lead, shear_modulus=None):
    r"""Linear lost motion from shaft wind-up, Δx = θ·l/(2π) [m].

    >>> round(windup_lost_motion(1.0, 1.0, 0.016, 0.005) * 1e6, 2)   # µm
    1.56

    Source: Shigley's Mechanical Engineering Design, 10th ed., eq. 4-35; Machine Design (2009), section Resolution (torsional twist of long screws).
    """
    l = checks.positive("lead", lead, "m")
    return torsional_windup(torque, length, root_diameter, shear_modulus) * l / (2 * pi)
