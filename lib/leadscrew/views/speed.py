"""Lesson 02, speed: screw speed, critical speed and the 80 % rule, the ball-nut DN limit."""

from .. import speed, supports
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import in_s, inch
from .base import SectionView
from .controls import ChoiceControl, NumberControl, length_control
from .defaults import (EXPORT_MASS, convention_choice, lead_control, length_grid, move_at,
                       placeholder_ball, root_diameter_control, screw_length_control,
                       support_choice, thread_screw)
from .plots import (capacity_marker, decade_limits, demand_line, lesson_axes, nice_ceil,
                    point_marker, set_level, side_legend)
from .schematic import SchematicMixin
from .tables import Row


class SpeedView(SchematicMixin, SectionView):
    """Screw speed, critical speed and the 80 % rule, and the ball-nut DN limit (article:
    Speed)."""

    title = "Speed"
    schematic_dimension = "span"     # L is the critical-speed span, bearing to bearing

    def _build_controls(self):
        u = self.units
        self.add(root_diameter_control(u))
        self.add(screw_length_control("span", "length between bearings L", u))
        self.add(support_choice())
        self.add(convention_choice("critical_speed"))
        self.add(NumberControl("velocity", "linear speed v", "linear_speed", 4 * in_s,
                               0.1 * in_s, 80 * in_s, {"inch": 0.1, "metric": 5}, u))
        self.add(lead_control(u, hi=2.0 * inch))
        self.add(ChoiceControl("nut", "nut (DN limit, mm·rpm)",
                               [("Acme / trapezoidal: no DN limit", "none")]
                               + [(f"ball nut, {k}: {v:,}", k) for k, v in
                                  speed.DN_LIMITS.items()], "rolled"))
        self.add(length_control("ball_diameter", "ball-centre diameter D", 0.85 * inch, 0.1 * inch,
                         3.5 * inch, (0.01, 0.5), u))
        self._build_schematic("L")

    def _limits(self):
        d = self.controls["root_diameter"].raw()
        self.controls["ball_diameter"].set_range(
            lo=d, reason=" (the ball-centre diameter exceeds the root diameter)")
        # only a ball nut's DN limit reads it
        self.controls["ball_diameter"].disabled = self.controls["nut"].value == "none"

    def compute(self, x):
        d, L, case, conv = x["root_diameter"], x["span"], x["supports"], x["convention"]
        crit = speed.critical_speed_article(d, L, case, convention=conv)
        dn = None if x["nut"] == "none" else speed.dn_speed_limit(x["ball_diameter"], x["nut"])
        lengths = length_grid(self.controls["span"].lo, self.controls["span"].hi)
        crit_curve = speed.critical_speed_article(d, lengths, case, convention=conv)
        return {
            "factor": supports.end_fixity_factor(case, "critical_speed", conv),
            "critical": crit,
            "allowable": speed.allowable_speed(crit),
            "dn": dn,
            "permissible": speed.permissible_speed(crit, dn),
            "required": speed.screw_speed(x["velocity"], x["lead"]),
            "lengths": lengths,
            "critical_curve": crit_curve,
            "allowable_curve": speed.allowable_speed(crit_curve),
            "permissible_curve": speed.permissible_speed(crit_curve, dn),
        }

    def make_rows(self, x, r):
        rows = [
            Row("root diameter d", x["root_diameter"], "length", role="input"),
            Row("length between bearings L", x["span"], "length", role="input"),
            Row("linear speed v", x["velocity"], "linear_speed", role="input"),
            Row("lead l", x["lead"], "length", role="input"),
            Row(f"end-fixity factor Fc ({x['convention']})", r["factor"], "ratio"),
            Row("critical speed Nc", r["critical"], "speed", note="4.76e6·d·Fc/L²"),
            Row(f"allowable speed {speed.SPEED_MARGIN * 100:.0f} % of Nc", r["allowable"],
                "speed", note="the 80 % rule"),
        ]
        if r["dn"] is not None:
            rows.append(Row("DN speed limit of the ball nut", r["dn"], "speed",
                            note=f"{speed.DN_LIMITS[x['nut']]:,} mm·rpm / D"))
        rows.append(Row("screw speed needed vs permissible", r["required"], "speed",
                        r["permissible"], note="rpm = 60·v/l"))
        return rows

    export_notes = (
        "Exported from the speed view. A 1 kg horizontal axis, no process force, moves over 90 % "
        "of the length between bearings at the view's linear speed (each ramp 5 % of the "
        "stroke). Both spans are the length between bearings on the chosen supports. No ball "
        "nut: a single-start Acme thread, nominal = root + lead, friction 0.15. Ball nut: the "
        "ball-centre diameter and DN value of the view; its load ratings are placeholders "
        "(C0a = Ca = 2 x peak force).")

    def export_objects(self, x):
        span = x["span"]
        if x["nut"] == "none":
            screw = thread_screw(x["root_diameter"], x["lead"], span)
        else:
            screw = placeholder_ball(x["root_diameter"], x["lead"], span, 0.0,
                                      ball_center=x["ball_diameter"],
                                      dn_limit=speed.DN_LIMITS[x["nut"]])
        inst = Installation(buckling_length=span, speed_span=span,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            convention=x["convention"])
        return (Axis(mass=EXPORT_MASS), move_at(0.9 * span, x["velocity"]), screw, inst, None,
                Requirements())

    def _build_plot(self):
        ax = self.ax = lesson_axes(
            self.figure, "Permissible screw speed against length between bearings", log_y=True)
        self.lines["critical"], = ax.plot([], [], color="0.5", ls=":", label="critical speed Nc")
        self.lines["allowable"], = ax.plot([], [], color="#1f77b4", ls="--",
                                           label=f"{speed.SPEED_MARGIN * 100:.0f} % of Nc")
        self.lines["dn"] = ax.axhline(1.0, color="#d62728", ls="-.", lw=1.2, label="DN limit")
        self.lines["permissible"], = ax.plot([], [], color="#2ca02c", lw=3, alpha=0.7,
                                             label="capacity:\npermissible speed")
        self.lines["need"] = demand_line(ax, "demand: speed needed")
        # demand against capacity at your L, as in 01: lines['point'] (the circle) is the
        # demand, lines['capacity'] (the diamond) the capacity at your L; the circle must stay
        # below the thick curve
        self.lines["point"] = point_marker(ax, "operating point (demand):\nspeed needed at L")
        self.lines["capacity"] = capacity_marker(ax, "capacity at L:\npermissible speed")
        side_legend(ax)

    def draw(self, x, r):
        ax, u = self.ax, self.units
        L = u.to_display(r["lengths"], "length")
        to = lambda v: u.to_display(v, "speed")  # noqa: E731
        self.lines["critical"].set_data(L, to(r["critical_curve"]))
        self.lines["allowable"].set_data(L, to(r["allowable_curve"]))
        self.lines["permissible"].set_data(L, to(r["permissible_curve"]))
        if r["dn"] is None:
            self.lines["dn"].set_visible(False)
        else:
            self.lines["dn"].set_visible(True)
            set_level(self.lines["dn"], to(r["dn"]))
        req = to(r["required"])
        span = u.to_display(x["span"], "length")
        self.lines["point"].set_data([span], [req])
        set_level(self.lines["need"], req)
        self.lines["capacity"].set_data([span], [to(r["permissible"])])
        ax.set_xlim(0, nice_ceil(L[-1]))
        ax.set_ylim(*decade_limits(max(min(to(r["permissible_curve"]).min(), req), 1.0),
                                   max(to(r["critical_curve"]).max(), req)))
        ax.set_xlabel(f"length between bearings L [{u.label('length')}]")
        ax.set_ylabel(f"screw speed [{u.label('speed')}]")
        self._update_schematic(x["supports"], 0.5)
