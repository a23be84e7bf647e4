"""Lesson 01, thrust: column buckling and end fixity, root strength, the nut rating and the
drive torque."""

from .. import nuts, supports, thrust
from ..drive import Motor
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import inch, lbf, lbf_in
from .base import SectionView
from .controls import ChoiceControl, NumberControl, length_control
from .defaults import (EXPORT_MASS, EXPORT_ROTOR_INERTIA, convention_choice, lead_control,
                       length_grid, placeholder_ball, root_diameter_control, screw_length_control,
                       slow_move, support_choice, thread_screw)
from .plots import (capacity_marker, decade_limits, demand_line, lesson_axes, nice_ceil,
                    point_marker, set_level, side_legend)
from .schematic import CASE_COLOURS, SUPPORT_LABELS, SchematicMixin
from .tables import Row


class ThrustView(SchematicMixin, SectionView):
    """Column buckling, root strength, Acme nut rating and drive torque (article: Thrust)."""

    title = "Thrust"
    figsize = (8.2, 3.9)

    def _build_controls(self):
        u = self.units
        self.add(root_diameter_control(u))
        self.add(screw_length_control("screw_length", "screw length", u))
        self.add(screw_length_control("length", "nut-to-bearing length L", u, 40 * inch,
                                      2 * inch))
        self.add(support_choice())
        self.add(convention_choice("buckling"))
        self.add(NumberControl("continuous", "continuous (RMS) thrust", "force", 100 * lbf,
                               1 * lbf, 10_000 * lbf, {"inch": 10, "metric": 50}, u))
        self.add(NumberControl("peak", "peak thrust", "force", 300 * lbf, 1 * lbf,
                               20_000 * lbf, {"inch": 10, "metric": 50}, u))
        self.add(NumberControl("safety_factor", "safety factor on buckling S", "ratio", 2.0, 1.0,
                               5.0, {"inch": 0.1, "metric": 0.1}, u))
        self.add(ChoiceControl("nut", "nut", [("ball nut (rated by its maker)", "ball"),
                                              ("Acme, resin nut", "resin"),
                                              ("Acme, bronze nut", "bronze")], "bronze"))
        self.add(length_control("nut_length", "nut length (Acme)", 1.0 * inch, 0.25 * inch,
                                6 * inch, (0.05, 1), u))
        self.add(lead_control(u))
        self.add(NumberControl("efficiency", "efficiency η", "percent", 0.40, 0.05, 0.95,
                               {"inch": 1, "metric": 1}, u))
        self.add(NumberControl("motor_torque", "motor torque available", "torque",
                               30 * lbf_in, 0.5 * lbf_in, 500 * lbf_in,
                               {"inch": 0.5, "metric": 0.05}, u))
        self._build_schematic("L")

    def _limits(self):
        c = self.controls
        screw = c["screw_length"].raw()
        c["length"].set_range(hi=screw, reason=" (the screw length)")
        cont = c["continuous"].raw()
        c["peak"].set_range(lo=cont, hi=max(20_000 * lbf, 5 * cont),
                            reason=" (peak thrust is at least the continuous thrust)")
        c["nut_length"].disabled = c["nut"].value == "ball"     # an Acme nut's size only

    def compute(self, x):
        d, L, case, conv = x["root_diameter"], x["length"], x["supports"], x["convention"]
        r = {
            "factor": supports.end_fixity_factor(case, "buckling", conv),
            "buckling": thrust.buckling_load_article(d, L, case, convention=conv),
            "permissible": thrust.buckling_load_article(d, L, case, convention=conv,
                                                        safety_factor=x["safety_factor"]),
            "euler": thrust.buckling_load_euler(d, L, case),
            "root": thrust.root_section_load(d),
            "torque_cont": thrust.drive_torque(x["continuous"], x["lead"], x["efficiency"]),
            "torque_text": thrust.drive_torque_article_text(x["continuous"], x["lead"],
                                                            x["efficiency"]),
            "torque_peak": thrust.drive_torque(x["peak"], x["lead"], x["efficiency"]),
            "nut_rating": None if x["nut"] == "ball" else thrust.acme_nut_rating(x["nut"]),
            "nut_limit": None,
        }
        if x["nut"] != "ball":
            # the nut's own size: the allowable pressure of its material on its flank area
            screw = thread_screw(d, x["lead"], x["screw_length"], efficiency=x["efficiency"])
            area = nuts.thread_bearing_area(screw.nominal_diameter, screw.mean_diameter,
                                            x["nut_length"], x["lead"])
            r["nut_limit"] = nuts.pressure_load_limit(area, x["nut"])
        lengths = length_grid(self.controls["length"].lo, x["screw_length"])
        r["lengths"] = lengths
        r["curves"] = {s: thrust.buckling_load_article(d, lengths, s, convention=conv,
                                                       safety_factor=x["safety_factor"])
                       for s in supports.SUPPORT_CASES
                       if s in supports.convention_table("buckling")[conv]}
        return r

    def make_rows(self, x, r):
        S = x["safety_factor"]
        rows = [
            Row("root diameter d", x["root_diameter"], "length", role="input"),
            Row("nut-to-bearing length L", x["length"], "length", role="input"),
            Row("peak thrust", x["peak"], "force", role="input"),
            Row("continuous thrust", x["continuous"], "force", role="input"),
            Row(f"end-fixity factor Fc ({x['convention']})", r["factor"], "ratio"),
            Row("theoretical buckling load Pcr", r["buckling"], "force",
                note="14.03e6·Fc·d⁴/L²"),
            Row(f"peak thrust vs Pcr/S (S = {S:.3g})", x["peak"], "force", r["permissible"],
                note="column must not buckle"),
            Row("peak thrust vs root-section load", x["peak"], "force", r["root"],
                note="147 MPa on πd²/4 (tension and compression)"),
        ]
        if r["nut_rating"] is not None:
            rows.append(Row(f"continuous thrust vs {x['nut']} nut rating", x["continuous"],
                            "force", r["nut_rating"], note="the article's, of a 1-in, 0.125-in-"
                            "lead nut: the same for every size"))
            rows.append(Row(f"peak thrust vs {x['nut']} nut pressure limit", x["peak"], "force",
                            r["nut_limit"], note="allowable pressure × flank area of this "
                            "nut (Shigley eq. 8-10)"))
        rows += [
            Row("Euler buckling load, exact factors", r["euler"], "force",
                note="Fc·π³E·d⁴/(64·L²), steel E"),
            Row("drive torque at continuous thrust", r["torque_cont"], "torque",
                note="F·l/(2π·η)"),
            Row("  … by the article's printed formula", r["torque_text"], "torque",
                note="F·l/(2η): π times too large"),
            Row("drive torque at peak thrust", r["torque_peak"], "torque", x["motor_torque"],
                note="motor must supply it"),
        ]
        return rows

    export_notes = (
        "Exported from the thrust view. A slow horizontal move (1 kg, 10 mm/s, 0.1 m/s²) over "
        "the nut-to-bearing length carries the thrust as an external force: the peak thrust "
        "while accelerating out, the continuous thrust for the rest of the outbound move, none "
        "on the way back. Thread: single-start Acme, nominal = root + lead, the view's "
        "efficiency, nut rating and nut length (bearing pressure and PV checked). Ball nut: its ratings are placeholders (C0a = Ca = 2 x "
        "peak thrust). Bearings at the screw's ends (critical-speed span = screw length), "
        "both spans on the chosen supports. Motor: the torque available as its peak torque, "
        "rotor inertia not known to the section: a NEMA 23 stepper's 300 g·cm².")

    def export_objects(self, x):
        peak, cont = x["peak"], x["continuous"]
        axis = Axis(mass=EXPORT_MASS, external_force={
            "out accelerate": peak, "out run": cont, "out decelerate": cont})
        length = x["screw_length"]
        if x["nut"] == "ball":
            screw = placeholder_ball(x["root_diameter"], x["lead"], length, peak,
                                      efficiency=x["efficiency"])
        else:
            screw = thread_screw(x["root_diameter"], x["lead"], length, efficiency=x["efficiency"],
                                 nut_rating=thrust.acme_nut_rating(x["nut"]),
                                 nut_material=x["nut"], nut_length=x["nut_length"])
        inst = Installation(buckling_length=x["length"], speed_span=length,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            convention=x["convention"], buckling_safety=x["safety_factor"])
        motor = Motor(rotor_inertia=EXPORT_ROTOR_INERTIA, peak_torque=x["motor_torque"])
        return axis, slow_move(x["length"]), screw, inst, motor, Requirements()

    def _build_plot(self):
        ax = self.ax = lesson_axes(self.figure, "Permissible column load Pcr/S against length",
                                   log_y=True)
        for s in supports.SUPPORT_CASES:
            self.lines[s], = ax.plot([], [], color=CASE_COLOURS[s], label=SUPPORT_LABELS[s])
        self.lines["thrust"] = demand_line(ax, "demand: peak thrust")
        # demand against capacity at your L, as in 02: lines['point'] (the circle) is the
        # demand, lines['capacity'] (the diamond) the capacity on the chosen curve at your L
        self.lines["point"] = point_marker(ax, "operating point (demand):\npeak thrust at L")
        self.lines["capacity"] = capacity_marker(ax, "capacity at L: Pcr/S")
        legend = side_legend(ax)
        legend.set_title("capacity Pcr/S (thick: yours)", prop={"size": 10})
        legend.set_alignment("left")

    def draw(self, x, r):
        ax, u = self.ax, self.units
        L = u.to_display(r["lengths"], "length")
        allv = []
        for s in supports.SUPPORT_CASES:
            line = self.lines[s]
            if s in r["curves"]:
                y = u.to_display(r["curves"][s], "force")
                line.set_data(L, y)
                allv.append(y)
            else:
                line.set_data([], [])
            line.set_linewidth(3.0 if s == x["supports"] else 1.2)
        peak = u.to_display(x["peak"], "force")
        set_level(self.lines["thrust"], peak)
        self.lines["capacity"].set_data([u.to_display(x["length"], "length")],
                                        [u.to_display(r["permissible"], "force")])
        self.lines["point"].set_data([u.to_display(x["length"], "length")], [peak])
        ax.set_xlim(0, nice_ceil(L[-1]))
        op = u.to_display(r["permissible"], "force")
        low = min(min(float(y.min()) for y in allv), peak, op)
        high = min(max(float(y.max()) for y in allv), 100 * max(peak, op))
        ax.set_ylim(*decade_limits(low, high))
        ax.set_xlabel(f"nut-to-bearing length L [{u.label('length')}]")
        ax.set_ylabel(f"Pcr / S [{u.label('force')}]")
        self._update_schematic(x["supports"], x["length"] / x["screw_length"])
