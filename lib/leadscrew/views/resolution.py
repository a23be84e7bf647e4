"""Lesson 05, resolution: travel per degree and per count, what the lead trades."""

import numpy as np

from .. import resolution
from ..drive import Motor
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import deg, in_s, inch, lbf, lbf_in, rpm
from .base import SectionView
from .controls import ChoiceControl, NumberControl
from .defaults import EXPORT_MASS, EXPORT_ROTOR_INERTIA, lead_control, move_at, thread_screw
from .plots import decade_limits, demand_line, point_marker, set_level, side_legend
from .tables import Row


class ResolutionView(SectionView):
    """Resolution, speed and force against lead (article: Resolution)."""

    title = "Resolution"
    figsize = (8.2, 5.2)
    minor_x_labels = True

    def _build_controls(self):
        u = self.units
        self.add(lead_control(u))
        self.add(NumberControl("motor_speed", "motor top speed", "speed", 1500 * rpm, 100 * rpm,
                               6000 * rpm, {"inch": 50, "metric": 50}, u))
        self.add(NumberControl("motor_torque", "motor torque", "torque", 5 * lbf_in,
                               0.2 * lbf_in, 200 * lbf_in, {"inch": 0.2, "metric": 0.02}, u))
        self.add(NumberControl("efficiency", "screw efficiency η", "percent", 0.40, 0.05, 0.95,
                               {"inch": 1, "metric": 1}, u))
        self.add(ChoiceControl("counts", "motor steps or encoder counts per rev",
                               [(f"{n:,}", n) for n in (200, 400, 1000, 2000, 4000, 10000,
                                                        20000)], 200))
        self.add(ChoiceControl("microsteps", "microsteps per step",
                               [(str(n), n) for n in (1, 2, 4, 8, 10, 16, 32, 64, 256)], 8))
        self.add(NumberControl("need_resolution", "required resolution", "small_length",
                               0.0005 * inch, 0.00001 * inch, 0.01 * inch,
                               {"inch": 0.00005, "metric": 1}, u))
        self.add(NumberControl("need_speed", "required linear speed", "linear_speed", 2 * in_s,
                               0.05 * in_s, 40 * in_s, {"inch": 0.1, "metric": 5}, u))
        self.add(NumberControl("need_force", "required thrust", "force", 50 * lbf, 1 * lbf,
                               5000 * lbf, {"inch": 5, "metric": 20}, u))

    def compute(self, x):
        args = (x["motor_speed"], x["motor_torque"], x["efficiency"], x["counts"],
                x["microsteps"])
        leads = np.geomspace(self.controls["lead"].lo, self.controls["lead"].hi, 150)
        curve = resolution.lead_tradeoff(leads, *args)
        point = resolution.lead_tradeoff(x["lead"], *args)
        return {"curve": curve, "point": point,
                "per_degree": resolution.travel_per_degree(x["lead"]),
                "max_lead": resolution.max_lead_for_resolution(x["need_resolution"],
                                                               x["counts"], x["microsteps"])}

    def make_rows(self, x, r):
        p = r["point"]
        return [
            Row("lead l", x["lead"], "length", role="input"),
            Row("counts per screw revolution", float(x["counts"] * x["microsteps"]), "count",
                role="input"),
            # travel_per_degree gives metres per degree; the unit kind is per radian (SI)
            Row("travel per degree of screw rotation", r["per_degree"] / deg,
                "linear_per_angle", note="l/360"),
            Row("resolution per count", float(p.resolution[0]), "small_length",
                x["need_resolution"], note="l/(n·m)"),
            Row("top linear speed", float(p.max_speed[0]), "linear_speed", x["need_speed"],
                sense="min", note="l·ω/(2π)"),
            Row("thrust at motor torque", float(p.max_force[0]), "force", x["need_force"],
                sense="min", note="2π·η·T/l"),
            Row("largest lead for the resolution", r["max_lead"], "length"),
        ]

    export_notes = (
        "Exported from the resolution view. A 1 kg horizontal axis moves 12 in at the required "
        "linear speed (each ramp 5 % of the stroke) against the required thrust on the outbound "
        "move. Screw: a single-start Acme thread of the view's lead and efficiency, 0.75-in "
        "root, nominal = root + lead, 24 in long, fixed-supported over 20 in. Motor: the view's "
        "torque as its peak torque, its top speed, counts and microsteps; rotor inertia "
        "not known to the section: a NEMA 23 stepper's 300 g·cm².")

    def export_objects(self, x):
        screw = thread_screw(0.75 * inch, x["lead"], 24 * inch, efficiency=x["efficiency"])
        inst = Installation(buckling_length=20 * inch, speed_span=20 * inch)
        motor = Motor(rotor_inertia=EXPORT_ROTOR_INERTIA, peak_torque=x["motor_torque"],
                      max_speed=x["motor_speed"], counts_per_rev=x["counts"],
                      microsteps=x["microsteps"])
        axis = Axis(mass=EXPORT_MASS, external_force=x["need_force"])
        return (axis, move_at(12 * inch, x["need_speed"]), screw, inst, motor,
                Requirements(resolution=x["need_resolution"]))

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.14, right=0.75, top=0.93, bottom=0.1, hspace=0.25)
        self.axes = fig.subplots(3, 1, sharex=True)
        names = ("resolution", "speed", "force")
        colours = ("#1f77b4", "#ff7f0e", "#2ca02c")
        for a, n, col in zip(self.axes, names, colours):
            a.set_xscale("log")
            a.set_yscale("log")
            a.grid(True, which="both", alpha=0.3)
            self.lines[n], = a.plot([], [], color=col, lw=2)
            self.lines[n + "_need"] = demand_line(a)
            self.lines[n + "_point"] = point_marker(a, None, ms=8)
        self.axes[0].set_title("What the lead trades: resolution, speed and thrust", fontsize=10)
        side_legend(self.axes[0], [self.lines["resolution"], self.lines["resolution_need"],
                                   self.lines["resolution_point"]],
                    ["this drive", "requirement", "chosen lead"])

    def draw(self, x, r):
        u, c, p = self.units, r["curve"], r["point"]
        L = u.to_display(c.lead, "length")
        Lp = u.to_display(x["lead"], "length")
        for n, data, pdata, need, kind in (
                ("resolution", c.resolution, p.resolution, x["need_resolution"], "small_length"),
                ("speed", c.max_speed, p.max_speed, x["need_speed"], "linear_speed"),
                ("force", c.max_force, p.max_force, x["need_force"], "force")):
            y = u.to_display(data, kind)
            self.lines[n].set_data(L, y)
            nd = u.to_display(need, kind)
            set_level(self.lines[n + "_need"], nd)
            self.lines[n + "_point"].set_data([Lp], [u.to_display(pdata[0], kind)])
        ax_r, ax_v, ax_f = self.axes
        for a, n, kind, need in ((ax_r, "resolution", "small_length", x["need_resolution"]),
                                 (ax_v, "speed", "linear_speed", x["need_speed"]),
                                 (ax_f, "force", "force", x["need_force"])):
            y = self.lines[n].get_ydata()
            nd = u.to_display(need, kind)
            a.set_ylim(*decade_limits(min(y.min(), nd), max(y.max(), nd)))
            a.set_ylabel(f"{n}\n[{u.label(kind)}]", fontsize=10)
        ax_r.set_xlim(L[0], L[-1])
        ax_f.set_xlabel(f"lead [{u.label('length')}]")
