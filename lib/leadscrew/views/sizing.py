"""Lesson 07, sizing: a case from its requirements to a purchase (the ranked candidates, two
or three side by side, the sizing sheet of the chosen screw, the downloads)."""

import html
import re
from dataclasses import replace
from pathlib import Path

import ipywidgets as widgets
import numpy as np

from .. import review, supports
from ..cases import example_cases, load_case, loads_case
from ..compare import compare_reports
from ..errors import InputError
from ..selection import BELOW_MINIMUM, screen
from ..units import rpm
from .base import SectionView
from .controls import ChoiceControl, NumberControl, field_control
from .downloads import safe_filename, slug
from .schematic import SUPPORT_LABELS
from .tables import (TABLE_CSS, WIDE_CSS, Row, message_html, percent_text, render_comparison,
                     render_frame, render_table, sig4)


_KIND_OPTIONS = [("as in the case file", "case"), ("ball screws", ("ball",)),
                 ("Acme and trapezoidal threads", ("acme", "trapezoidal")),
                 ("every kind", ("ball", "acme", "trapezoidal"))]
#: phase-table columns of PhaseTable.to_frame (SI) -> unit kind shown
_PHASE_KINDS = {"time [s]": ("time", "time"), "distance [m]": ("distance", "length"),
                "mean speed [m/s]": ("mean speed", "linear_speed"),
                "acceleration [m/s²]": ("acceleration", "acceleration"),
                "axial force [N]": ("axial force", "force"),
                "mean screw speed [rpm]": ("mean screw speed", "speed")}
#: size of one unit of those columns in SI (the screw speed column is in rpm)
_PHASE_SIZES = {"mean screw speed [rpm]": rpm}


_STYLE = re.compile(r"<style>.*?</style>", re.S)


def _bare(text):
    """A table's HTML without its style sheets: the view shows them once (``SizingView.css``),
    not again in each table it replaces on every change (the browser restyles its whole page
    for each style sheet that comes and goes)."""
    return _STYLE.sub("", text)


def _pairs_text(pairs):
    return "; ".join(b if b == v else f"{b} / {v}" for b, v in pairs)


class SizingView(SectionView):
    """A case from requirements to a purchase: edit the main inputs, screen the catalogues,
    choose a candidate, see its sizing sheet and export the workbook (notebook 07).

    ``case_choice`` picks a case file of ``data/cases`` (``axis_choice`` the axis of a machine
    case); ``controls`` edit its moving mass, stroke, speed, ramp, dwell, required life, spans,
    the end supports screened and the screw kinds. Each change runs
    :func:`leadscrew.selection.screen` on the edited axis; ``candidates_table`` shows the
    ranked candidates (the top :attr:`TOP` and the count), ``candidate`` chooses one, and
    ``table`` / ``phase_table`` show its :func:`leadscrew.sizing.size_axis` report (the
    governing check marked). ``exporter`` writes the workbook with the candidates.

    ``result`` holds ``axis_case`` (the edited :class:`~leadscrew.cases.AxisCase`),
    ``selection`` (the :class:`~leadscrew.selection.SelectionResult`), ``chosen`` (the
    candidate's index in it) and ``report`` (its :class:`~leadscrew.sizing.SizingReport`).
    """

    title = "Sizing"
    figsize = None
    kept_text = "tables"
    TOP = 15

    def __init__(self, case=None, axis=None, units=None):
        self._cases = {}
        paths = [str(p) for p in example_cases()]
        if case is not None and str(case) not in paths:
            paths.append(str(case))
        start = str(case) if case is not None else next(
            (p for p in paths if Path(p).name == "thk_transfer.toml"), paths[0])
        self.case_choice = ChoiceControl(
            "case", "case file", [(f"{self._load(p).name}  ({Path(p).name})", p) for p in paths],
            start)
        self.case_choice.input.layout.width = "520px"
        self.axis_choice = ChoiceControl("axis", "axis of the machine", [("main", "main")],
                                         "main")
        self.candidate = ChoiceControl("candidate", "candidate to size", [("—", -1)], -1)
        self.candidate.input.layout.width = "760px"
        #: two or three candidates side by side (-1: none); they start on ranks 1 and 2
        self.compare_choices = [ChoiceControl(f"compare_{k}", f"compare {k}", [("—", -1)], -1)
                                for k in "ABC"]
        for ch in self.compare_choices:
            ch.widget.add_class("ls-compare-pick")
            ch.input.layout.width = "560px"
            ch.name_label.layout.width = "110px"
            ch.observe(self._compare_changed)
        self.compare_table = widgets.HTML()
        self.compare_table.add_class("ls-compare")
        self._compare_keys = None    # the picks, by (designation, supports); None: ranks 1, 2
        #: the style sheets of the view's tables, shown once (the tables come without them)
        self.css = widgets.HTML(TABLE_CSS + WIDE_CSS, layout=widgets.Layout(display="none"))
        self.candidates_table = widgets.HTML()
        self.candidates_table.add_class("ls-candidates")
        self.phase_table = widgets.HTML()
        self.phase_table.add_class("ls-phases")
        self._pick = None            # (designation, buckling supports, speed supports) chosen
        self._computed = None        # (case, its axis, inputs and pick; compute's result)
        self._auto_name = "sizing.xlsx"     # the file name the view proposes
        self._picking = False
        self._set_axis_options(axis)
        self._pick = self._case_pick()
        self._adding = False         # a case file is being added to the drop-down
        self.upload = widgets.FileUpload(accept=".toml", multiple=False,
                                         description="Open a case file (.toml)",
                                         layout=widgets.Layout(width="230px"))
        self.upload.add_class("ls-upload")
        self.upload_status = widgets.HTML()
        self.upload_status.add_class("ls-upload-status")
        self.upload_error = None
        self.upload.observe(self._uploaded, names="value")
        super().__init__(units or self.case.units)
        self.table.add_class("ls-sizing")
        self.case_choice.observe(self._case_changed)
        self.axis_choice.observe(self._axis_changed)
        self.candidate.observe(self._candidate_changed)

    # --- the case
    def _load(self, path):
        if path not in self._cases:
            self._cases[path] = load_case(path)
        return self._cases[path]

    @property
    def case(self):
        """The :class:`~leadscrew.cases.Case` chosen (as loaded from its file)."""
        return self._load(self.case_choice.value)

    @property
    def axis_case(self):
        """The chosen axis of the case, as in its file."""
        return self.case.axis(self.axis_choice.value)

    def _set_axis_options(self, axis=None):
        names = list(self.case.axes)
        self.axis_choice.input.options = [(n, n) for n in names]
        self.axis_choice.value = axis if axis in names else names[0]
        self.axis_choice.widget.layout.display = "" if self.case.machine else "none"

    def _build_controls(self):
        u = self.units
        # the case's inputs: kind, name and allowed range from the input schema
        self.add(field_control("axis", "mass", "moving mass", 10.0, 0.1, 2000.0, (0.5, 0.5), u))
        self.add(field_control("profile", "stroke", "stroke", 0.5, 0.01, 4.0, (0.5, 10), u))
        self.add(field_control("profile", "speed", "feed speed", 0.5, 0.001, 3.0, (0.5, 10), u))
        self.add(ChoiceControl("ramp_by", "ramp given by",
                               [("acceleration", "acceleration"), ("ramp time", "ramp_time")],
                               "acceleration"))
        self.add(field_control("profile", "acceleration", "acceleration", 1.0, 0.01, 50.0,
                               (1, 0.1), u))
        self.add(field_control("profile", "ramp_time", "ramp time", 0.1, 0.01, 5.0,
                               (0.01, 0.01), u))
        self.add(field_control("profile", "dwell", "dwell at each end", 0.5, 0.0, 60.0,
                               (0.1, 0.1), u))
        self.add(field_control("requirements", "life_hours", "required life (0: none)",
                               20_000.0, 0.0, 200_000.0, (1000, 1000), u, zero_is_none=True))
        self.add(field_control("installation", "buckling_length", "nut-to-bearing length", 0.6,
                               0.02, 5.0, (0.5, 10), u))
        self.add(field_control("installation", "speed_span", "span between bearings", 0.6,
                               0.02, 5.0, (0.5, 10), u))
        self.add(ChoiceControl("supports", "end supports screened",
                               [("as in the case file", "case")]
                               + [(SUPPORT_LABELS[c], c) for c in supports.SUPPORT_CASES],
                               "case"))
        self.add(ChoiceControl("kinds", "screw kinds screened", _KIND_OPTIONS, "case"))
        self.add(NumberControl("min_margin", "minimum margin to pass", "percent", 0.0, 0.0,
                               1.0, {"inch": 1, "metric": 1}, u))
        for name in ("supports", "kinds"):
            self.controls[name].input.layout.width = "440px"
        self._set_from_case()

    def _set_from_case(self):
        """Controls to the values of the chosen axis of the case file (no update)."""
        ax, c = self.axis_case, self.controls
        prof, inst, req, sel = ax.profile, ax.installation, ax.requirements, ax.selection
        pairs = sel.supports or ((inst.buckling_supports, inst.speed_supports),)
        c["supports"].input.options = ([(f"as in the case file: {_pairs_text(pairs)}", "case")]
                                       + [(SUPPORT_LABELS[s], s) for s in supports.SUPPORT_CASES])
        opts = list(_KIND_OPTIONS)
        opts[0] = (f"as in the case file: {', '.join(sel.kinds)}", "case")
        c["kinds"].input.options = opts
        values = dict(mass=ax.axis.mass, stroke=prof.stroke, speed=prof.speed,
                      acceleration=prof.accel, ramp_time=prof.ramp if prof.ramp_time is None
                      else prof.ramp_time, dwell=prof.dwell_time,
                      life_hours=req.life_hours or 0.0, buckling_length=inst.buckling_length,
                      speed_span=inst.speed_span, min_margin=sel.min_margin)
        for name, v in values.items():
            c[name].value = v
        c["ramp_by"].value = "acceleration" if prof.ramp_time is None else "ramp_time"
        c["supports"].value = "case"
        c["kinds"].value = "case"

    #: the largest case file an upload takes [bytes] (the examples are 1-3 kB)
    MAX_UPLOAD = 256 * 1024

    def _uploaded(self, change):
        files = change["new"]
        if not files:
            return
        with self.output:
            item = files[0]
            self.add_case_text(bytes(item["content"]), item.get("name") or "uploaded.toml")

    def add_case_text(self, content, name):
        """Read an uploaded case file (``content``: bytes or text, ``name``: its file name),
        add it to the case drop-down and choose it. A file the library refuses leaves the
        view as it was and shows the library's message in ``upload_status``
        (``upload_error``); returns the :class:`~leadscrew.cases.Case` or None."""
        shown = Path(str(name).replace("\\", "/")).name or "uploaded.toml"
        try:
            if len(content) > self.MAX_UPLOAD:
                raise InputError(shown, f"{len(content):,} bytes", f"must be a case file of at "
                                 f"most {self.MAX_UPLOAD // 1024} kB", unit="")
            if isinstance(content, (bytes, bytearray, memoryview)):
                try:
                    content = bytes(content).decode("utf-8-sig")
                except UnicodeDecodeError:
                    raise InputError(shown, "not UTF-8 text", "must be a UTF-8 TOML case file",
                                     unit="") from None
            case = loads_case(content, source=shown)
            case.axis(next(iter(case.axes)))
        except InputError as err:
            return self._upload_failed(str(err))
        except Exception as err:          # a library bug must not show a traceback either
            return self._upload_failed(f"{shown}: could not be read ({type(err).__name__}: "
                                       f"{err})")
        key = f"uploaded/{safe_filename(shown, '.toml', 'case')}"
        self._cases[key] = case
        label = f"{case.name}  ({shown}, uploaded)"
        options = [o for o in self.case_choice.input.options if o[1] != key] + [(label, key)]
        self._adding = True
        try:
            self.case_choice.input.options = options
            self.case_choice.value = key
        finally:
            self._adding = False
        self._case_changed(None)
        self.upload_error = None
        axes = (f"axes {', '.join(case.axes)}" if case.machine else "one axis")
        self.upload_status.value = message_html(
            f"opened <code>{html.escape(shown)}</code>: {html.escape(case.name)} "
            f"({html.escape(axes)}, "
            f"{'inch-pound' if case.units == 'inch' else 'metric'} units); it is the chosen "
            "case", ok=True)
        return case

    def _upload_failed(self, text):
        self.upload_error = text
        self.upload_status.value = message_html(html.escape(text) + " — the case shown is "
                                            "unchanged.")
        return None

    def _case_changed(self, change):
        if self._adding:
            return
        with self.output:
            self._quiet = True
            try:
                self._set_axis_options()
                self.set_units(self.case.units, update=False)    # the file's units first
                self._set_from_case()
                self._pick, self._compare_keys = self._case_pick(), None
            finally:
                self._quiet = False
            self.update()

    def _axis_changed(self, change):
        if self._quiet:
            return
        with self.output:
            self._quiet = True
            try:
                self._set_from_case()
                self._pick, self._compare_keys = self._case_pick(), None
            finally:
                self._quiet = False
            self.update()

    def _case_pick(self):
        """The pick of the case file's own screw on its own mounting (designation, buckling
        supports, speed supports), so that the sheet sizes the screw the file names, not
        rank 1 of the screen (issue 21); None for a case without a screw."""
        ax = self.axis_case
        if ax.screw is None:
            return None
        return (ax.screw.designation, str(ax.installation.buckling_supports),
                str(ax.installation.speed_supports))

    def _limits(self):
        by_time = self.controls["ramp_by"].value == "ramp_time"
        for name, off in (("acceleration", by_time), ("ramp_time", not by_time)):
            ctl = self.controls[name]
            ctl.disabled = off

    # --- the engine
    def edited_axis_case(self, x):
        """The chosen axis of the case with the controls' values ``x`` (SI)."""
        ax = self.axis_case
        ramp = (dict(acceleration=x["acceleration"], ramp_time=None)
                if x["ramp_by"] == "acceleration"
                else dict(acceleration=None, ramp_time=x["ramp_time"]))
        profile = replace(ax.profile, stroke=x["stroke"], speed=x["speed"], dwell=x["dwell"],
                          cycles_per_hour=None, **ramp)
        inst = replace(ax.installation, buckling_length=x["buckling_length"],
                       speed_span=x["speed_span"])
        sel = ax.selection
        if x["supports"] != "case":
            inst = replace(inst, buckling_supports=x["supports"], speed_supports=x["supports"])
            sel = replace(sel, supports=((x["supports"], x["supports"]),))
        if x["kinds"] != "case":
            sel = replace(sel, kinds=x["kinds"])
        sel = replace(sel, min_margin=x["min_margin"])
        req = replace(ax.requirements, life_hours=x["life_hours"] or None)
        return replace(ax, axis=replace(ax.axis, mass=x["mass"]), profile=profile,
                       installation=inst, requirements=req, selection=sel)

    def _key(self, sel, i):
        return (sel.screws[int(sel.screw_index[i])].designation,
                str(sel.buckling_supports[i]), str(sel.speed_supports[i]))

    def _find(self, sel, order, key):
        """The ranked candidate of pick ``key``: the same screw on the same mounting, else the
        same screw (on its best mounting now); None when the screw is not screened."""
        if key is None:
            return None
        hit = next((int(i) for i in order if self._key(sel, i) == key), None)
        if hit is None:
            hit = next((int(i) for i in order if self._key(sel, i)[0] == key[0]), None)
        return hit

    def compute(self, x):
        """The screen of the edited axis, its ranking, the chosen candidate and its report.
        The same inputs, case, axis and pick give the result before again (a unit toggle
        changes only how it is shown)."""
        key = (self.axis_choice.value, tuple(sorted(x.items())), self._pick)
        case = self.case
        if self._computed is None or self._computed[0] is not case or \
                self._computed[1] != key:
            self._computed = (case, key, self._compute(x))
        return self._computed[2]

    def _compute(self, x):
        edited = self.edited_axis_case(x)
        sel = screen(edited)
        order = sel.order()
        chosen = int(order[0])
        if self._pick is not None:
            found = self._find(sel, order, self._pick)
            chosen = chosen if found is None else found
        return {"axis_case": edited, "selection": sel, "order": order, "chosen": chosen,
                "report": sel.report(chosen)}

    # --- the sizing sheet of the chosen candidate
    def make_rows(self, x, r):
        sel, i, rep = r["selection"], r["chosen"], r["report"]
        screw, inst = sel.candidate(i)
        rows = [
            Row("screw", screw.designation, "", role="input", note=screw.kind),
            Row("lead", screw.lead, "length", role="input"),
            Row("root diameter", screw.root_diameter, "length", role="input"),
            Row("screw length", screw.length, "length", role="input"),
            Row("buckling length", inst.buckling_length, "length", role="input",
                note=inst.buckling_supports),
            Row("span between bearings", inst.speed_span, "length", role="input",
                note=inst.speed_supports),
            Row("end-fixity factors", inst.convention_used, "", role="input",
                note=f"{inst.form} form (convention {inst.convention!r})"),
        ]
        if "torque_model" in rep.quantities:
            model = rep.quantities["torque_model"].value
            rows.append(Row("drive torque model", model, "", role="input",
                            note="power flow, both efficiencies" if model == "physical"
                            else "THK's catalogue procedure"))
        for key, label in (("peak_force", "peak axial force"),
                           ("rms_force", "RMS axial force"),
                           ("max_screw_speed", "top screw speed")):
            value, kind, text = rep.quantities[key]
            rows.append(Row(label, value, kind, role="input", note=text))
        rows += [Row(c.name, c.value, c.kind, c.limit, c.sense, note=c.source)
                 for c in rep.checks]
        gov = rep.governing
        self._governing = gov.name if gov is not None else None
        return rows

    def render_rows(self, rows):
        r = self.result
        rep = r["report"]
        verdict = "passes every check" if rep.passed else "fails"
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        return _bare(render_table(rows, self.units, highlight=self._governing,
                                  caption=f"Sizing sheet: {rep.name} (rank {rank}), {verdict}"))

    def draw(self, x, r):
        self._show_candidates(r)
        self._show_compare(r)
        self._show_phases(r["report"])
        self._name_file(r)

    def _label(self, sel, i, rank, verdicts=None):
        """The drop-down's text of candidate ``i`` at ``rank``; ``verdicts``: the
        :meth:`_verdicts` of the candidates shown, worked out once for all of them."""
        screw = sel.screws[int(sel.screw_index[i])]
        status, name, why = (verdicts or self._verdicts(sel, [i]))[i]
        gov = percent_text(sel.governing_margin[i])
        if status == "pass":
            verdict = f"pass, governing {name} {gov}"
        elif status == BELOW_MINIMUM:
            verdict = f"{BELOW_MINIMUM}: {name} {gov}"
        else:
            verdict = f"FAIL: {why} {gov}"
        supp = _pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
        return f"{rank}. {screw.designation} · {supp} · {verdict}"

    @staticmethod
    def _verdicts(sel, shown):
        """``{candidate: (status, governing check's name, rejected by)}`` for the candidates
        ``shown``, each per-candidate array of the selection taken once for all of them."""
        idx = np.asarray(shown, dtype=np.intp)
        passed, below = sel.passed[idx], sel.below_minimum[idx]
        names, why = sel.governing_names[idx], sel.rejected_by(idx)
        return {int(i): ("pass" if p else BELOW_MINIMUM if b else "fail", n, w)
                for i, p, b, n, w in zip(idx, passed, below, names, why)}

    def _show_candidates(self, r):
        sel, order, chosen = r["selection"], r["order"], r["chosen"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        shown = [int(i) for i in order[:self.TOP]]
        if chosen not in shown:
            shown.append(chosen)
        verdicts = self._verdicts(sel, shown)
        self._picking = True
        try:
            with self.candidate.input.hold_sync():     # options and choice in one message
                self.candidate.input.options = [(self._label(sel, i, ranks[i], verdicts), i)
                                                for i in shown]
                self.candidate.value = chosen
        finally:
            self._picking = False
        # the rows shown only: the ranking's first rows, down to the chosen one's
        frame = self.candidates_frame(r, top=max(ranks[i] for i in shown))
        top = frame.loc[[ranks[i] for i in shown]]
        counts = sel.rejections(unique=True)
        why = ", ".join(f"{k} {v}" for k, v in counts.items())
        cap = (f"{sel.summary()}. The top {len(shown)} (passing first, smallest screw first)"
               + (f"; screws rejected by: {why}" if why else ""))
        self.candidates_table.value = _bare(render_frame(
            top, caption=cap, status=("passed",), percent=("margin",), chosen=ranks[chosen],
            number=sig4))

    def candidates_frame(self, r=None, top=None):
        """The ranked candidates (:meth:`SelectionResult.to_frame`) in the view's units,
        without the spans (they are the installation's, the same for every candidate);
        ``top``: the first ``top`` only."""
        r = r or self.result
        frame = r["selection"].to_frame(self.units.name, top=top)
        drop = [c for c in frame.columns if c.startswith(("buckling length", "speed span"))]
        return frame.drop(columns=drop)

    # --- candidates side by side
    def _short_label(self, sel, i, rank):
        screw = sel.screws[int(sel.screw_index[i])]
        supp = _pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
        return f"{rank}. {screw.designation} · {supp}"

    def _show_compare(self, r):
        sel, order, chosen = r["selection"], r["order"], r["chosen"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        if self._compare_keys is None:
            self._compare_keys = [self._key(sel, int(i)) for i in order[:2]]
        keys = (list(self._compare_keys) + [None] * 3)[:3]
        picks = [self._find(sel, order, k) for k in keys]
        shown = [int(i) for i in order[:self.TOP]]
        shown += [i for i in [chosen] + picks if i is not None and i not in shown]
        options = [("—", -1)] + [(self._short_label(sel, i, ranks[i]), i)
                                 for i in sorted(shown, key=ranks.get)]
        self._picking = True
        try:
            for ch, i in zip(self.compare_choices, picks):
                with ch.input.hold_sync():               # one message, not two or three
                    ch.input.options = options
                    ch.value = -1 if i is None else i
        finally:
            self._picking = False
        self._compare_keys = [None if i is None else self._key(sel, i) for i in picks]
        self._render_compare(r)

    def compare_picks(self):
        """The candidates picked for the side-by-side table (indices into the selection), in
        the order of the drop-downs, each once."""
        out = []
        for ch in self.compare_choices:
            v = ch.value
            if v is not None and v != -1 and int(v) not in out:
                out.append(int(v))
        return out

    def comparison(self, r=None):
        """The :class:`~leadscrew.compare.Comparison` of the picked candidates (their
        :meth:`SelectionResult.report <leadscrew.selection.SelectionResult.report>`) in the
        view's units; None with fewer than two picked."""
        r = r or self.result
        picks = self.compare_picks()
        if len(picks) < 2:
            return None
        sel, order = r["selection"], r["order"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        reports = [r["report"] if i == r["chosen"] else sel.report(i) for i in picks]
        titles = [f"{ranks[i]}. {sel.screws[int(sel.screw_index[i])].designation}"
                  for i in picks]
        return compare_reports(reports, titles, self.units, min_margin=sel.required_margin)

    def _compare_subtitles(self, r):
        sel = r["selection"]
        return [_pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
                for i in self.compare_picks()]

    def _render_compare(self, r):
        cmp = self.comparison(r)
        if cmp is None:
            self.compare_table.value = (
                "<div class='ls-note'>Pick two or three candidates above to see every check "
                "of each side by side.</div>")
            return
        self.compare_table.value = _bare(render_comparison(cmp, self._compare_subtitles(r)))

    def _compare_changed(self, change):
        if self._picking or self.result is None:
            return
        with self.output:
            sel = self.result["selection"]
            self._compare_keys = [None if ch.value in (None, -1) else self._key(sel, ch.value)
                                  for ch in self.compare_choices]
            self._render_compare(self.result)

    def _show_phases(self, rep):
        self.phase_table.value = _bare(render_frame(
            self.phase_frame(rep),
            caption="Duty cycle of the chosen screw: the eight phases of a round trip"))

    def phase_frame(self, rep=None):
        """The duty cycle of the chosen screw (``rep``: its report) in the view's units."""
        import pandas as pd
        rep = rep or self.result["report"]
        u = self.units
        frame = rep.phase_table.to_frame()
        columns = {}
        for col, (label, kind) in _PHASE_KINDS.items():
            if col in frame:
                si = frame[col].to_numpy() * _PHASE_SIZES.get(col, 1.0)
                columns[f"{label} [{u.label(kind)}]"] = u.to_display(si, kind)
        if rep.drive is not None:
            columns[f"motor torque [{u.label('torque')}]"] = u.to_display(rep.drive.torque,
                                                                           "torque")
        return pd.DataFrame(columns, index=frame.index)

    def _candidate_changed(self, change):
        if self._picking or self.result is None or change["new"] in (None, -1):
            return
        with self.output:
            r = dict(self.result)
            sel = r["selection"]
            r["chosen"] = int(change["new"])
            r["report"] = sel.report(r["chosen"])
            self._pick = self._key(sel, r["chosen"])
            self.result = r
            self._rows = self.make_rows(self.inputs, r)
            self.table.value = self.render_rows(self._rows)
            self.draw(self.inputs, r)

    # --- printed summaries (for a notebook cell that nbval checks)
    def candidates_report(self, n=5):
        """The first ``n`` ranked candidates as text, with the count."""
        sel, order = self.result["selection"], self.result["order"]
        lines = [sel.summary()]
        for k, i in enumerate(order[:n]):
            lines.append(self._label(sel, int(i), k + 1))
        return "\n".join(lines)

    # --- export
    def _name_file(self, r):
        screw = r["selection"].screws[int(r["selection"].screw_index[r["chosen"]])]
        parts = [Path(self.case_choice.value).stem]
        if self.case.machine:
            parts.append(self.axis_choice.value)
        name = slug("-".join(parts + [screw.designation])) + ".xlsx"
        if self.exporter is not None and self.exporter.filename.value in (self._auto_name,
                                                                          ""):
            self.exporter.filename.value = name
        self._auto_name = name

    def export_filename(self):
        return self._auto_name

    def export_objects(self, x):
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        ax = r["axis_case"]
        return ax.axis, ax.profile, screw, inst, ax.motor, ax.requirements

    def export_spec(self):
        """The case with the edited axis and the chosen candidate (a machine's other axes as in
        the case file), and the candidates, for :func:`leadscrew.excel.export_axes`."""
        x = self.read_inputs()
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        ax = r["axis_case"]
        case, name = self.case, self.axis_choice.value
        objs = (ax.axis, ax.profile, screw, inst, ax.motor, ax.requirements)
        frame = r["selection"].to_frame(self.units.name)
        if case.machine:
            axes = {n: (objs if n == name else (a.axis, a.profile, a.screw, a.installation,
                                                a.motor, a.requirements))
                    for n, a in case.axes.items() if n == name or a.screw is not None}
            candidates = {name: frame}
        else:
            axes, candidates = {name: objs}, frame
        date = case.date.isoformat() if hasattr(case.date, "isoformat") else (case.date or "")
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        notes = (case.notes + " " if case.notes else "") + (
            f"Sized in notebook 07: {screw.designation}, rank {rank} of "
            f"{r['selection'].count} candidates" + (f" for axis {name}" if case.machine else "")
            + "; inputs as edited in the view.")
        meta = dict(name=case.name, revision=case.revision, date=date, units=self.units.name,
                    quantity=case.quantity, notes=notes, machine=case.machine)
        return axes, meta, candidates

    def export_case(self):
        """The case file's :class:`~leadscrew.cases.Case` with the chosen axis as edited in
        the view and the chosen candidate as its screw (its supports as the installation's),
        in the view's units; a machine's other axes as in the file."""
        x = self.read_inputs()
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        edited = replace(r["axis_case"], screw=screw, installation=inst)
        axes = dict(self.case.axes)
        axes[self.axis_choice.value] = edited
        return replace(self.case, axes=axes, units=self.units.name)

    report_source = "notebook 07_sizing"

    def review_part(self):
        """The review report's :class:`leadscrew.review.Part` of the chosen candidate: the
        axis as edited with its screw (as the case file writes it), what was screened, every
        check of its :class:`~leadscrew.sizing.SizingReport` (the governing one marked), its
        quantities, the margin chart, the duty cycle and the top of the ranking."""
        r, u = self.result, self.units
        rep, sel = r["report"], r["selection"]
        screw, inst = sel.candidate(r["chosen"])
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        c = self.controls
        screened = (
            review.Line("candidate sized", screw.designation, "",
                        f"rank {rank} of {sel.count} screened, {sel.passed_count} pass"),
            review.Line("end supports screened", next(
                lab for lab, v in c["supports"].input.options if v == c["supports"].value)),
            review.Line("screw kinds screened", next(
                lab for lab, v in c["kinds"].input.options if v == c["kinds"].value)))
        edited = replace(r["axis_case"], screw=screw, installation=inst)
        checks = review.checks_from_report(rep, u)
        chart = review.margin_chart(checks)
        frame = self.candidates_frame(r)
        keep = [k for k in frame.columns if not k.startswith(("screw speed", "life", "RMS"))]
        top = frame[keep].head(10)
        title = f"axis {self.axis_choice.value}: {screw.designation}" if self.case.machine \
            else ""
        return review.Part(
            title=title, inputs=screened + review.case_inputs(edited, u), checks=checks,
            results=review.quantities_from_report(rep, u),
            figures=(review.Figure("Margin of every check of the chosen screw (governing "
                                   "outlined)", chart, width="82%"),) if chart else (),
            tables=(review.table_from_frame("Duty cycle of the chosen screw: the phases of a "
                                            "round trip", self.phase_frame(rep)),
                    review.table_from_frame(
                        f"The ranking: top {len(top)} of {sel.count} candidates", top,
                        percent=("margin",), status=("passed",),
                        note="passing first, smallest screw first; the chosen rank is "
                             f"{rank}")))

    def review_report(self, notes=""):
        """The review report (HTML text) of the chosen candidate, the case's notes and
        ``notes`` under Notes."""
        self.read_inputs()
        if self.error:
            raise InputError("inputs", "refused", f"must be valid for a report: {self.error}")
        case = self.case
        text = "\n\n".join(t for t in (notes.strip(), f"Case notes: {case.notes}"
                                        if case.notes else "") if t)
        return review.review_html(
            case.name, [self.review_part()], revision=case.revision, date=case.date or "",
            units=self.units, source=f"{self.report_source}, case file "
            f"{Path(self.case_choice.value).name}" + (f", axis {self.axis_choice.value}"
                                                      if case.machine else ""),
            notes=text)

    def _layout(self):
        c = self.controls
        head = lambda t: widgets.HTML(f"<h4 style='margin:10px 0 2px'>{html.escape(t)}</h4>")  # noqa: E731
        motion = widgets.VBox([c[n].widget for n in ("mass", "stroke", "speed", "ramp_by",
                                                      "acceleration", "ramp_time", "dwell",
                                                      "life_hours")])
        mount = widgets.VBox([c[n].widget for n in ("buckling_length", "speed_span",
                                                     "supports", "kinds", "min_margin")])
        return widgets.VBox([
            self.css,
            head("1 · The case and its requirements"),
            widgets.HBox([self.case_choice.widget, self.upload],
                         layout=widgets.Layout(flex_flow="row wrap", align_items="center",
                                               grid_gap="0 12px")),
            self.upload_status, self.axis_choice.widget, self.unit_toggle,
            widgets.HBox([motion, mount], layout=widgets.Layout(flex_flow="row wrap",
                                                                grid_gap="0 24px")),
            self.message,
            head("2 · Candidates from the catalogues"),
            self.candidates_table, self.candidate.widget,
            head("3 · Side by side: two or three candidates, check by check"),
            widgets.VBox([ch.widget for ch in self.compare_choices]), self.compare_table,
            head("4 · The sizing sheet of the chosen screw"),
            self.table, self.phase_table,
            head("5 · Take it away: the workbook, the case file, the review report"),
        ] + self._export_widgets() + [self.output])
