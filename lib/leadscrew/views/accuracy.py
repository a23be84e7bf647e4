"""Lesson 03, accuracy and repeatability: the positioning-error budget over the travel."""

import numpy as np

from .. import accuracy
from ..errors import InputError
from ..inputs import Installation, Requirements
from ..motion import Axis
from ..units import N, mm, um
from .base import SectionView
from .controls import ChoiceControl, NumberControl, length_control
from .defaults import EXPORT_MASS, EXPORT_SCREW, export_screw, slow_move
from .plots import lesson_axes, limit_line, nice_ceil, point_marker, set_level, side_legend
from .tables import Row


def grade_key(grade, family):
    """(standard, grade) of a lead-accuracy class whose standard starts with ``family``
    ('ISO', 'JIS'), as spelled in ``data/lead_accuracy.csv``."""
    keys = [k for k in accuracy.accuracy_classes() if k[1] == str(grade)
            and k[0].replace(" ", "").startswith(family.replace(" ", ""))]
    if not keys:
        raise InputError("grade", f"{family} {grade}", "is not in data/lead_accuracy.csv")
    return keys[0]


def _grade_options():
    try:
        classes = accuracy.accuracy_classes()
    except InputError:
        return [("ISO 3408-3 class 7", ("ISO 3408-3", "7"))]
    out = []
    for (std, grade), rows in classes.items():
        kinds = "/".join(sorted({r["kind"] for r in rows}))
        out.append((f"{std} {grade} ({kinds})", (std, grade)))
    return out


class AccuracyView(SectionView):
    """Accuracy and repeatability: an error budget over the travel (article: Accuracy)."""

    title = "Accuracy and repeatability"
    figsize = (8.2, 3.8)

    def _build_controls(self):
        u = self.units
        opts = _grade_options()
        default = next((v for _, v in opts if v[1] == "7" and v[0].startswith("ISO")),
                       opts[0][1])
        self.add(length_control("travel", "useful travel", 1000 * mm, 50 * mm, 4000 * mm, (0.5, 10), u))
        self.add(ChoiceControl("grade", "lead-accuracy class", opts, default))
        self.add(NumberControl("delta_t", "screw temperature rise ΔT", "temperature_difference",
                               2.0, 0.0, 20.0, {"inch": 0.5, "metric": 0.5}, u))
        self.add(NumberControl("axial_force", "axial force while positioning", "force",
                               100 * N, 0.0, 10_000 * N, {"inch": 5, "metric": 10}, u))
        self.add(NumberControl("stiffness", "axial stiffness of the axis", "stiffness",
                               200 * N / um, 10 * N / um, 2000 * N / um,
                               {"inch": 10_000, "metric": 10}, u))
        self.add(NumberControl("backlash", "backlash b", "small_length", 10 * um, 0.0, 500 * um,
                               {"inch": 0.0001, "metric": 1}, u))
        self.add(NumberControl("repeatability", "unidirectional repeatability", "small_length",
                               5 * um, 0.0, 100 * um, {"inch": 0.0001, "metric": 1}, u))
        self.add(NumberControl("need_accuracy", "required accuracy", "small_length", 200 * um,
                               1 * um, 2000 * um, {"inch": 0.0005, "metric": 5}, u))
        self.add(NumberControl("need_repeat", "required bidirectional repeatability",
                               "small_length", 25 * um, 1 * um, 500 * um,
                               {"inch": 0.0001, "metric": 1}, u))

    def compute(self, x):
        std, grade = x["grade"]
        b = accuracy.error_budget(x["travel"], grade, standard=std, delta_t=x["delta_t"],
                                  axial_force=x["axial_force"], stiffness=x["stiffness"],
                                  backlash=x["backlash"], repeatability=x["repeatability"])
        return {"budget": b, "summary": b.summary()}

    def make_rows(self, x, r):
        s = r["summary"]
        return [
            Row("useful travel", x["travel"], "length", role="input"),
            Row("lead deviation over the travel", s["lead deviation"], "small_length",
                note=f"{x['grade'][0]} {x['grade'][1]}"),
            Row("travel variation vu", s["travel variation"], "small_length",
                note="band about the mean travel line (0: transport class)"),
            Row("thermal growth at the end", s["thermal growth"], "small_length",
                note="α·ΔT·x from the fixed bearing"),
            Row("elastic deflection F/k", s["elastic deflection"], "small_length"),
            Row("accuracy, worst case", s["accuracy (worst case)"], "small_length",
                x["need_accuracy"], note="sum of systematic terms"),
            Row("accuracy, RSS", s["accuracy (RSS)"], "small_length",
                note="likely value if independent"),
            Row("reversal value (backlash + 2F/k)", s["reversal value (backlash + elastic)"],
                "small_length"),
            Row("bidirectional repeatability", s["repeatability, bidirectional"],
                "small_length", x["need_repeat"], note="unidirectional + reversal"),
        ]

    export_notes = (
        "Exported from the accuracy view. Screw: " + EXPORT_SCREW + " from the catalogue with the "
        "view's accuracy class and backlash, 200 mm longer than the travel, fixed-supported "
        "over the travel + 100 mm. A slow 1 kg horizontal move over the travel pushes the "
        "view's axial force; the view's axial stiffness is written as the support bearing "
        "stiffness, so the workbook adds the shaft's own compliance. The required "
        "bidirectional repeatability has no place in the workbook.")

    def export_objects(self, x):
        std, grade = x["grade"]
        travel = x["travel"]
        screw = export_screw(travel + 0.2, accuracy_grade=grade, accuracy_standard=std,
                              backlash=x["backlash"])
        inst = Installation(buckling_length=travel + 0.1, speed_span=travel + 0.1,
                            bearing_stiffness=x["stiffness"])
        req = Requirements(accuracy=x["need_accuracy"], delta_t=x["delta_t"],
                           repeatability=x["repeatability"])
        axis = Axis(mass=EXPORT_MASS, external_force=x["axial_force"])
        return axis, slow_move(travel), screw, inst, None, req

    def _build_plot(self):
        ax = self.ax = lesson_axes(self.figure, "Positioning-error budget over the travel",
                                   left=0.105)
        self.lines["lead"], = ax.plot([], [], color="#1f77b4", label="lead deviation")
        self.lines["thermal"], = ax.plot([], [], color="#d62728", label="thermal growth")
        self.lines["elastic"], = ax.plot([], [], color="#9467bd", label="elastic F/k")
        self.lines["accuracy"], = ax.plot([], [], color="k", lw=2.5,
                                          label="accuracy (worst case)")
        self.lines["rss"], = ax.plot([], [], color="k", lw=1, ls=":", label="accuracy (RSS)")
        self.lines["limit"] = limit_line(ax, "required accuracy")
        self.lines["point"] = point_marker(ax, "end of travel")
        side_legend(ax)

    def draw(self, x, r):
        b, ax, u = r["budget"], self.ax, self.units
        pos = u.to_display(b.position, "length")
        e = lambda v: u.to_display(np.abs(v), "small_length")  # noqa: E731
        for key, data in (("lead", b.lead), ("thermal", b.thermal), ("elastic", b.elastic),
                          ("accuracy", b.accuracy), ("rss", b.accuracy_rss)):
            self.lines[key].set_data(pos, e(data))
        need = e(x["need_accuracy"])
        set_level(self.lines["limit"], need)
        self.lines["point"].set_data([pos[-1]], [e(b.accuracy[-1])])
        ax.set_xlim(0, nice_ceil(pos[-1]))
        ax.set_ylim(0, nice_ceil(max(e(b.accuracy).max(), need) * 1.1))
        ax.set_xlabel(f"position along the travel [{u.label('length')}]")
        ax.set_ylabel(f"error [{u.label('small_length')}]")
