"""The drive: reflected inertia, torque in each phase, peak and RMS torque, speed and power.

Two torque models (:data:`TORQUE_MODELS`), named in every report and workbook:

* ``"physical"`` (the default) follows the power flow. Where the motor drives the load
  (F·v > 0) the nut force passes through the forward efficiency, T = F·l/(2π·η1); where the
  load drives the screw back (lowering a load, braking a move, F·v < 0) through the backward
  efficiency, T = F·l·η2/(2π): the load helps, and for a self-locking thread (η2 < 0) the motor
  must drive it down, Shigley's lowering torque. Holding (no motion) needs F·l·max(η2, 0)/(2π).
  The load's inertia force m·a is part of the nut force and passes through the thread like any
  other force; only the rotating parts (rotor, coupling, screw) add J·α directly. The reducer
  follows the same power flow (1/η_g driving, η_g back-driven).
* ``"catalogue"`` is THK's selection procedure, which reproduces its printed examples: every
  force other than the load's inertia through 1/η in every phase, and the whole inertia,
  the load's reflected m·(l/2π)² included, times α without the screw efficiency.

All values in SI units.
"""

from dataclasses import dataclass

import numpy as np

from . import checks, schema
from .data import material
from .errors import InputError
from .formula import absolute, formula, largest, maximum, peak_abs, pi, sumproduct, where
from .motion import Axis, PhaseTable, time_rms
# the drive-torque models are the input schema's vocabulary
from .schema import TORQUE_MODELS
from .thrust import torque

__all__ = ["load_inertia", "screw_inertia", "Motor", "DriveResult", "drive_torques",
           "TORQUE_MODELS"]


@formula
def _load_inertia(mass, lead):
    return mass * (lead / (2 * pi)) ** 2


@checks.guarded
def load_inertia(mass, lead):
    r"""Inertia of a linearly moving mass reflected to the screw, J = m·(l/2π)² [kg·m²].

    >>> round(load_inertia(80, 0.040) * 1e3, 3)   # THK transfer axis, kg·m² x 1e3
    3.242

    References
    ----------
    .. [1] THK General Catalog, Ball Screw, "Studying the rotational torque".
    """
    m = checks.positive("mass", mass, "kg")
    l = checks.positive("lead", lead, "m")
    return _load_inertia(m, l)


@formula
def screw_inertia_kernel(density, diameter, length):
    """Rotational inertia of a solid cylinder, π·ρ·d⁴·L/32 [kg·m²]."""
    return pi * density * diameter**4 * length / 32


@checks.guarded
def screw_inertia(diameter, length, density=None):
    r"""Inertia of a screw shaft as a solid cylinder, J = π·ρ·d⁴·L/32 [kg·m²].

    Parameters
    ----------
    diameter : float
        Effective diameter d [m]: the nominal diameter gives an upper bound, the catalogue's
        inertia per length (THK: 1.23e-3 kg·cm²/mm for WTF2040) is better when known
    length : float
        Shaft length L [m]
    density : float, optional
        ρ [kg/m³]; default 'steel'

    >>> round(screw_inertia(0.040, 1.0, 7800) * 1e4, 1)   # kg·cm², Mitsubishi: 19.6
    19.6
    """
    d = checks.positive("diameter", diameter, "m")
    L = checks.positive("length", length, "m")
    rho = checks.positive("density", material("steel")["density"] if density is None else density,
                          "kg/m³")
    return screw_inertia_kernel(rho, d, L)


@formula
def inertia_at_motor(coupling_inertia, screw_inertia, mass, lead, gear_ratio):
    """Coupling, screw and load inertia at the motor, rotor excluded [kg·m²]."""
    return coupling_inertia + (screw_inertia + _load_inertia(mass, lead)) / gear_ratio**2


@formula
def total_inertia(rotor_inertia, load_inertia):
    """Inertia the motor drives, rotor + load at the motor [kg·m²]."""
    return rotor_inertia + load_inertia


@formula
def phase_torque(force, mass, acceleration, direction, lead, efficiency, back_efficiency,
                 preload_torque, bearing_torque, gear_ratio, gear_efficiency, total_inertia,
                 physical):
    """Motor torque of one phase, signed along the axis: ``physical`` 1 follows the power flow
    (module docstring), 0 is THK's catalogue procedure."""
    alpha = acceleration * 2 * pi / lead * gear_ratio
    drags = direction * (preload_torque + bearing_torque)
    catalogue = ((torque(force - mass * acceleration, lead, efficiency) + drags)
                 / (gear_ratio * gear_efficiency) + total_inertia * alpha)
    power = force * direction
    through = where(power > 0, 1 / efficiency,
                    where(power < 0, back_efficiency, maximum(back_efficiency, 0)))
    screw = force * lead / (2 * pi) * through + drags
    gear = where(screw * direction > 0, 1 / gear_efficiency, gear_efficiency)
    rotating = total_inertia - _load_inertia(mass, lead) / gear_ratio**2
    return where(physical > 0, screw * gear / gear_ratio + rotating * alpha, catalogue)


@formula
def motor_speed(linear_speed, lead, gear_ratio):
    """Motor speed of a linear speed through the screw and the gear, v·2π/lead·i [rad/s]."""
    return linear_speed * 2 * pi / lead * gear_ratio


@formula
def phase_power(torque, motor_speed):
    """Motor shaft power of a phase, |T|·ω [W]."""
    return absolute(torque) * motor_speed


@formula
def phase_energy(torque, direction, distance, lead, gear_ratio):
    """Work the motor does in one phase, W = T·θ with θ = ±distance·2π·i/lead its signed
    rotation [J]: negative where the load drives the motor (it brakes and regenerates)."""
    return torque * direction * distance * 2 * pi / lead * gear_ratio


@formula
def regenerated(energy):
    """Energy returned to the drive per cycle, the sum of the phases' negative work [J]."""
    return -sumproduct((energy < 0) * 1, energy)


@formula
def inertia_ratio(load_inertia, rotor_inertia):
    """Load inertia at the motor over the rotor inertia."""
    return load_inertia / rotor_inertia


@dataclass(frozen=True)
class Motor:
    """A motor and its coupling to the screw.

    Parameters
    ----------
    rotor_inertia : float
        J_m [kg·m²]
    rated_torque, peak_torque : float, optional
        Continuous and peak torque [N·m] (for the sizing checks)
    max_speed : float, optional
        Top speed [rad/s]
    coupling_inertia : float
        J_c [kg·m²]
    gear_ratio : float
        Motor revolutions per screw revolution i >= ... > 0
    gear_efficiency : float
        Efficiency of the reducer, in (0, 1]
    counts_per_rev : float, optional
        Encoder counts or full steps per motor revolution
    microsteps : float
        Microsteps per step (1 for servos)
    inertia_ratio_limit : float
        Largest load-to-rotor inertia ratio the drive accepts (servo makers quote 5-30)
    """

    rotor_inertia: float
    rated_torque: float = None
    peak_torque: float = None
    max_speed: float = None
    coupling_inertia: float = 0.0
    gear_ratio: float = 1.0
    gear_efficiency: float = 1.0
    counts_per_rev: float = None
    microsteps: float = 1.0
    inertia_ratio_limit: float = 10.0

    def __post_init__(self):
        schema.validate("motor", self)


@dataclass(frozen=True)
class DriveResult:
    """Motor torque and speed in each phase and their summaries."""

    names: tuple
    times: np.ndarray
    torque: np.ndarray          # motor torque per phase [N·m]
    motor_speed: np.ndarray     # peak |motor speed| per phase [rad/s]
    inertia_load: float         # everything but the rotor, at the motor [kg·m²]
    inertia_motor: float        # rotor [kg·m²]
    acceleration: float         # angular acceleration of the motor [rad/s²]

    @property
    def peak_torque(self):
        return float(peak_abs(self.torque))

    @property
    def rms_torque(self):
        r"""T_rms = √(Σ T_i² t_i / Σ t_i) over the whole cycle [N·m]."""
        return float(time_rms(self.torque, self.times))

    @property
    def max_speed(self):
        return float(largest(self.motor_speed))

    @property
    def peak_power(self):
        """Largest |T·ω| at the end of a phase [W]."""
        return float(largest(phase_power(self.torque, self.motor_speed)))

    @property
    def inertia_ratio(self):
        return inertia_ratio(self.inertia_load, self.inertia_motor) if self.inertia_motor > 0 \
            else np.inf

    def to_frame(self):
        import pandas as pd
        return pd.DataFrame({"time [s]": self.times, "motor torque [N·m]": self.torque,
                             "motor speed [rpm]": self.motor_speed * 60 / (2 * np.pi)},
                            index=pd.Index(self.names, name="phase"))


@checks.guarded
@checks.guarded
def drive_torques(phase_table, axis, lead, efficiency, motor, *, screw_inertia=0.0,
                  preload_torque=0.0, bearing_torque=0.0, back_efficiency=None,
                  model="physical"):
    r"""Motor torque in each phase of a cycle, with peak, RMS, speed, power and inertia ratio.

    ``model="catalogue"`` (THK):

    .. math::
        T_i = \frac{1}{i\,\eta_g}\left[\frac{(F_i - m a_i)\, l}{2\pi\eta} + T_{pre} + T_b\right]
              + \left(J_m + J_c + \frac{J_s + m (l/2\pi)^2}{i^2}\right)\alpha_i

    ``model="physical"`` (default): the whole nut force F_i through η1 where the motor drives,
    through η2 where the load drives back (module docstring), and (J_m + J_c + J_s/i²)·α_i.

    Parameters
    ----------
    phase_table : PhaseTable
        From :func:`leadscrew.motion.phases`
    axis : Axis
        The moving mass m
    lead : float
        Lead l [m]
    efficiency : float
        Screw efficiency η in (0, 1]
    motor : Motor
    back_efficiency : float, optional
        Backward efficiency η2 <= 1 (negative: self-locking); default 2 − 1/η, the value
        of a thread whose friction angle gives η (Shigley, power screws)
    model : str
        One of :data:`TORQUE_MODELS`
    screw_inertia : float
        J_s [kg·m²] (:func:`screw_inertia`)
    preload_torque, bearing_torque : float
        Nut preload drag and support-bearing drag at the screw [N·m]

    Notes
    -----
    The friction, gravity and process parts of each phase force, F_i − m·a_i, pass through the
    efficiency; preload and bearing drag oppose motion (they are counted positive in moving
    phases, with the sign of the motion). Dwell phases carry only the static (holding) force.

    References
    ----------
    .. [1] THK General Catalog, Ball Screw, "Studying the rotational torque" and selection
       example "high-speed transfer equipment" (T_rms = 1305 N·mm), the catalogue model.
    .. [2] Shigley's Mechanical Engineering Design, power screws: raising and lowering torque,
       self-locking, the physical model.
    """
    checks.instance("phase_table", phase_table, PhaseTable)
    checks.instance("axis", axis, Axis)
    checks.instance("motor", motor, Motor)
    l = checks.scalar("lead", checks.positive("lead", lead, "m"))
    eta = checks.scalar("efficiency", checks.fraction("efficiency", efficiency))
    checks.choice("model", model, TORQUE_MODELS)
    eta2 = 2 - 1 / eta if back_efficiency is None else back_efficiency
    eta2 = checks.scalar("back_efficiency", eta2)
    if eta2 > 1:
        raise InputError("back_efficiency", eta2, "must be <= 1")
    physical = 1.0 if model == "physical" else 0.0
    Js = checks.non_negative("screw_inertia", screw_inertia, "kg·m²")
    Tp = checks.non_negative("preload_torque", preload_torque, "N·m")
    Tb = checks.non_negative("bearing_torque", bearing_torque, "N·m")
    i, eg = motor.gear_ratio, motor.gear_efficiency
    J_load = inertia_at_motor(motor.coupling_inertia, Js, axis.mass, l, i)
    J_total = total_inertia(motor.rotor_inertia, J_load)
    names, times, torques, speeds = [], [], [], []
    alpha_max = 0.0
    for p in phase_table:
        alpha = p.acceleration * 2 * pi / l * i          # motor angular acceleration
        torques.append(phase_torque(p.force, axis.mass, p.acceleration, p.direction, l, eta,
                                    eta2, Tp, Tb, i, eg, J_total, physical))
        speeds.append(motor_speed(p.max_speed, l, i))
        names.append(p.name)
        times.append(p.time)
        alpha_max = max(alpha_max, abs(alpha))
    return DriveResult(tuple(names), np.array(times), np.array(torques), np.array(speeds),
                       J_load, motor.rotor_inertia, alpha_max)
