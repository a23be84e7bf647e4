"""Lesson 06, the reader's letter: how an axial force shifts the critical speed."""

import numpy as np

from .. import speed, thrust
from ..data import materials
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import inch, lbf
from .base import SectionView
from .controls import ChoiceControl, NumberControl
from .defaults import (EXPORT_MASS, root_diameter_control, screw_length_control, slow_move,
                       support_choice, thread_screw)
from .plots import lesson_axes, nice_ceil, point_marker, side_legend
from .tables import Row


class ReadersLetterView(SectionView):
    """How an axial force shifts the critical speed (the reader's question)."""

    title = "The reader's letter"
    figsize = (8.2, 3.6)

    def _build_controls(self):
        u = self.units
        mats = list(materials())
        self.add(ChoiceControl("material", "screw material", [(m, m) for m in mats], mats[0]))
        self.add(root_diameter_control(u))
        self.add(screw_length_control("span", "length between bearings L", u))
        self.add(support_choice("supported-supported"))
        self.add(NumberControl("axial_force", "axial force (+ compression, − tension)",
                               "force", 500 * lbf, -20_000 * lbf, 20_000 * lbf,
                               {"inch": 50, "metric": 200}, u))

    def compute(self, x):
        m = materials()[x["material"]]
        d, L, case = x["root_diameter"], x["span"], x["supports"]
        w0 = speed.critical_speed_beam(d, L, case, modulus=m["modulus"], density=m["density"])
        pcr = thrust.buckling_load_euler(d, L, case, modulus=m["modulus"])
        w = speed.critical_speed_under_axial_load(w0, x["axial_force"], pcr)
        ratios = np.linspace(-1.0, 0.999, 300)
        curve = speed.critical_speed_under_axial_load(w0, ratios * pcr, pcr)
        return {"w0": w0, "pcr": pcr, "w": w, "ratios": ratios, "curve": curve,
                "modulus": m["modulus"], "density": m["density"]}

    def make_rows(self, x, r):
        return [
            Row("axial force P", x["axial_force"], "force", role="input"),
            Row("modulus E", r["modulus"], "modulus", role="input", note=x["material"]),
            Row("buckling load Pcr (Euler, exact factors)", r["pcr"], "force"),
            Row("axial force vs Pcr", x["axial_force"], "force", r["pcr"],
                note="the column must not buckle"),
            Row("critical speed without axial force", r["w0"], "speed"),
            Row("critical speed under P", r["w"], "speed", note="ω₀·√(1 − P/Pcr)"),
            Row("change of critical speed", r["w"] / r["w0"] - 1.0, "percent"),
        ]

    export_notes = (
        "Exported from the reader's-letter view. A single-start Acme thread of the view's "
        "material and root diameter (0.2-in lead, nominal = root + lead) over the length "
        "between bearings, both spans on the chosen supports, Euler and beam form (the "
        "material's modulus and density). A slow 1 kg horizontal move over 90 % of the span "
        "carries the axial force on the outbound move.")

    def export_objects(self, x):
        span = x["span"]
        screw = thread_screw(x["root_diameter"], 0.2 * inch, span, material=x["material"])
        inst = Installation(buckling_length=span, speed_span=span,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            form="euler")
        axis = Axis(mass=EXPORT_MASS, external_force=x["axial_force"])
        return axis, slow_move(0.9 * span), screw, inst, None, Requirements()

    def _build_plot(self):
        ax = self.ax = lesson_axes(self.figure, "Critical speed under an axial force",
                                   bottom=0.15)
        ax.axvline(0, color="0.6", lw=0.8)
        self.lines["curve"], = ax.plot([], [], color="#1f77b4", lw=2,
                                       label="critical speed under P")
        self.lines["point"] = point_marker(ax, "operating point")
        ax.set_xlim(-1, 1)
        ax.text(0.03, 0.05, "tension raises it", fontsize=10, transform=ax.transAxes)
        ax.text(0.6, 0.05, "compression lowers it", fontsize=10, transform=ax.transAxes)
        ax.set_xlabel("axial force / buckling load  P/Pcr")
        side_legend(ax)

    def draw(self, x, r):
        u = self.units
        self.lines["curve"].set_data(r["ratios"], u.to_display(r["curve"], "speed"))
        self.lines["point"].set_data([x["axial_force"] / r["pcr"]],
                                     [u.to_display(r["w"], "speed")])
        self.ax.set_ylim(0, nice_ceil(u.to_display(r["curve"].max(), "speed") * 1.05))
        self.ax.set_ylabel(f"critical speed [{u.label('speed')}]")
