"""Engine benchmark: the engine's array path against the loop a user would write.

Five checks (buckling, critical speed, DN limit, drive torque, rating life) on N screws:

* **engine arrays** — the public functions called once with arrays (inputs validated);
* **plain Python loop** (the baseline) — the same five sums written out with floats in a
  ``for`` loop, no validation, constants and end-fixity factors looked up once, as a user
  without the library would write it;
* **bare numpy** (for information) — the same sums as numpy expressions, no validation: what the
  engine's checks cost on top of numpy.

All three are timed in this process (``time.perf_counter``, median of several runs) and must
give the same numbers. Nothing here fails on time: a busy machine only prints slower times.

    python benchmarks/engine.py
"""

import math
import statistics
import time

import numpy as np

from leadscrew.life import life_revolutions, reliability_factor
from leadscrew.speed import ARTICLE_SPEED_CONSTANT, DN_LIMIT, critical_speed_article, \
    dn_speed_limit
from leadscrew.supports import end_fixity_factor
from leadscrew.thrust import ARTICLE_BUCKLING_CONSTANT, buckling_load_article, drive_torque

N = 20_000
LEAD, EFFICIENCY, CA, FW = 0.01, 0.9, 20_000.0, 1.2


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(n=N):
    rng = np.random.default_rng(1)
    d = rng.uniform(0.008, 0.05, n)
    L = rng.uniform(0.2, 3.0, n)
    F = rng.uniform(100, 5000, n)

    def engine():
        return (buckling_load_article(d, L, "fixed-supported"),
                critical_speed_article(d, L, "fixed-fixed"),
                dn_speed_limit(d * 1.15),
                drive_torque(F, LEAD, EFFICIENCY),
                life_revolutions(CA, F, FW))

    # what a user types once: the article's constants and factors
    Kb, Fb = ARTICLE_BUCKLING_CONSTANT, end_fixity_factor("fixed-supported", "buckling")
    Kn, Fn = ARTICLE_SPEED_CONSTANT, end_fixity_factor("fixed-fixed", "critical_speed")
    dn_rads = DN_LIMIT * 2 * math.pi / 60 * 1e-3        # DN [mm·rpm] -> rad/s · m
    a1 = reliability_factor(0.90)
    torque_k = LEAD / (2 * math.pi * EFFICIENCY)

    def plain_loop():
        buck, whirl, dn, torque, life = [], [], [], [], []
        for di, Li, Fi in zip(d.tolist(), L.tolist(), F.tolist()):
            buck.append(Kb * Fb * di**4 / Li**2)
            whirl.append(Kn * Fn * di / Li**2)
            dn.append(dn_rads / (di * 1.15))
            torque.append(Fi * torque_k)
            life.append(a1 * (CA / (FW * Fi)) ** 3 * 1e6)
        return buck, whirl, dn, torque, life

    def bare_numpy():
        return (Kb * Fb * d**4 / L**2, Kn * Fn * d / L**2, dn_rads / (d * 1.15),
                F * torque_k, a1 * (CA / (FW * F)) ** 3 * 1e6)

    ref = engine()
    for name, other in (("plain loop", plain_loop()), ("bare numpy", bare_numpy())):
        for a, b in zip(ref, other):
            if not np.allclose(a, np.asarray(b), rtol=1e-12, atol=0):
                raise RuntimeError(f"{name} does not give the engine's numbers")

    t_engine = median_time(engine, 21)
    t_loop = median_time(plain_loop, 7)
    t_numpy = median_time(bare_numpy, 21)
    print(f"   {n:,} screws x 5 checks (buckling, critical speed, DN, torque, life); "
          f"medians, same run")
    print(f"   engine arrays (validated)   {t_engine * 1e3:8.2f} ms")
    print(f"   plain Python loop           {t_loop * 1e3:8.2f} ms   "
          f"loop / engine = {t_loop / t_engine:5.1f}x   (the baseline)")
    print(f"   bare numpy, no validation   {t_numpy * 1e3:8.2f} ms   "
          f"engine / numpy = {t_engine / t_numpy:5.1f}x   (the price of the checks)")


if __name__ == "__main__":
    main()
