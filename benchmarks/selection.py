"""Catalogue screen: ``leadscrew.selection.screen`` against the loop a user would write.

Candidates: the 72 ball screws of the catalogue (2 m long, THK steel) x the two support pairs of
the THK transfer axis (data/cases/thk_transfer.toml, with its motor and duty cycle) x a grid of
spans, at about 1,000 and 100,000 candidates.

The baseline is a plain Python loop over the candidates that calls the library's public scalar
checks for each one — buckling and root section (leadscrew.thrust), critical speed, the 80 %
rule and the DN limit (leadscrew.speed), static safety (leadscrew.thrust), rating life
(leadscrew.life), and peak and RMS torque, motor speed and inertia ratio (leadscrew.drive
.drive_torques) — and computes the ten margins. The duty cycle, the equivalent load, each
screw's material, mean speed and inertia are worked out once, outside the loop. A careful user
also hoists the eight checks that depend on the screw only out of the loop over mountings (once
per screw, then buckling and critical speed per candidate): the "hoisted loop", printed beside.
Both loops give the screen's margins (checked to 1e-8). The screen does more besides (here the
resolution check and whether the axis fits on the screw; preload, nut rating, backlash and
accuracy where they apply), so the ratios understate its lead rather than inflate it.

At ~1,000 candidates the loops are timed in full (medians); at 100,000 on a random sample of
the candidates, in chunks, the median chunk's time per candidate scaled to the full count (the
cost per candidate does not depend on the count; the hoisted loop's once-per-screw part is
timed in full). The screen is also timed at ~1,000,000 candidates (the default, at once: the
grid is smaller than ``selection.CHUNK``) against the same grid in blocks of ``BLOCKS``
candidates (``chunk=``, what a larger grid does), the two alternated (medians; each result
kept until the next is made, as a caller does), and the dense margin table of that result,
which a screen builds only when it is first asked for (``result.margins``; the ranking does
not need it). Then the ranking table's first rows at
that size (what ``candidate_table`` and notebook 07 show): ``to_frame(top=20)``, built from
those rows' indices alone, against the plain ``to_frame().head(20)``. Issue 12's targets,
printed beside the times: 1e6 candidates <= 0.5 s, the frame of the top rows <= 50 ms.
Nothing here fails on time.

    python benchmarks/selection.py
"""

import statistics
import time

import numpy as np

from leadscrew.cases import load_case
from leadscrew.data import data_dir, material
from leadscrew.drive import drive_torques, screw_inertia
from leadscrew.life import equivalent_load, life_hours, life_revolutions, mean_speed
from leadscrew.motion import phases
from leadscrew.selection import CHECKS, catalogue_candidates, screen
from leadscrew.speed import allowable_speed, critical_speed_article, critical_speed_beam, \
    dn_speed_limit, screw_speed
from leadscrew.thrust import buckling_load_article, buckling_load_euler, root_section_load, \
    static_safety_factor

SPANS = (7, 700, 7000)          # x 72 screws x 2 support pairs: 1,008 / 100,800 / 1,008,000
LOOP_SAMPLE = 5_000             # candidates of the 100,000 the loops are timed on ...
LOOP_CHUNK = 1_000              # ... in chunks of this many (the median chunk counts)
TOP = 20                        # rows of the ranking kept
BLOCKS = 131_072                # candidates per block of the 10^6 screen in blocks
LOOP_CHECKS = ("buckling", "root_section", "critical_speed", "dn_limit", "static_safety", "life",
               "peak_torque", "rms_torque", "motor_speed", "inertia_ratio")


def median_time(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def user_loop(ax, screws):
    """The loops a user writes with the public scalar checks, over candidates ``(screw index,
    buckling supports, speed supports, buckling length, speed span)``, each giving one row of
    ten margins (:data:`LOOP_CHECKS`) per candidate: ``per_candidate(candidates)``, and the
    hoisted loop ``mounting_part(candidates, screw_part())``."""
    inst, req, motor = ax.installation, ax.requirements, ax.motor
    conv, euler = inst.convention_used, inst.form != "article"
    table = phases(ax.axis, ax.profile)               # the duty cycle, once
    peak, vmax = table.peak_force, table.max_speed
    Fm = equivalent_load(table.forces, table.distances, req.equivalent_load_method)
    per_screw = []                                    # lookups, not checks: once per screw
    for s in screws:
        m = material(s.material)
        n_mean = mean_speed(screw_speed(table.distances / table.times, s.lead), table.times)
        Js = s.inertia if s.inertia is not None else \
            screw_inertia(s.nominal_diameter, s.length, m["density"])
        per_screw.append((s, m["modulus"], m["density"], n_mean, Js))

    def below(value, limit):
        return (limit - value) / abs(limit)

    def above(value, limit):
        return (value - limit) / abs(limit)

    def mounting_checks(j, b, v, Lb, Ls):
        """Buckling and critical speed: they depend on the supports and spans."""
        s, E, rho, _, _ = per_screw[j]
        d = s.root_diameter
        if euler:
            P = buckling_load_euler(d, Lb, b, modulus=E, convention=conv,
                                    safety_factor=inst.buckling_safety)
            Nc = critical_speed_beam(d, Ls, v, modulus=E, density=rho, convention=conv)
        else:
            P = buckling_load_article(d, Lb, b, convention=conv,
                                      safety_factor=inst.buckling_safety)
            Nc = critical_speed_article(d, Ls, v, convention=conv)
        return below(peak, P), allowable_speed(Nc, inst.speed_margin)

    def screw_checks(j):
        """Everything else: it depends on the screw only."""
        s, _, _, n_mean, Js = per_screw[j]
        w = screw_speed(vmax, s.lead)
        life = life_hours(life_revolutions(s.dynamic_rating, Fm, req.load_factor,
                                           req.reliability), n_mean)
        drive = drive_torques(table, ax.axis, s.lead, s.forward_efficiency, motor,
                              screw_inertia=Js, bearing_torque=inst.bearing_torque,
                              back_efficiency=s.backward_efficiency, model=req.torque_model)
        return (w, below(peak, root_section_load(s.root_diameter, req.allowable_stress)),
                below(w, dn_speed_limit(s.ball_center_diameter, s.dn_limit)),
                above(static_safety_factor(s.static_rating, peak), req.static_safety),
                above(life, req.life_hours),
                below(drive.peak_torque, motor.peak_torque),
                below(drive.rms_torque, motor.rated_torque),
                below(drive.max_speed, motor.max_speed),
                below(drive.inertia_ratio, motor.inertia_ratio_limit))

    def row(mount, screw):
        (buckling, n_ok), (w, root, *rest) = mount, screw
        return (buckling, root, below(w, n_ok), *rest)

    def per_candidate(candidates):
        """Every check called for every candidate."""
        return [row(mounting_checks(*c), screw_checks(c[0])) for c in candidates]

    def screw_part():
        """The hoisted loop's first part: the screw-only checks once per screw."""
        return [screw_checks(j) for j in range(len(screws))]

    def mounting_part(candidates, by_screw):
        """... and its second: buckling and critical speed per candidate."""
        return [row(mounting_checks(*c), by_screw[c[0]]) for c in candidates]

    return per_candidate, screw_part, mounting_part


def grid(screws, pairs, n_spans):
    spans = [(L, L) for L in np.linspace(0.3, 2.0, n_spans)]
    candidates = [(j, b, v, Lb, Ls) for j in range(len(screws)) for b, v in pairs
                  for Lb, Ls in spans]                # the screen's order (selection._grid)
    return spans, candidates


def alternated(fns, repeat):
    """Median time of each of ``fns``, called in turn ``repeat`` times (so that neither gains
    from going first), and the last result of each."""
    times, out = [[] for _ in fns], [None] * len(fns)
    for _ in range(repeat):
        for k, fn in enumerate(fns):
            t0 = time.perf_counter()
            out[k] = fn()
            times[k].append(time.perf_counter() - t0)
    return [statistics.median(t) for t in times], out


def check_equal(result, rows, index):
    cols = [[k for k, _ in CHECKS].index(k) for k in LOOP_CHECKS]
    diff = np.abs(np.asarray(rows) - result.margins[np.asarray(index)][:, cols])
    if not np.nanmax(diff) < 1e-8:
        raise RuntimeError(f"the loop's margins differ from the screen's by {np.nanmax(diff)}")


def main():
    ax = load_case(data_dir() / "cases" / "thk_transfer.toml").axis()
    screws, _ = catalogue_candidates(ax.selection, 2.0)
    pairs = ax.selection.supports
    per_candidate, screw_part, mounting_part = user_loop(ax, screws)
    screen(ax, screws[:3], supports=pairs, spans=[(1.0, 1.0)])      # warm up the caches
    print(f"   {len(screws)} ball screws x {len(pairs)} support pairs x spans, THK transfer "
          f"axis with its motor; medians, same run")
    print(f"   {'candidates':>12}{'screen':>12}{'per-candidate loop':>20}"
          f"{'hoisted loop':>21}   loops timed on")

    for n_spans, repeat in ((SPANS[0], 7), (SPANS[1], 5)):
        spans, candidates = grid(screws, pairs, n_spans)
        t_screen, result = median_time(
            lambda: screen(ax, screws, supports=pairs, spans=spans), repeat)
        n = result.count
        t_screws, by_screw = median_time(screw_part, 3)
        if n <= 5_000:
            index, chunks, k, how = np.arange(n), [candidates], 3, "all, median of 3"
        else:
            index = np.sort(np.random.default_rng(0).choice(n, LOOP_SAMPLE, replace=False))
            sample = [candidates[i] for i in index]
            chunks = [sample[i:i + LOOP_CHUNK] for i in range(0, LOOP_SAMPLE, LOOP_CHUNK)]
            k, how = 1, (f"{LOOP_SAMPLE:,} random ones, median of {len(chunks)} x "
                         f"{LOOP_CHUNK:,}, scaled")

        def per_item(fn):
            """Median time per candidate over the chunks, and the rows of all of them."""
            costs, rows = [], []
            for chunk in chunks:
                t, got = median_time(lambda: fn(chunk), k)
                costs.append(t / len(chunk))
                rows += got
            check_equal(result, rows, index)
            return statistics.median(costs)

        t_loop = per_item(per_candidate) * n
        t_hoisted = t_screws + per_item(lambda c: mounting_part(c, by_screw)) * n
        print(f"   {n:>12,}{t_screen * 1e3:>9.1f} ms{t_loop:>10.2f} s{t_loop / t_screen:>7.0f}x"
              f"{t_hoisted:>11.2f} s{t_hoisted / t_screen:>7.0f}x   {how}")

    spans, _ = grid(screws, pairs, SPANS[2])
    (t_big, t_blocks), (result, in_blocks) = alternated(
        [lambda: screen(ax, screws, supports=pairs, spans=spans),
         lambda: screen(ax, screws, supports=pairs, spans=spans, chunk=BLOCKS)], 5)
    t0 = time.perf_counter()
    table = result.margins                  # the dense table, built on this first use
    t_table = time.perf_counter() - t0
    if not (np.array_equal(table, in_blocks.margins, equal_nan=True)
            and np.array_equal(result.order(), in_blocks.order())):
        raise RuntimeError("the screen in blocks differs from the screen at once")
    del in_blocks, table
    # the ranking table as candidate_table and notebook 07 build it: the first TOP rows only
    # (to_frame(top=...)), against the plain way, the whole ranked table cut with .head()
    # (the same rows; checked). Each timed on the screen's result as returned (its governing
    # check per candidate is part of the screen, reduced in it and timed above).
    t_frame, frame = median_time(lambda: result.to_frame(top=TOP), 5)
    t_head, head = median_time(lambda: result.to_frame().head(TOP), 3)
    t_all, every = median_time(lambda: result.to_frame(unique=False, top=TOP), 5)
    t_all_head, every_head = median_time(lambda: result.to_frame(unique=False).head(TOP), 1)
    if not (frame.equals(head) and every.equals(every_head)):
        raise RuntimeError("to_frame(top=N) differs from to_frame().head(N)")
    print(f"   screen of {result.count:,} candidates: {t_big * 1e3:7.0f} ms   "
          f"({t_big / result.count * 1e9:.0f} ns each; target <= 500 ms); in blocks of "
          f"{BLOCKS:,} {t_blocks * 1e3:.0f} ms")
    print(f"   its margin table (result.margins, built on first use): {t_table * 1e3:5.0f} ms")
    print(f"   to_frame(top={TOP}) of them: {t_frame * 1e3:7.1f} ms   against "
          f"to_frame().head({TOP}) {t_head * 1e3:6.0f} ms ({t_head / t_frame:.0f}x; each screw "
          f"once on its best mounting; target <= 50 ms)")
    print(f"   to_frame(unique=False, top={TOP}): {t_all * 1e3:5.1f} ms   against "
          f".head({TOP}) of the whole table {t_all_head * 1e3:6.0f} ms "
          f"({t_all_head / t_all:.0f}x; every mounting)")


if __name__ == "__main__":
    main()
