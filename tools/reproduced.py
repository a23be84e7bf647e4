"""Write docs/reproduced.md: the published numbers the library reproduces, with its values.

Each row runs the library on a published example and states the source, the quantity, the
published value, the computed value and the tolerance the source's rounding allows. The table is
regenerated and checked by tests/test_reproduced.py, so it cannot drift from the code.

    python tools/reproduced.py            # rewrite docs/reproduced.md
"""

import math
import pathlib

from leadscrew.accuracy import error_budget, lead_deviation, travel_variation
from leadscrew.drive import Motor, drive_torques, load_inertia, screw_inertia
from leadscrew.life import (equivalent_load, life_hours, life_revolutions, preloaded_load,
                            rating_on_revolution_basis, required_dynamic_rating)
from leadscrew.motion import Axis, MoveProfile, phases
from leadscrew.resolution import travel_per_degree
from leadscrew.backlash import load_positions, preload_lost_load
from leadscrew.nuts import bearing_pressure, thread_bearing_area
from leadscrew.stiffness import minimum_shaft_stiffness
from leadscrew.speed import (allowable_speed, critical_speed_article, critical_speed_beam,
                             critical_speed_constant, dn_speed_limit, modulus_from_speed_constant)
from leadscrew.threads import lower_torque, raise_torque
from leadscrew.thrust import (buckling_constant, buckling_load_euler, drive_torque,
                              modulus_from_buckling_constant)
from leadscrew.units import deg, inch, kg_cm2, lb_in3, lbf, lbf_in, mm, psi, rpm, um

ARTICLE = "Machine Design (2009), the article"
EULER = "Euler column, I = πd⁴/64 (Timoshenko & Gere 1961): check of the article's 14.03e6"
BEAM = "Pinned beam, Blevins (1979) table 8-1: check of the article's 4.76e6"
WHITE_PAPER = "White paper '10 Steps to Achieve Optimal Ball Screw Selection', step 7"
THK = "THK General Catalog, Ball Screw: example 'High-speed Transfer Equipment'"
THK_ACC = "THK General Catalog, Ball Screw, p. A-678, Table 1 (JIS B 1192-1997)"
HIWIN_PRELOAD = "HIWIN Ballscrews BS-08-2-EN-1704-K, sec. 3.7.2 b, F 3.6 and F 3.7"
BASIS = "Derivation: cube law, life on 10^6 in of travel against 10^6 revolutions"
SHIGLEY_BEARING = ("Shigley 9th ed. eq. (8-10) with the inputs of ex. 8-1 (hand derivation; "
                   "the printed answer not seen)")
THK_RIGIDITY = ("THK axial rigidity of the screw shaft, fixed-fixed, k = AEL/(ab) at a = b = L/2 "
                "(derivation 4AE/L)")


def _thk_cycle():
    axis = Axis(80, friction=0.003, guide_resistance=15)
    t = phases(axis, MoveProfile(1.0, 1.0, ramp_time=0.15, dwell=2.6))
    d = drive_torques(t, axis, 0.040, 0.9, Motor(1e-3), screw_inertia=1.23e-3 * kg_cm2 * 1200,
                      model="catalogue")
    return t, d


def rows():
    """(source, quantity, unit, published, computed, relative tolerance)."""
    t, d = _thk_cycle()
    return [
        (ARTICLE, "drive torque, 100 lb, 0.2-in lead, 40 %", "lbf·in", 8,
         drive_torque(100 * lbf, 0.2 * inch, 0.4) / lbf_in, 0.01),
        (ARTICLE, "drive torque, 100 lb, 0.5-in lead, 40 %", "lbf·in", 20,
         drive_torque(100 * lbf, 0.5 * inch, 0.4) / lbf_in, 0.01),
        (ARTICLE, "travel per degree, 0.5-in lead", "in", 0.0014,
         travel_per_degree(0.5 * inch) / inch, 0.04),
        (ARTICLE, "travel per degree, 0.2-in lead", "in", 0.0006,
         travel_per_degree(0.2 * inch) / inch, 0.08),
        (ARTICLE, "load position after +10.0 in and back to 5.0 in, 0.010 in backlash", "in",
         5.010, float(load_positions([0, 10 * inch, 5 * inch], 0.01 * inch)[-1]) / inch, 1e-9),
        (ARTICLE + " (reader's letter)", "modulus implied by 14.03e6", "psi", 29e6,
         modulus_from_buckling_constant() / psi, 0.005),
        (ARTICLE + " (reader's letter)", "modulus implied by 4.76e6 (0.283 lb/in³)", "psi",
         30e6, modulus_from_speed_constant(density=0.283 * lb_in3) / psi, 0.005),
        (EULER, "π³E/64 at E = 29.0e6 psi", "psi", 14.05e6,
         buckling_constant(29e6 * psi) / psi, 0.0005),
        (BEAM, "speed constant at E = 30e6 psi", "rpm·in", 4.77e6,
         critical_speed_constant(30e6 * psi, 0.283 * lb_in3) / (rpm * inch), 0.0015),
        (WHITE_PAPER, "critical speed, 1-in root, 100 in, fixed-fixed", "Hz",
         18, critical_speed_article(inch, 100 * inch, "fixed-fixed") / (2 * math.pi), 0.03),
        (WHITE_PAPER, "critical speed, 1-in root, 100 in, supported", "Hz",
         8, critical_speed_article(inch, 100 * inch, "supported-supported") / (2 * math.pi),
         0.03),
        (THK, "axial load, accelerating", "N", 550, t.forces[0], 0.002),
        (THK, "axial load, uniform motion", "N", 17, t.forces[1], 0.03),
        (THK, "axial load, decelerating", "N", -516, t.forces[2], 0.002),
        (THK, "buckling load, fixed-fixed, 1100 mm", "N", 15_500,
         buckling_load_euler(17.5 * mm, 1.1, "fixed-fixed", modulus=206e9, convention="thk",
                             safety_factor=2), 0.005),
        (THK, "permissible speed, fixed-supported (0.8 N_c)", "rpm", 2180,
         allowable_speed(critical_speed_beam(17.5 * mm, 1.1, "fixed-supported", modulus=206e9,
                                             density=7850, convention="thk")) / rpm, 0.005),
        (THK, "DN limit, D = 20.75 mm", "rpm", 3370, dn_speed_limit(20.75 * mm) / rpm, 0.002),
        (THK, "equivalent load, per direction", "N", 225,
         equivalent_load(t.forces, t.distances), 0.002),
        (THK, "equivalent load, all phases", "N", 283.5,
         equivalent_load(t.forces, t.distances, "all-phase"), 0.002),
        (THK, "life, fw = 1.5", "rev", 4.1e9, life_revolutions(5400, 225, 1.5), 0.01),
        (THK, "inertia of load and screw", "kg·m²", 3.39e-3,
         d.inertia_load, 0.0015),
        (THK, "RMS motor torque", "N·mm", 1305, d.rms_torque * 1e3, 0.004),
        ("MISUMI e-catalog 2025 p. 1676", "allowable axial load, 12.5 mm root, 820 mm", "N",
         3630, buckling_load_euler(12.5 * mm, 0.82, "fixed-supported", modulus=2.06e11,
                                   convention="thk", safety_factor=2), 0.003),
        ("MISUMI e-catalog 2025 p. 1678", "life hours, C 4400 N, Pm 250 N, 2118 rpm", "h",
         24_824, life_hours(life_revolutions(4400, 250, 1.2), 2118 * rpm), 2e-4),
        ("MITCalc ball-screw sheet", "required dynamic rating, 20,000 h", "N", 17_073.1,
         required_dynamic_rating(1000, 20_000 * 60 * 2400, 1.2), 1e-5),
        ("MITCalc ball-screw sheet", "drive torque, 1000 N, 20 mm, η 0.9484", "N·m", 3.3564,
         drive_torque(1000, 0.020, 0.9484), 1e-4),
        ("FANUC B-65262EN/03 sec. 3.2.1", "load torque, 612.5 N, 20 mm, η 0.9, +0.8 N·m", "N·m",
         3.0, drive_torque(612.5, 0.020, 0.9) + 0.8, 0.017),
        ("Shigley solutions manual, problem 8-4", "raise torque with collar", "N·m", 16.23,
         raise_torque(6000, 5 * mm, 22.5 * mm, 0.08, 0.0, collar_friction=0.05,
                      collar_diameter=40 * mm), 0.0005),
        ("Shigley solutions manual, problem 8-4", "lower torque with collar", "N·m", 6.622,
         lower_torque(6000, 5 * mm, 22.5 * mm, 0.08, 0.0, collar_friction=0.05,
                      collar_diameter=40 * mm), 0.0002),
        ("Shigley solutions manual, problem 8-6", "Acme raise torque, 2500 lbf", "lbf·in", 377.6,
         raise_torque(2500 * lbf, 0.5 * inch, 2.75 * inch, 0.05, 14.5 * deg) / lbf_in, 0.0002),
        ("Adaptive Books Statics sec. 5.6", "square-thread jack, 10,000 lb", "lbf·in", 2840,
         raise_torque(10_000 * lbf, 0.5 * inch, 2 * inch, 0.2, 0.0) / lbf_in, 0.001),
        ("Mott, Machine Elements 4th ed., ex. 17-1", "Acme raise torque, 12,500 lb", "lbf·in",
         1809, raise_torque(12_500 * lbf, 0.25 * inch, 1.3429 * inch, 0.15, 14.5 * deg) / lbf_in,
         0.005),
        ("Yaskawa Σ-V-MD manual sec. 2.2.2", "reflected linear inertia JL1 (gear 2:1)", "kg·m²",
         1.58e-4, load_inertia(250, 0.01) / 4, 0.004),
        ("Yaskawa Σ-V-MD manual sec. 2.2.2", "screw inertia at motor JB", "kg·m²", 0.31e-4,
         screw_inertia(0.02, 1.0, 7870) / 4, 0.02),
        ("Mitsubishi MDS-B-SVJ2 sec. 11-5-1", "screw inertia, 40 × 1000 mm", "kg·cm²", 19.6,
         screw_inertia(0.04, 1.0, 7800) / kg_cm2, 0.003),
        (THK_ACC, "C0 ep, travel up to 100 mm", "µm", 3, lead_deviation(0.1, "C0", "JIS") / um,
         1e-9),
        (THK_ACC, "C3 ep, travel up to 100 mm", "µm", 8, lead_deviation(0.1, "C3", "JIS") / um,
         1e-9),
        (THK_ACC, "C5 ep, travel 100-200 mm", "µm", 20, lead_deviation(0.2, "C5", "JIS") / um,
         1e-9),
        (THK_ACC, "C1 ep, travel 3150-4000 mm", "µm", 30,
         lead_deviation(4.0, "C1", "JIS") / um, 1e-9),
        (THK_ACC, "C2 fluctuation vu, travel 1000-1250 mm", "µm", 11,
         travel_variation(1.2, "C2", "JIS") / um, 1e-9),
        (THK_ACC, "C8 travel error over 300 mm", "µm", 100,
         lead_deviation(0.3, "C8", "JIS") / um, 1e-9),
        (THK_ACC, "C3 budget over 1000 mm, ep + vu (21 + 15)", "µm", 36,
         error_budget(1.0, "C3", standard="JIS").summary()["accuracy (worst case)"] / um,
         1e-9),
        (BASIS, "life ratio of a 0.250-in lead on the inch basis", "-", 4.0,
         life_revolutions(rating_on_revolution_basis(1000.0, 0.25 * inch, "1e6 in"), 200.0, 1.0)
         / life_revolutions(1000.0, 200.0, 1.0), 1e-12),
        (HIWIN_PRELOAD, "lift-off load of a 300 N preload, 2^(3/2)·Fpr", "N", 848.5,
         preload_lost_load(300.0), 1e-4),
        (HIWIN_PRELOAD, "load on the preloaded half at lift-off", "N", 848.5,
         float(preloaded_load(848.5, 300.0)), 1e-4),
        (SHIGLEY_BEARING, "bearing pressure, 32 × 4 mm double start, first thread 0.38 × 6.4 kN",
         "MPa", 12.90, bearing_pressure(0.38 * 6400, thread_bearing_area(
             32 * mm, 30 * mm, 4 * mm, 8 * mm, starts=2)) / 1e6, 0.0004),
        (THK_RIGIDITY, "least shaft stiffness, 17.5 mm root, 1100 mm, E = 2.06e5 N/mm²", "N/µm",
         180.2, minimum_shaft_stiffness(17.5 * mm, 1.1, "fixed-fixed", span=1.1,
                                        modulus=2.06e11) / 1e6, 0.0003),
    ]


def _fmt(x):
    return f"{x:.6g}"


def markdown():
    lines = ["# What the tests reproduce", "",
             "Published numbers and the library's values for the same inputs (generated by "
             "`tools/reproduced.py`, checked by `tests/test_reproduced.py`). The tolerance is what "
             "the source's rounding allows. Sources and excerpts: `docs/worked-examples-found.md`.",
             "", "| source | quantity | unit | published | computed | tolerance |",
             "| --- | --- | --- | --- | --- | --- |"]
    for source, quantity, unit, pub, got, tol in rows():
        lines.append(f"| {source} | {quantity} | {unit} | {_fmt(pub)} | {_fmt(got)} | "
                     f"{tol:.2g} |")
    return "\n".join(lines) + "\n"


PATH = pathlib.Path(__file__).resolve().parents[1] / "docs" / "reproduced.md"

if __name__ == "__main__":
    PATH.write_text(markdown(), encoding="utf-8")
    print(f"wrote {PATH}")
