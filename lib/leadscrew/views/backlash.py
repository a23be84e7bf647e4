"""Lesson 04, backlash: the lost motion of a reversing move, loads that hold one flank."""

import numpy as np

from .. import backlash, stiffness
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import N, inch, mm, um
from .base import SectionView
from .controls import ChoiceControl, NumberControl, length_control
from .defaults import EXPORT_MASS, EXPORT_SCREW, export_screw, slow_move
from .plots import lesson_axes, limit_line, nice_ceil, point_marker, set_level, side_legend
from .tables import Row


HELD_LABELS = [("no one-way load (horizontal axis)", "none"),
               ("one-way load toward − (gravity, axis up = +)", "negative"),
               ("one-way load toward +", "positive")]


def reversing_path(first, second, points=150):
    """Commanded positions of a reversing move 0 -> first -> second, densely sampled [m]."""
    out = np.linspace(0.0, first, points)
    back = np.linspace(first, second, points)[1:]
    return np.concatenate([out, back])


class BacklashView(SectionView):
    """Lost motion of a reversing move with backlash (article: Backlash)."""

    title = "Backlash"
    figsize = (8.2, 4.2)

    def _build_controls(self):
        u = self.units
        self.add(NumberControl("backlash", "backlash b", "small_length", 0.010 * inch, 0.0,
                               0.030 * inch, {"inch": 0.0005, "metric": 5}, u))
        self.add(length_control("first", "first target (positive move)", 10 * inch, 1 * inch,
                         40 * inch, (0.5, 10), u))
        self.add(length_control("second", "return target", 5 * inch, 0.0, 40 * inch, (0.5, 10), u))
        self.add(ChoiceControl("held", "external load", HELD_LABELS, "none"))
        self.add(NumberControl("tolerance", "allowed positioning error", "small_length",
                               0.005 * inch, 0.0001 * inch, 0.030 * inch,
                               {"inch": 0.0005, "metric": 5}, u))

    def _limits(self):
        self.controls["second"].set_range(
            hi=self.controls["first"].raw(),
            reason=" (a reversing move returns below the first target)")

    def compute(self, x):
        path = reversing_path(x["first"], x["second"])
        load = backlash.load_positions(path, x["backlash"], held=x["held"])
        final = backlash.load_positions([0.0, x["first"], x["second"]], x["backlash"],
                                        held=x["held"])
        return {"path": path, "load": load, "final": float(final[-1]),
                "lost": float(final[-1] - x["second"])}

    def make_rows(self, x, r):
        return [
            Row("backlash b", x["backlash"], "small_length", role="input"),
            Row("first target", x["first"], "length", role="input"),
            Row("return target (commanded)", x["second"], "length", role="input"),
            Row("where the load really is", r["final"], "length",
                note="after the reversal"),
            Row("lost motion at the return target", abs(r["lost"]), "small_length",
                x["tolerance"], note=dict(HELD_LABELS_INV)[x["held"]]),
        ]

    export_notes = (
        "Exported from the backlash view. Screw: " + EXPORT_SCREW + " from the catalogue with "
        "the view's backlash; the allowed positioning error is the required backlash. The "
        "one-way load becomes the orientation: none = horizontal, toward - = vertical-up "
        "(gravity), toward + = vertical-down. A slow 1 kg move over the first target; the "
        "return target has no place in the workbook. Fixed-supported over the first target + "
        "100 mm.")

    def export_objects(self, x):
        orientation = {"none": "horizontal", "negative": "vertical-up",
                       "positive": "vertical-down"}[x["held"]]
        stroke = x["first"]
        screw = export_screw(stroke + 0.2, backlash=x["backlash"])
        inst = Installation(buckling_length=stroke + 0.1, speed_span=stroke + 0.1)
        return (Axis(mass=EXPORT_MASS, orientation=orientation), slow_move(stroke), screw,
                inst, None, Requirements(backlash=x["tolerance"]))

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.12, right=0.69, top=0.92, bottom=0.12, hspace=0.35)
        self.ax, self.ax_err = fig.subplots(2, 1, sharex=True,
                                            gridspec_kw={"height_ratios": [1.6, 1]})
        ax, ae = self.ax, self.ax_err
        for a in (ax, ae):
            a.grid(True, alpha=0.3)
        self.lines["commanded"], = ax.plot([], [], color="#1f77b4", label="commanded (nut)")
        self.lines["load"], = ax.plot([], [], color="#d62728", ls="--", label="load")
        self.lines["error"], = ae.plot([], [], color="#d62728", lw=2)
        self.lines["tolerance"] = limit_line(ae, "allowed error")
        self.lines["point"] = point_marker(ae, "return target")
        side_legend(ax)
        side_legend(ae)
        ax.set_title("A reversing move: out to the first target, back to the second",
                     fontsize=10)

    def draw(self, x, r):
        u = self.units
        # along the move: the distance the nut has travelled, out and back
        step = u.to_display(np.concatenate([[0.0], np.cumsum(np.abs(np.diff(r["path"])))]),
                            "length")
        c = u.to_display(r["path"], "length")
        y = u.to_display(r["load"], "length")
        err = u.to_display(r["load"] - r["path"], "small_length")
        self.lines["commanded"].set_data(step, c)
        self.lines["load"].set_data(step, y)
        self.lines["error"].set_data(step, err)
        tol = u.to_display(x["tolerance"], "small_length")
        set_level(self.lines["tolerance"], tol)
        self.lines["point"].set_data([step[-1]], [err[-1]])
        self.ax.set_xlim(0, nice_ceil(step[-1]))
        top = nice_ceil(max(c.max(), y.max()) * 1.05)
        self.ax.set_ylim(-0.05 * top, top)
        bl = u.to_display(x["backlash"], "small_length")
        etop = nice_ceil(max(bl, tol) * 1.15)
        self.ax_err.set_ylim(-0.1 * etop, etop)
        self.ax.set_ylabel(f"position [{u.label('length')}]")
        self.ax_err.set_ylabel(f"load − command\n[{u.label('small_length')}]")
        self.ax_err.set_xlabel(f"distance the nut has travelled [{u.label('length')}]")


HELD_LABELS_INV = [(v, k) for k, v in HELD_LABELS]


# --- preload and stiffness (issue 10: 04 teaches preload and stiffness)

class PreloadView(SectionView):
    """What a preloaded ball nut buys and costs: no backlash while the load stays below the
    load that unloads the preload, a drag torque, and the lost motion the axis's stiffness
    leaves (shaft, nut and support bearings in series)."""

    title = "Preload and stiffness"
    figsize = (8.2, 3.6)

    def _build_controls(self):
        u = self.units
        self.add(NumberControl("preload", "nut preload F_pr (0: none)", "force", 500 * N, 0.0,
                               5000 * N, {"inch": 5, "metric": 10}, u))
        self.add(NumberControl("backlash", "backlash b, no preload", "small_length",
                               20 * um, 0.0, 200 * um, {"inch": 0.0001, "metric": 1}, u))
        self.add(NumberControl("force", "peak axial force F", "force", 1000 * N, 10 * N,
                               20_000 * N, {"inch": 5, "metric": 10}, u))
        self.add(length_control("lead", "lead l", 10 * mm, 2 * mm, 40 * mm, (0.01, 0.5), u))
        self.add(length_control("root_diameter", "root diameter d_r", 16.9 * mm, 5 * mm,
                                80 * mm, (0.01, 0.5), u))
        self.add(length_control("nut_distance", "fixed bearing to nut ℓ1", 500 * mm, 50 * mm,
                                3000 * mm, (0.5, 10), u))
        self.add(NumberControl("nut_stiffness", "nut stiffness k_n", "stiffness", 400 * N / um,
                               20 * N / um, 3000 * N / um, {"inch": 10_000, "metric": 10}, u))
        self.add(NumberControl("bearing_stiffness", "bearing stiffness k_b",
                               "stiffness", 1000 * N / um, 20 * N / um, 5000 * N / um,
                               {"inch": 10_000, "metric": 10}, u))
        self.add(NumberControl("tolerance", "allowed lost motion", "small_length",
                               40 * um, 1 * um, 500 * um, {"inch": 0.0001, "metric": 1}, u))

    def compute(self, x):
        F, pre = x["force"], x["preload"]
        lost_load = backlash.preload_lost_load(pre) if pre > 0 else 0.0
        play = 0.0 if pre > 0 and F <= lost_load else x["backlash"]
        shaft = stiffness.shaft_stiffness(x["root_diameter"], x["nut_distance"])
        k = stiffness.series_stiffness(shaft, x["nut_stiffness"], x["bearing_stiffness"])
        ctl = self.controls["nut_distance"]
        grid = np.linspace(ctl.lo, ctl.hi, 200)
        k_grid = stiffness.series_stiffness(stiffness.shaft_stiffness(x["root_diameter"], grid),
                                            x["nut_stiffness"], x["bearing_stiffness"])
        elastic = stiffness.axial_lost_motion(F, k)
        return {"drag": backlash.preload_drag_torque(pre, x["lead"]), "lost_load": lost_load,
                "play": play, "shaft": shaft, "stiffness": k, "elastic": elastic,
                "reversal": play + 2 * elastic, "grid": grid,
                "curve": play + 2 * stiffness.axial_lost_motion(F, k_grid),
                "curve_free": x["backlash"] + 2 * stiffness.axial_lost_motion(F, k_grid)}

    def make_rows(self, x, r):
        rows = [
            Row("nut preload F_pr", x["preload"], "force", role="input"),
            Row("peak axial force F", x["force"], "force", role="input"),
            Row("fixed bearing to nut ℓ1", x["nut_distance"], "length", role="input"),
            Row("preload drag torque", r["drag"], "torque",
                note="Kp·F_pr·l/(2π), Kp = 1/η1 − η2 (HIWIN)"),
        ]
        if x["preload"] > 0:
            rows.append(Row("peak force vs load that unloads the preload", x["force"], "force",
                            r["lost_load"], note="2√2·F_pr (HIWIN, double nut)"))
        rows += [
            Row("free play left on reversal", r["play"], "small_length",
                note="0 while the preload holds, else b"),
            Row("shaft stiffness k_s", r["shaft"], "stiffness", note="π·d_r²·E/(4·ℓ1)"),
            Row("axis stiffness k", r["stiffness"], "stiffness",
                note="1/k = 1/k_s + 1/k_n + 1/k_b"),
            Row("elastic lost motion F/k", r["elastic"], "small_length"),
            Row("lost motion on reversal", r["reversal"], "small_length", x["tolerance"],
                note="free play + 2F/k (from +F to −F)"),
        ]
        return rows

    def _build_plot(self):
        ax = self.ax = lesson_axes(self.figure, "Lost motion on reversal against the nut's "
                                   "distance", left=0.11, bottom=0.15)
        self.lines["free"], = ax.plot([], [], color="#d62728", ls="--",
                                      label="no preload: b + 2F/k")
        self.lines["curve"], = ax.plot([], [], color="#1f77b4", lw=2.5,
                                       label="your preload")
        self.lines["tolerance"] = limit_line(ax, "allowed lost motion")
        self.lines["point"] = point_marker(ax, "operating point:\nyour nut position")
        side_legend(ax)

    def draw(self, x, r):
        u, ax = self.units, self.ax
        pos = u.to_display(r["grid"], "length")
        e = lambda v: u.to_display(v, "small_length")  # noqa: E731
        self.lines["curve"].set_data(pos, e(r["curve"]))
        self.lines["free"].set_data(pos, e(r["curve_free"]))
        tol = e(x["tolerance"])
        set_level(self.lines["tolerance"], tol)
        self.lines["point"].set_data([u.to_display(x["nut_distance"], "length")],
                                     [e(r["reversal"])])
        ax.set_xlim(0, nice_ceil(pos[-1]))
        ax.set_ylim(0, nice_ceil(max(e(r["curve_free"]).max(), e(r["curve"]).max(), tol) * 1.1))
        ax.set_xlabel(f"fixed bearing to nut ℓ1 [{u.label('length')}]")
        ax.set_ylabel(f"lost motion [{u.label('small_length')}]")
