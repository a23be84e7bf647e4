"""Hostile input as a test suite: every public function and every case-file field, each fed
one bad value at a time, must give a result that is a finite number or raise
:class:`~leadscrew.errors.InputError` (a ``ValueError``) naming what is wrong. Any other
exception (TypeError, OverflowError, ZeroDivisionError ...) or a nan/inf result fails, and the
counts of each outcome are printed.
"""

import collections
import dataclasses
import itertools
import importlib
import inspect
import json
import math
import os
import pkgutil
import re
from pathlib import Path

import numpy as np
import pytest

from leadscrew.cases import loads_case
from leadscrew.errors import InputError

from conftest import FULL, examples

ROOT = Path(__file__).resolve().parents[1]

#: packages not walked: their public callables need ipywidgets and a kernel (views) or an
#: openpyxl workbook (excel, and leadscrew.export which re-exports it); tests/test_views*.py
#: and tests/test_excel*.py call them. leadscrew.__main__ runs the command line.
NOT_WALKED = ("leadscrew.views", "leadscrew.excel", "leadscrew.__main__")
#: public callables not called, with why: each would be called with one bad value at a time
#: and cannot be meaningfully (they take functions, or run the command line)
NOT_CALLED = {
    "leadscrew.formula.formula": "a decorator: takes a kernel function",
    "leadscrew.checks.guarded": "a decorator: takes a function",
    "leadscrew.exercises.solve": "takes a function to solve",
    "leadscrew.cli.main": "the command line (tests/test_cli.py)",
    "leadscrew.cli.build_parser": "the command line's parser (tests/test_cli.py)",
    "leadscrew.model.declare": "runs the model on an evaluation (size_axis, screen, workbook)",
    "leadscrew.evaluations.Evaluation": "the model's evaluations: built by size_axis and screen",
    "leadscrew.evaluations.Report": "the model's evaluations: built by size_axis",
    "leadscrew.evaluations.Candidates": "the model's evaluations: built by screen",
    "leadscrew.excel.cells.Cells": "the workbook's cells of an axis (tests/test_excel*.py)",
}

#: a valid value for each parameter name of the public callables (SI units); the example
#: objects (a case, an axis case, a report ...) are added by _valid()
VALID = dict(
    root_diameter=0.02, diameter=0.02, nominal_diameter=0.025, length=1.0, lead=0.005,
    supports="fixed-supported", convention="article", force=1000.0,
    axial_force=1000.0, efficiency=0.5, back_efficiency=0.4, safety_factor=2.0, modulus=2.0e11,
    density=7800.0, speed=10.0, linear_speed=0.1, ball_center_diameter=0.021, dn_limit=70000,
    mean_diameter=0.022, friction=0.1, half_angle=0.2618, collar_friction=0.0,
    collar_diameter=0.0, mass=10.0, backlash=1e-5, travel=0.5, grade="C5", standard="JIS",
    counts_per_rev=2000, microsteps=1, gear_ratio=1.0, torque=1.0, shear_modulus=8e10,
    dynamic_rating=10000.0, load=500.0, revolutions=1e9, reliability=0.9, load_factor=1.2,
    forces=[100.0, -100.0], distances=[1.0, 1.0], speeds=[10.0, 10.0], times=[1.0, 1.0],
    preload=100.0, method="per-direction", static_rating=20000.0, peak_force=1000.0,
    allowable_stress=147e6, stroke=0.5, delta_t=2.0, expansion=11.8e-6, stiffness=1e8,
    critical_speed=100.0, weight=100.0, held="none", positions=[0.0, 0.1, 0.05], first=0.1,
    second=0.05, tolerance=1e-5, resolution=1e-5, value=1.0, kind="buckling", units="metric",
    name="metric", material="steel", nut_material="bronze", starts=1, span=1.0, margin=0.8,
    hours=1000.0, motor_speed=100.0, rated_life=1e9, stiffnesses=[1e8, 2e8],
    nut_length=0.03, area=1e-3, pressure=1e6, velocity=0.05, screw_speed=100.0, far=0.5,
    near=0.1, spring_mass=1.0, natural_frequency=150.0, servo_bandwidth=50.0, ratio=2.0,
    wear_depth=2e-4, wear_rate=1e-15, sliding_distance=1e5)

#: one bad value at a time, in place of each parameter
_LOOP = []
_LOOP.append(_LOOP)                    # a list that holds itself: recursion
HOSTILE = (-1.0, 0.0, -0.0, math.nan, math.inf, -math.inf, 1e308, 1e-308, 5e-324, "x",
           "nonsense", "", None, True, [], [1.0], (1.0, 2.0), {"a": 1.0}, 1j, b"1", 10**400,
           np.int64(3), np.array([1.0, math.nan]), _LOOP)


def _finite(x, _depth=0):
    """True if ``x`` holds no nan, inf or complex number (in a tuple, list, dict, array or
    the fields of a dataclass)."""
    if _depth > 20:
        return True
    if isinstance(x, (bool, np.bool_, str, bytes)) or x is None:
        return True
    if isinstance(x, (complex, np.complexfloating)):
        return False
    if isinstance(x, (float, np.floating)):
        return math.isfinite(x)
    if isinstance(x, np.ndarray):
        if x.dtype.kind == "c":
            return False
        if x.dtype.kind == "f":
            return bool(np.isfinite(x).all())
        if x.dtype.kind == "O":
            return all(_finite(y, _depth + 1) for y in x.flat)
        return True
    if isinstance(x, (tuple, list)):
        return all(_finite(y, _depth + 1) for y in x)
    if isinstance(x, dict):
        return all(_finite(y, _depth + 1) for y in x.values())
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return all(_finite(getattr(x, f.name), _depth + 1) for f in dataclasses.fields(x))
    return True


def _public_callables():
    """(qualified name, callable) for every function and class named in the ``__all__`` of
    every walked module, each once (a re-export is the same callable)."""
    import leadscrew
    seen = {}
    for info in pkgutil.walk_packages(leadscrew.__path__, "leadscrew."):
        if info.name.startswith(NOT_WALKED):
            continue
        mod = importlib.import_module(info.name)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            home = getattr(obj, "__module__", "") or ""
            if home.startswith(NOT_WALKED):
                continue
            seen.setdefault(f"{home}.{obj.__qualname__}", obj)
    return sorted(seen.items())


#: the argument values of one callable where a parameter name means something else there
#: (``text`` of a case file, of a quantity, of a cell ...); "*" gives ``*args``
ARGS = {
    "leadscrew.cases.loads_case": dict(text='name = "x"'),
    "leadscrew.quantities.parse_quantity": dict(text="5 mm", kind="length"),
    "leadscrew.quantities.format_quantity": dict(value=0.005, kind="length", system="metric"),
    "leadscrew.quantities.case_kind": dict(kind="length"),
    "leadscrew.quantities.plain_number": dict(source="x.toml", path="screw.starts", value=2),
    "leadscrew.quantities.CaseError": dict(source="x.toml", path="screw.lead", value=1.0,
                                           allowed="must be > 0"),
    "leadscrew.exercises.parse_number": dict(text="5", unit=""),
    "leadscrew.exercises.Question": dict(prompt="How long?", answer=1.0),
    "leadscrew.formula.Expr": dict(text="A1", value=1.0),
    "leadscrew.results.Quantity": dict(value=1.0, kind="length", text="1 m"),
    "leadscrew.units.unit_kind": dict(name="length"),
    "leadscrew.units.unit_system": dict(name="metric"),
    "leadscrew.data.table": dict(name="materials"),
    "leadscrew.supports.conventions": dict(kind="buckling"),
    "leadscrew.supports.convention_table": dict(kind="buckling"),
    "leadscrew.supports.end_fixity_factor": dict(supports="fixed-supported", kind="buckling"),
    "leadscrew.supports.convention_used": dict(form="article", convention="article"),
    "leadscrew.schema.end_supports": dict(name="fixed-supported"),
    "leadscrew.schema.choices": dict(name="orientation"),
    "leadscrew.schema.fields_of": dict(group="screw"),
    "leadscrew.schema.field_of": dict(group="screw", name="lead"),
    "leadscrew.schema.validate": dict(group="screw", values={"lead": 0.005}),
    "leadscrew.schema.check_text": dict(where="notes", value="text"),
    "leadscrew.threads.acme_thread": dict(designation="1/2-10 ACME-2G"),
    "leadscrew.threads.trapezoidal_thread": dict(designation="Tr12x3"),
    "leadscrew.threads.thread_designations": dict(kind="acme"),
    "leadscrew.catalogue.catalogue_screw": dict(designation="HIWIN R16-05T3-FSIDIN",
                                                length=1.0),
    "leadscrew.excel.cells.standard_used": dict(standard="JIS"),
    "leadscrew.excel.cells.accuracy_rows": dict(grade="C5", used="JIS"),
    "leadscrew.checks.finite": dict(name="x", value=1.0),
    "leadscrew.checks.positive": dict(name="x", value=1.0),
    "leadscrew.checks.non_negative": dict(name="x", value=1.0),
    "leadscrew.checks.fraction": dict(name="x", value=0.5),
    "leadscrew.checks.at_least": dict(name="x", value=1.0, low=0.5),
    "leadscrew.checks.choice": dict(name="x", value="a", choices=("a", "b")),
    "leadscrew.checks.is_array": dict(value=1.0),
    "leadscrew.errors.InputError": dict(parameter="lead", value=1.0, allowed="must be > 0"),
    "leadscrew.errors.UnknownNameError": dict(parameter="kind", value="x", choices=("a",)),
    "leadscrew.errors.LeadScrewError": {"*": ["message"]},
    "leadscrew.errors.Shown": {"*": ["text"]},
    "leadscrew.errors.show_value": dict(value=1.0),
    "leadscrew.margins.margin": dict(value=1.0, limit=2.0, sense="max"),
    "leadscrew.margins.margin_below": dict(value=1.0, limit=2.0),
    "leadscrew.margins.margin_above": dict(value=1.0, limit=2.0),
    "leadscrew.margins.passes": dict(m=0.5),
    "leadscrew.margins.governing_index": dict(margins=[0.5, 0.2, None]),
    "leadscrew.life.rating_basis_travel": dict(basis="1e6 in", lead=0.005),
    "leadscrew.life.rating_on_basis": dict(rating=10000.0, lead=0.005, basis="1e6 in"),
    "leadscrew.life.rating_on_revolution_basis": dict(rating=10000.0, lead=0.005,
                                                      basis="1e6 in"),
    "leadscrew.life.combined_life": dict(life_one_way=1e9, life_other_way=2e9),
    "leadscrew.life.life_hours": dict(revolutions=1e9, mean_screw_speed=100.0),
    "leadscrew.life.life_revolutions": dict(dynamic_rating=10000.0, equivalent_load=500.0),
    "leadscrew.life.required_dynamic_rating": dict(equivalent_load=500.0, revolutions=1e9),
    "leadscrew.motion.round_trip": dict(ramp_time=0.1, run_time=0.8, dwell=0.5,
                                        peak_speed=1.0, acceleration=10.0),
    "leadscrew.stiffness.series_stiffness": {"*": [1e8, 2e8]},
    "leadscrew.stiffness.shaft_stiffness": dict(root_diameter=0.02, nut_distance=0.3),
    "leadscrew.speed.critical_speed_under_axial_load": dict(
        critical_speed=100.0, axial_force=1000.0, buckling_load=5000.0),
    "leadscrew.thrust.drive_torque": dict(thrust=1000.0, lead=0.005, efficiency=0.9),
    "leadscrew.thrust.drive_torque_article_text": dict(thrust=1000.0, lead=0.005,
                                                       efficiency=0.9),
    "leadscrew.thrust.torque_budget": dict(thrust=1000.0, lead=0.005, efficiency=0.9),
    "leadscrew.resolution.lead_tradeoff": dict(lead=0.005, motor_speed=300.0, motor_torque=1.0,
                                               efficiency=0.9, counts_per_rev=10000),
    "leadscrew.backlash.flank_held": dict(axial_forces=[100.0, -50.0]),
    "leadscrew.backlash.load_positions": dict(commanded=[0.0, 0.1, 0.05], backlash=1e-5),
    "leadscrew.review.number": dict(x=1.5),
    "leadscrew.review.exact": dict(x=1.5),
    "leadscrew.review.margin_text": dict(margin=0.25),
    "leadscrew.review.paper_for": dict(units="metric"),
    "leadscrew.review.Line": dict(label="lead", value="5", unit="mm"),
    "leadscrew.review.CheckLine": dict(name="buckling", value="1", limit="2", unit="kN"),
    "leadscrew.review.Figure": dict(caption="a figure", png=b"\x89PNG"),
    "leadscrew.review.Table": dict(title="t", columns=("a",), rows=(("1",),)),
    "leadscrew.review.review_html": dict(case_name="a case", parts=()),
    "leadscrew.selection.check_name": dict(key="buckling"),
    "leadscrew.evaluations.grid_blocks": dict(n_screws=3, n_mountings=4),
    "leadscrew.evaluations.CandidateValues": dict(shape=(3, 4)),
    "leadscrew.compare.Cell": dict(value=1.0, limit=2.0, margin=0.5, passed=True),
    "leadscrew.compare.Candidate": dict(title="a", passed=True, governing="buckling",
                                        margin=0.5),
    "leadscrew.formula.sumproduct": {"*": [[1.0, 2.0], [3.0, 4.0]]},
    "leadscrew.formula.join": {"*": ["a", "b"]},
    "leadscrew.formula.choose": {"*": [1, "a", "b"]},
    "leadscrew.formula.lookup": dict(table="T", key="a", keys=("a", "b"), value=1.0),
    "leadscrew.formula.index": dict(table=(1.0, 2.0), row=1),
    "leadscrew.formula.vlookup": dict(key="a", table={"a": (1.0, 2.0)}, column=1),
    "leadscrew.formula.match": dict(key="a", keys=("a", "b")),
    "leadscrew.formula.count_if": dict(cells=(1.0, 2.0), criterion=1.0),
    "leadscrew.formula.left": dict(x="abc", n=2),
    "leadscrew.formula.mid": dict(x="abc", start=1, n=2),
    "leadscrew.formula.find": dict(needle="b", x="abc"),
    "leadscrew.formula.substitute": dict(x="abc", old="b", new="c"),
    "leadscrew.formula.decimal_text": dict(x=1.5, decimals=2),
    "leadscrew.formula.round_to": dict(x=1.2345, digits=2),
    "leadscrew.formula.iferror": dict(x=1.0, fallback=0.0),
    "leadscrew.formula.where": dict(cond=True, a=1.0, b=2.0),
    "leadscrew.formula.excel_text": dict(v="a"),
}
#: the formula helpers of one or two numbers x, a, b (cells or floats)
for _f in ("sqrt", "absolute", "sin", "cos", "blank", "given", "range_abs", "total", "peak_abs",
           "largest", "smallest", "excel_number", "text_part", "trim", "lower", "is_number",
           "length", "number_of"):
    ARGS.setdefault(f"leadscrew.formula.{_f}", dict(x=1.5))
for _f in ("minimum", "maximum", "both", "either"):
    ARGS.setdefault(f"leadscrew.formula.{_f}", dict(a=1.0, b=2.0))


def _examples():
    """The example objects the baselines are made of: one of each value class, from the
    example case thk_transfer.toml, and the valid value of each parameter that takes one."""
    from leadscrew import accuracy, compare, motion, resolution, review, selection, thrust
    from leadscrew.cases import Selection, load_case
    from leadscrew.catalogue import catalogue
    from leadscrew.exercises import Feedback, Question, Quiz
    from leadscrew.schema import field_of
    from leadscrew.threads import acme_thread
    from leadscrew.units import unit_kind, unit_system
    case = load_case(ROOT / "data" / "cases" / "thk_transfer.toml")
    ac = next(iter(case.axes.values()))
    report = ac.report()
    table = motion.phases(ac.axis, ac.profile, ac.screw.lead)
    question = Question("How long?", 1.0, unit="m")
    objects = [case, ac, ac.design, report, table, Selection(),
               accuracy.error_budget(0.5, "C5"),
               resolution.lead_tradeoff([0.005, 0.01], 300.0, 1.0, 0.9, 10000),
               thrust.torque_budget(1000.0, 0.005, 0.9), acme_thread("1/2-10 ACME-2G"),
               unit_kind("length"), unit_system("metric"), field_of("screw", "lead"),
               catalogue()[0], compare.compare_reports([report, report], ["a", "b"]),
               selection.screen(ac), review.Part("a part"), question, Quiz([question]),
               Feedback(True, "right")]
    valid = dict(
        VALID, case=case, axis_case=ac, design=ac.design, report=report, reports=[report, report],
        titles=["a", "b"], phase_table=table, axis=ac.axis, profile=ac.profile, screw=ac.screw,
        installation=ac.installation, motor=ac.motor, requirements=ac.requirements,
        selection=ac.selection, us=unit_system("metric"), system="metric",
        checks=report.checks, questions=[question], path=ROOT / "data" / "cases" /
        "thk_transfer.toml", obj=ac.screw, response="1.0", title="a title", axis_name="X",
        frame=__import__("pandas").DataFrame({"a": [1.0]}), designation="HIWIN R16-05T3-FSIDIN",
        top=5)
    return objects, valid


#: methods not called: they build widgets
NOT_CALLED_METHODS = ("widget",)


def _signature(f):
    try:
        return inspect.signature(f)
    except (TypeError, ValueError):     # a builtin's constructor (an exception, a str)
        return None


def _baseline(qual, f, valid, examples):
    """(positional, keyword) arguments of valid values for ``f``, or the reason there are
    none: the fields of the example object of a value class, else ARGS, else VALID by name."""
    if qual in NOT_CALLED:
        return NOT_CALLED[qual]
    given = ARGS.get(qual)
    if given is None and inspect.isclass(f) and f in examples and (
            dataclasses.is_dataclass(f) or hasattr(f, "_fields")):
        ex = examples[f]
        names = f._fields if hasattr(f, "_fields") else [
            x.name for x in dataclasses.fields(f) if x.init]
        given = {n: getattr(ex, n) for n in names}
    given = dict(given or {})
    star = given.pop("*", [])
    sig = _signature(f)
    kwargs = {}
    for p in (sig.parameters.values() if sig else ()):
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) or (inspect.ismethod(f) and
                                                           p.name == "self"):
            continue
        if p.name in given:
            kwargs[p.name] = given[p.name]
        elif p.name in valid:
            kwargs[p.name] = valid[p.name]
        elif p.default is p.empty:
            return f"no valid value for {p.name!r}"
    try:
        f(*star, **kwargs)
    except Exception as err:            # noqa: BLE001 - a baseline that does not work
        return f"the baseline raises {type(err).__name__}: {err}"
    return star, kwargs


def _callables_and_methods(valid, examples):
    """The public callables, then the public methods of an instance of each class: the
    example object of that class, or one built from the class' baseline."""
    out = []
    for qual, f in _public_callables():
        out.append((qual, f))
        if not inspect.isclass(f) or qual in NOT_CALLED:
            continue
        obj = examples.get(f)
        if obj is None:
            base = _baseline(qual, f, valid, examples)
            if isinstance(base, str):
                continue
            obj = f(*base[0], **base[1])
        for name, m in inspect.getmembers(type(obj), inspect.isfunction):
            if name.startswith("_") or name in NOT_CALLED_METHODS or \
                    not (m.__module__ or "").startswith("leadscrew"):
                continue
            out.append((f"{qual}().{name}", getattr(obj, name)))
    return out


def _describe(qual, star, kwargs, param, bad):
    shown = ", ".join([repr(a)[:60] for a in star] + [
        f"{k}={(bad if k == param else v)!r:.60}" for k, v in kwargs.items()])
    return f"{qual}({shown})"


#: callables that still break the contract (issue 18 item 7, left for later): their calls
#: are counted, not failed; a callable leaves this list when it holds the contract. The
#: formula helpers compute on cells as Excel does (nan passes through, as #NUM! would);
#: margins.margin's array form is the screen's, nan where a candidate has no value.
NOT_HELD_YET = frozenset((
    "leadscrew.accuracy.error_budget", "leadscrew.accuracy.lead_deviation",
    "leadscrew.accuracy.travel_variation", "leadscrew.backlash.load_positions",
    "leadscrew.backlash.preload_drag_torque", "leadscrew.case_writer.case_to_dict",
    "leadscrew.case_writer.dump_case", "leadscrew.case_writer.dumps_case",
    "leadscrew.cases.AxisCase().report", "leadscrew.cases.load_case",
    "leadscrew.cases.written_tables", "leadscrew.catalogue.catalogue",
    "leadscrew.catalogue.catalogue_screw", "leadscrew.catalogue.catalogue_screws",
    "leadscrew.excel.cells.accuracy_rows", "leadscrew.excel.cells.standard_used",
    "leadscrew.checks.at_least", "leadscrew.checks.choice", "leadscrew.checks.fraction",
    "leadscrew.compare.compare_reports", "leadscrew.data.table", "leadscrew.errors.InputError",
    "leadscrew.errors.UnknownNameError", "leadscrew.evaluations.grid_blocks",
    "leadscrew.exercises.Question", "leadscrew.exercises.Question().check",
    "leadscrew.exercises.Quiz", "leadscrew.exercises.parse_number",
    "leadscrew.formula.absolute", "leadscrew.formula.blank", "leadscrew.formula.both",
    "leadscrew.formula.cos", "leadscrew.formula.decimal_text", "leadscrew.formula.either",
    "leadscrew.formula.excel_number", "leadscrew.formula.excel_text", "leadscrew.formula.find",
    "leadscrew.formula.given", "leadscrew.formula.iferror", "leadscrew.formula.is_number",
    "leadscrew.formula.join", "leadscrew.formula.largest", "leadscrew.formula.left",
    "leadscrew.formula.length", "leadscrew.formula.lower", "leadscrew.formula.maximum",
    "leadscrew.formula.mid", "leadscrew.formula.minimum", "leadscrew.formula.number_of",
    "leadscrew.formula.peak_abs", "leadscrew.formula.range_abs", "leadscrew.formula.round_to",
    "leadscrew.formula.sin", "leadscrew.formula.smallest", "leadscrew.formula.sqrt",
    "leadscrew.formula.substitute", "leadscrew.formula.text_part", "leadscrew.formula.total",
    "leadscrew.formula.trim", "leadscrew.formula.where",
    "leadscrew.inputs.thread_mean_diameter", "leadscrew.life.equivalent_load_preloaded",
    "leadscrew.life.preloaded_load", "leadscrew.margins.margin", "leadscrew.motion.phases",
    "leadscrew.nuts.thread_bearing_area", "leadscrew.nuts.thread_depth",
    "leadscrew.quantities.CaseError", "leadscrew.review.case_inputs",
    "leadscrew.review.checks_from_report", "leadscrew.review.exact",
    "leadscrew.review.margin_text", "leadscrew.review.number",
    "leadscrew.review.quantities_from_report", "leadscrew.review.review_html",
    "leadscrew.review.sizing_review", "leadscrew.review.table_from_frame",
    "leadscrew.schema.Field().check", "leadscrew.schema.validate",
    "leadscrew.selection.SelectionResult().order",
    "leadscrew.selection.SelectionResult().rejected_by",
    "leadscrew.selection.SelectionResult().rejections",
    "leadscrew.selection.SelectionResult().summary",
    "leadscrew.selection.SelectionResult().to_frame", "leadscrew.selection.candidate_table",
    "leadscrew.selection.catalogue_candidates", "leadscrew.selection.check_name",
    "leadscrew.sizing.Design().size", "leadscrew.sizing.size_axis",
    "leadscrew.stiffness.minimum_shaft_stiffness", "leadscrew.stiffness.worst_nut_distance",
    "leadscrew.supports.convention_used", "leadscrew.threads.acme_thread",
    "leadscrew.threads.self_locking", "leadscrew.threads.trapezoidal_thread",
))


def test_every_public_function_refuses_each_bad_value_with_an_input_error(tmp_path,
                                                                           monkeypatch):
    """Every public callable of the package (every module but the widgets' and the
    workbook's, each function and value class in an ``__all__`` and the public methods of an
    instance of each class), called with valid arguments but one replaced by each value of
    HOSTILE: a result with no nan, inf or complex in it, or an InputError, or a TypeError
    naming the parameter. Anything else (KeyError, AttributeError, numpy's ValueError,
    ZeroDivisionError, OverflowError, RecursionError ...) fails."""
    monkeypatch.chdir(tmp_path)           # a path argument of 'x' writes here
    objects, valid = _examples()
    ARGS["leadscrew.case_writer.dump_case"] = dict(case=valid["case"],
                                                   path=tmp_path / "case.toml")
    examples = {}
    for obj in objects:
        examples.setdefault(type(obj), obj)
    outcomes, wrong, skipped = collections.Counter(), [], []
    walked = _callables_and_methods(valid, examples)
    # make check: every bad value in every slot; make test: a third of them, rotating with the
    # slot and the callable, so that each slot still meets bad values of every kind
    step = 1 if FULL else 3
    for i, (qual, f) in enumerate(walked):
        base = _baseline(qual, f, valid, examples)
        if isinstance(base, str):
            skipped.append(f"{qual}: {base}")
            continue
        star, kwargs = base
        slots = [(None, k) for k in range(len(star[:1]))] + [(p, None) for p in kwargs]
        sig = _signature(f)
        slots += [(p.name, None) for p in (sig.parameters.values() if sig else ())
                  if p.name not in kwargs and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)
                  and not (inspect.ismethod(f) and p.name == "self")]
        for ((param, k), bad), (s_idx, v_idx) in zip(
                itertools.product(slots, HOSTILE),
                itertools.product(range(len(slots)), range(len(HOSTILE)))):
            if (v_idx + s_idx + i) % step:
                continue
            args = list(star)
            kw = dict(kwargs)
            if param is None:
                args[k] = bad
                param = "*" + next((p.name for p in (sig.parameters.values() if sig else ())
                                    if p.kind == p.VAR_POSITIONAL), "args")
            else:
                kw[param] = bad
            name = param.lstrip("*")
            try:
                out = f(*args, **kw)
            except InputError as err:
                outcomes["InputError"] += 1
                assert str(err), qual
                if name not in str(err):
                    outcomes["InputError not naming the parameter"] += 1
                continue
            except TypeError as err:
                if name in str(err):
                    outcomes["TypeError naming the parameter"] += 1
                    continue
                outcomes["TypeError"] += 1
                wrong.append((qual, f"{_describe(qual, args, kw, param, bad)}: TypeError: {err}"))
                continue
            except Exception as err:         # noqa: BLE001 - what the test counts
                outcomes[type(err).__name__] += 1
                wrong.append((qual, f"{_describe(qual, args, kw, param, bad)}: "
                             f"{type(err).__name__}: {str(err)[:200]}"))
                continue
            if inspect.isclass(f):          # a value object holds what it was given
                outcomes["constructed"] += 1
            elif _finite(out):
                outcomes["finite result"] += 1
            else:
                outcomes["nan/inf/complex result"] += 1
                wrong.append((qual, f"{_describe(qual, args, kw, param, bad)} returned {out!r:.200}"))
    calls = sum(outcomes.values())
    print(f"\npublic API: {len(walked)} callables walked, {len(walked) - len(skipped)} called "
          f"with one bad value at a time, {calls} calls:", dict(outcomes))
    print("no baseline:", *skipped, sep="\n  ")
    if os.environ.get("LEADSCREW_FUZZ_LOG"):     # every broken call, one a line
        Path(os.environ["LEADSCREW_FUZZ_LOG"]).write_text("\n".join(w for _, w in wrong),
                                                          encoding="utf-8")
    known = [w for q, w in wrong if q in NOT_HELD_YET]
    wrong = [w for q, w in wrong if q not in NOT_HELD_YET]
    print(f"{len(known)} calls of the {len(NOT_HELD_YET)} callables of NOT_HELD_YET break it")
    assert len(walked) >= 250 and calls >= 15000 // step, (len(walked), calls)
    assert len(skipped) <= 56, skipped          # to be lowered as VALID grows
    assert outcomes["InputError"] > 5000 // step
    assert len(known) <= 1573, "fewer calls break the contract: lower the bound"
    assert not wrong, f"{len(wrong)} calls broke the contract:\n" + "\n".join(wrong[:40])


#: one bad value for a case-file field, as TOML text
CASE_HOSTILE = ('"-80 kg"', '"0 mm"', '"1e300 mm"', '"1e-300 mm"', '"nan mm"', '"inf N"',
                '"x"', '""', "-1", "0", "1e308", str(10**400), "true", "[]", "{}",
                '"5 furlong"', json.dumps("\x00\x01"), "2.5", "nan")
_FIELD = re.compile(r"^(\s*[A-Za-z_][A-Za-z0-9_]*\s*=\s*)(\"[^\"]*\"|[-+0-9.eE_]+|true|false)"
                    r"(\s*(#.*)?)$")


def _mutations():
    for path in sorted((ROOT / "data" / "cases").glob("*.toml")):
        lines = path.read_text(encoding="utf-8").splitlines()
        for k, line in enumerate(lines):
            m = _FIELD.match(line)
            if m:
                yield path.name, k, lines, m


def test_every_case_file_field_refuses_each_bad_value_with_a_named_error():
    """Each example case with one field replaced: loading and sizing it either works (finite
    checks) or raises an InputError whose message names the file."""
    outcomes, wrong = collections.Counter(), []
    # make check: every (field, value) pair; make test: every fourth, which still meets each
    # field and each value (19 values: the fourth pair moves on by three values a field)
    step = 1 if FULL else 4
    pairs = itertools.product(_mutations(), CASE_HOSTILE)
    for i, ((name, k, lines, m), bad) in enumerate(pairs):
        if i % step:
            continue
        text = "\n".join(lines[:k] + [m.group(1) + bad + m.group(3)] + lines[k + 1:])
        where = f"{name}:{k + 1} {m.group(1).strip()} {bad}"
        try:
            case = loads_case(text, source=name)
            for axis in case.axes.values():
                if axis.screw is not None:
                    rep = axis.report()
                    if not all(_finite(c.value) and _finite(c.margin) for c in rep.checks
                               if c.limit is not None):
                        raise AssertionError("non-finite check")
        except InputError as err:
            outcomes["InputError"] += 1
            if name not in str(err) and "axis" not in str(err):
                outcomes["message without the file"] += 1
            continue
        except Exception as err:             # noqa: BLE001 - what the test counts
            outcomes[type(err).__name__] += 1
            wrong.append(f"{where}: {type(err).__name__}: {err}")
            continue
        outcomes["accepted"] += 1
    print("\ncase files, one bad field value per file:", dict(outcomes))
    assert outcomes["InputError"] > 500 // step
    assert not wrong, "\n".join(wrong[:30])


# --- hypothesis over the sizing API: whatever passes the input checks sizes to finite numbers
from hypothesis import HealthCheck, event, example, given, settings, strategies as st  # noqa: E402,E501

from leadscrew.drive import Motor  # noqa: E402
from leadscrew.motion import Axis, MoveProfile  # noqa: E402
from leadscrew.sizing import Installation, Requirements, size_axis  # noqa: E402

_wide = st.floats(allow_nan=True, allow_infinity=True)                 # any float at all


def _value(lo, hi):
    """Mostly a plausible value in [lo, hi], one time in twenty any float at all."""
    return st.integers(0, 19).flatmap(
        lambda k: _wide if k == 0 else st.floats(min_value=lo, max_value=hi))


@settings(max_examples=examples(400), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(mass=_value(0.1, 500), stroke=_value(0.01, 1.0), speed=_value(0.001, 2.0),
       accel=_value(0.1, 50), dwell=_value(0.0, 5.0), length=_value(1.0, 3.0),
       span=_value(0.1, 1.0), buckling=_value(0.1, 1.0), lead=_value(0.001, 0.05),
       root=_value(0.005, 0.02), friction=_value(0.0, 0.3), rotor=_value(1e-6, 1e-3),
       life=_value(100, 1e5),
       orientation=st.sampled_from(["horizontal", "vertical-up", "vertical-down"] * 3
                                   + ["sideways"]),
       model=st.sampled_from(["physical", "catalogue"] * 4 + ["thk"]))
def test_whatever_passes_the_input_checks_sizes_to_finite_numbers(
        mass, stroke, speed, accel, dwell, length, span, buckling, lead, root, friction, rotor,
        life, orientation, model):
    """Random values across the whole float range, nan and inf included, for every main
    input of a sizing: either an InputError names the refused value, or every check of the
    report has a finite value and margin."""
    from leadscrew.cases import catalogue_screw
    from dataclasses import replace
    try:
        screw = replace(catalogue_screw("1-5 ACME", 1.0), length=length, lead=lead,
                        root_diameter=root, friction=friction)
        rep = size_axis(Axis(mass, orientation=orientation),
                        MoveProfile(stroke, speed, acceleration=accel, dwell=dwell), screw,
                        Installation(buckling, span), Motor(rotor, rated_torque=1.0),
                        Requirements(life_hours=life, torque_model=model))
    except InputError as err:
        assert str(err)
        event("refused")
        return
    event("sized")
    for c in rep.checks:
        assert _finite(c.value), c
        if c.limit is not None:
            assert _finite(c.limit) and _finite(c.margin), c
    for key, q in rep.quantities.items():
        assert _finite(q.value), (key, q)


# --- hypothesis over the case files: one field of an example case given a generated value,
# run through load_case and the command line's report, select and export (main(), in process)
import contextlib  # noqa: E402
import copy  # noqa: E402
import datetime  # noqa: E402
import io  # noqa: E402
import tempfile  # noqa: E402
import tomllib  # noqa: E402

from leadscrew.cli import main as cli  # noqa: E402
from leadscrew.cases import UNITS, load_case  # noqa: E402

EXAMPLES = {p.name: tomllib.loads(p.read_text(encoding="utf-8"))
            for p in sorted((ROOT / "data" / "cases").glob("*.toml"))}
_WORK = Path(tempfile.mkdtemp(prefix="leadscrew-fuzz-"))      # one folder for the session


def _paths(table, prefix=()):
    """Every key path of a TOML document: tables (a section to delete) and leaves."""
    for k, v in table.items():
        yield prefix + (k,)
        if isinstance(v, dict):
            yield from _paths(v, prefix + (k,))


FIELD_PATHS = [(name, path) for name, raw in EXAMPLES.items() for path in _paths(raw)]
DELETE = object()                    # the generated "value" that removes the field or section


def _toml(v):
    """TOML text of one value (nan, inf, dates, inline tables and lists included)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if v != v else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):               # JSON escapes the control characters as TOML does
        return json.dumps(v, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(v, (datetime.date, datetime.time)):
        return v.isoformat()
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))} = {_toml(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


def _dumps(doc):
    lines = []

    def table(prefix, t):
        plain = {k: v for k, v in t.items() if not isinstance(v, dict)}
        if prefix and (plain or not any(isinstance(v, dict) for v in t.values())):
            lines.append("[" + ".".join(json.dumps(p) for p in prefix) + "]")
        lines.extend(f"{json.dumps(k)} = {_toml(v)}" for k, v in plain.items())
        for k, v in t.items():
            if isinstance(v, dict):
                table(prefix + (k,), v)

    table((), doc)
    return "\n".join(lines) + "\n"


def _mutated(name, path, value):
    doc = copy.deepcopy(EXAMPLES[name])
    t = doc
    for p in path[:-1]:
        t = t[p]
    if value is DELETE:
        del t[path[-1]]
    else:
        t[path[-1]] = value
    return doc


_UNIT_TEXT = sorted({u for kind in UNITS.values() for u in kind})
_numbers = st.one_of(st.floats(), st.sampled_from([0.0, -0.0, -1.0, 5e-324, 1e-300, 1e-12,
                                                   1e12, 1e300, 1.7e308, -1e300]))
_integers = st.one_of(st.integers(-2**70, 2**70), st.just(10**400), st.just(-10**400))
_text = st.one_of(
    st.text(st.characters(blacklist_categories=("Cs",)), max_size=40),
    st.sampled_from(["", " ", "x", "\x00\x01\x1b[2J", "\u202e", "fixed-fixd", "0 ACME",
                     "nan", "inf", "1e400 mm", "80 kg kg", "metric", "yes"]),
    st.integers(1_000, 300_000).map(lambda n: "a" * n))
_unit = st.one_of(st.sampled_from(_UNIT_TEXT),
                  st.sampled_from(["", "furlong", "MM", "kg/m", "N*m*m", "m/s/s", "%", "°"]))


def _with_unit(number, unit):
    text = f"{number!r}" if isinstance(number, float) else str(number)
    return f"{text} {unit}".strip()


@st.composite
def _case_values(draw, original):
    """A generated value for a field whose example value is ``original``: most often the
    same unit with another number (the productive mutation), else any kind of value."""
    unit = None
    if isinstance(original, str):
        m = re.match(r"^\s*[-+0-9.eE]+\s*(.*)$", original)
        unit = m.group(1) if m else None
    choice = draw(st.integers(0, 9))
    if unit is not None and choice < 4:
        return _with_unit(draw(st.one_of(_numbers, _integers)), unit)
    if choice == 4:
        return _with_unit(draw(st.one_of(_numbers, _integers)), draw(_unit))
    if choice == 5:
        return draw(st.one_of(_numbers, _integers))
    if choice == 6:
        return draw(_text)
    if choice == 7:
        return draw(st.one_of(st.booleans(), st.dates(), st.lists(_numbers, max_size=3),
                              st.dictionaries(st.sampled_from(["a", "mass"]), _numbers,
                                              max_size=2), st.lists(_text, max_size=2)))
    if choice == 8:
        return DELETE
    return draw(st.one_of(_numbers, _integers, _text))


def _cli(*argv):
    """``python -m leadscrew ARGV`` in this process: (status, stdout, stderr). Any exception
    that escapes main() is what a user would see as a traceback: it propagates."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli([str(a) for a in argv])
    return status, out.getvalue(), err.getvalue()


def _all_finite(report):
    """Every quantity and every check's value, limit and margin of a report is finite."""
    bad = [k for k, q in report.quantities.items() if not _finite(q.value)]
    bad += [c.name for c in report.checks
            if not _finite(c.value) or (c.limit is not None and not
                                        (_finite(c.limit) and _finite(c.margin)))]
    return bad


def _json_numbers(x, where=()):
    """(path, value) of every number or 'inf'/'nan' text in the report part of JSON output
    (the inputs, which echo the case file's own text, are left out)."""
    if isinstance(x, dict):
        for k, v in x.items():
            if k != "inputs":
                yield from _json_numbers(v, where + (k,))
    elif isinstance(x, list):
        for k, v in enumerate(x):
            yield from _json_numbers(v, where + (k,))
    elif where and where[-1] in ("value", "limit", "margin"):
        yield where, x


def _one_line_naming(err, command, name, path):
    """The stderr of a refused input: one line, the command, the file, and the field (the
    mutated key, or for a rule between fields any section.field it names)."""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"leadscrew {command}: "), err
    assert name in err, f"the message does not name the file {name}: {err}"
    if path[-1] in err:
        return "InputError naming the field"
    assert re.search(r"\b[a-z_]+\.[a-z_]+\b", err), f"the message names no field: {err}"
    return "InputError naming a related field"


def _run_case(name, path, value, export=False):
    """One mutated case through load_case, report (JSON), select and (``export``) export:
    the outcome's class; an assertion fails on anything but a finite result or one
    InputError line naming the file and the field."""
    target = _WORK / name
    target.write_text(_dumps(_mutated(name, path, value)), encoding="utf-8")
    try:
        case = load_case(target)
    except InputError as err:
        assert name in str(err) and path[-1] in str(err) or \
            re.search(r"\b[a-z_]+\.[a-z_]+\b", str(err)), str(err)
        status, out, err_text = _cli("report", target, "--format", "json")
        assert status == 2 and not out, (status, out)
        return _one_line_naming(err_text, "report", name, path)
    for axis in case.axes:
        if case.axes[axis].screw is not None:
            try:                  # a rule between fields (the axis fits on the screw)
                report = case.report(axis)
            except InputError:
                continue          # the command line's message is checked below
            bad = _all_finite(report)
            assert not bad, f"non-finite {bad} in the report of axis {axis}"
    outcomes = []
    for command, argv in (("report", ("--format", "json")), ("select", ())):
        status, out, err_text = _cli(command, target, *argv)
        if status == 0:
            if command == "report":
                doc = json.loads(out)
                wrong = [(w, v) for w, v in _json_numbers(doc)
                         if v in ("inf", "-inf", "nan") or (isinstance(v, float) and
                                                             not _finite(v))]
                assert not wrong, wrong[:5]
            outcomes.append("ok")
        else:
            assert status == 2, (status, err_text)
            outcomes.append(_one_line_naming(err_text, command, name, path))
    if export:
        status, out, err_text = _cli("export", target, "-o", _WORK / "book.xlsx", "--force")
        assert status in (0, 2), (status, err_text)
        if status == 2:
            outcomes.append(_one_line_naming(err_text, "export", name, path))
        else:
            outcomes.append("ok")
    return "accepted" if all(o == "ok" for o in outcomes) else " / ".join(sorted(set(outcomes)))


def test_hypothesis_over_case_file_fields_through_the_command_line():
    """Hypothesis mutates one field (or deletes a field or a section) of an example case:
    wrong types, huge, tiny, negative and nan numbers, unknown units, long and control-
    character text. load_case, ``report``, ``select`` and, for about one case in eight,
    ``export`` each either work with finite numbers or print one InputError line naming the
    file and the field; the classes are counted."""
    counts = collections.Counter()

    @settings(max_examples=examples(200), deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(st.sampled_from(FIELD_PATHS).flatmap(
        lambda np_: st.tuples(st.just(np_), _case_values(_leaf(np_)))), st.integers(0, 7))
    # what it found, kept as examples (each failed before its fix)
    @example((("thk_transfer.toml", ("screw", "dn_limit")), 5e-324), 1)
    @example((("article_acme.toml", ("motor", "rated_torque")), "5e-324 oz*in"), 1)
    @example((("vertical_axis.toml", ("requirements", "delta_t")), "1.7e308 K"), 1)
    @example((("article_acme.toml", ("name",)), "\x1b"), 0)
    @example((("teaching.toml", ("screw",)), DELETE), 0)
    @example((("machine_xyz.toml", ("quantity",)), 10**400), 0)
    @example((("thk_transfer.toml", ("selection", "friction")), 1e300), 1)
    @example((("vertical_axis.toml", ("screw", "accuracy_grade")), "nan"), 1)
    # wrong passes (issue 18): each was accepted and loosened or removed a check
    @example((("vertical_axis.toml", ("motor", "rotor_inertia")), "0 kg*cm^2"), 1)
    @example((("thk_transfer.toml", ("installation", "speed_span")), "1 mm"), 1)
    @example((("thk_transfer.toml", ("screw", "ball_center_diameter")), "2 mm"), 1)
    @example((("thk_transfer.toml", ("screw", "back_efficiency")), 0.95), 1)
    @example((("thk_transfer.toml", ("screw", "inertia")), "1.476e-6 kg*cm^2"), 1)
    @example((("teaching.toml", ("motor", "microsteps")), 2.5), 1)
    def run(item, which):
        (name, path), value = item
        outcome = _run_case(name, path, value, export=which == 0)
        counts[outcome] += 1
        event(outcome)

    run()
    print("\nmutated case files (hypothesis):", dict(counts))
    assert sum(v for k, v in counts.items() if k.startswith("InputError")) > examples(200) // 2
    assert counts["accepted"] > examples(200) // 20


def _leaf(name_path):
    name, path = name_path
    t = EXAMPLES[name]
    for p in path:
        t = t[p]
    return t


# --- tampered workbooks: an exported case with one Inputs cell changed, read back by import
import zipfile  # noqa: E402
from xml.sax.saxutils import escape  # noqa: E402


def _exported_books():
    """Each example case exported once (no Candidates sheet): ``{case name: (path, zip parts,
    [(part, row, key, cell xml, sheet name)])}`` for every Inputs row with a key and a value cell."""
    from leadscrew.export import export_case
    books = {}
    for name in EXAMPLES:
        case = load_case(ROOT / "data" / "cases" / name)
        if any(ax.screw is None for ax in case.axes.values()):
            continue
        path = export_case(case, _WORK / f"{Path(name).stem}.xlsx", overwrite=True)
        with zipfile.ZipFile(path) as z:
            parts = {n: z.read(n) for n in z.namelist()}
        wb = parts["xl/workbook.xml"].decode()
        rels = parts["xl/_rels/workbook.xml.rels"].decode()
        targets = dict((i, t.lstrip("/")) for t, i in
                       re.findall(r'Target="([^"]+)" Id="([^"]+)"', rels))
        rows = []
        for sheet, rid in re.findall(r'<sheet name="([^"]*Inputs)"[^>]*r:id="([^"]+)"', wb):
            part = targets[rid]
            xml = parts[part].decode()
            for row, key in re.findall(r'<c r="G(\d+)"[^>]*><is><t>([a-z_]+\.[^<]+)</t>', xml):
                cell = re.search(rf'<c r="C{row}"[^>]*?(?:/>|>.*?</c>)', xml)
                if cell:
                    rows.append((part, int(row), key, cell.group(), sheet))
        books[name] = (case, parts, rows)
    return books


_BOOKS = {}
from hypothesis import Phase  # noqa: E402
_NO_SHRINK = (Phase.explicit, Phase.reuse, Phase.generate)

_cell_values = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from([0.0, -1.0, 2.5, 1e-300, 5e-324, 1e300, 1.7e308, -1e308]),
    st.integers(-2**70, 2**70), st.booleans(), st.none(),
    st.sampled_from(["", " ", "80", " 80 kg", "1e400", "nan", "inf", "-inf", "x", "TRUE",
                     "=1/0", "=A1*2", "#DIV/0!", "fixed-fixd", "a" * 100_000, "2026-01-15"]),
    st.text(st.characters(blacklist_categories=("Cs", "Cc")), max_size=30))


def _cell_xml(ref, style, value):
    if value is None:
        return f'<c r="{ref}"{style} />'
    if isinstance(value, bool):
        return f'<c r="{ref}"{style} t="b"><v>{int(value)}</v></c>'
    if isinstance(value, (int, float)):
        return f'<c r="{ref}"{style} t="n"><v>{value!r}</v></c>'
    if value.startswith("="):
        return f'<c r="{ref}"{style}><f>{escape(value[1:])}</f><v></v></c>'
    if value.startswith("#"):
        return f'<c r="{ref}"{style} t="e"><v>{escape(value)}</v></c>'
    return f'<c r="{ref}"{style} t="inlineStr"><is><t>{escape(value)}</t></is></c>'


def _tampered(name, k, value):
    """The exported workbook of ``name`` with the value cell of Inputs row ``k`` set to
    ``value`` (written into the sheet's XML, as a spreadsheet would store it)."""
    case, parts, rows = _BOOKS[name]
    part, row, key, cell, _ = rows[k]
    style = re.search(r'( s="\d+")', cell)
    new = _cell_xml(f"C{row}", style.group(1) if style else "", value)
    path = _WORK / f"tampered-{Path(name).stem}.xlsx"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for n, data in parts.items():
            z.writestr(n, data.decode().replace(cell, new, 1).encode() if n == part else data)
    return path, row, key


def _expected(case, key, value):
    """What a number typed in the cell of ``key`` stands for in SI, or None when the test
    cannot say (text, an external force per phase ...)."""
    from leadscrew.excel import INPUTS
    from leadscrew.units import unit_system
    group, field_ = key.split(".", 1)
    kind = {(g, f): kind for g, f, kind, *_ in INPUTS}.get((group, field_))
    if kind is None or field_.startswith("external ") or isinstance(value, bool) or \
            not isinstance(value, (int, float)):
        return None
    return unit_system(case.units).from_display(float(value), kind)


def _run_book(name, k, value):
    from leadscrew.export import read_inputs
    case = _BOOKS[name][0]
    book, row, key = _tampered(name, k, value)
    toml = _WORK / "imported.toml"
    status, out, err = _cli("import", book, "-o", toml, "--force")
    if status == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("leadscrew import: "), err
        assert book.name in err, f"the message does not name the workbook: {err}"
        assert f"C{row}" in err or key in err, f"the message does not name C{row}: {err}"
        return "InputError naming the cell"
    assert status == 0, (status, err)
    try:                                  # what import writes, loading reads back
        back = load_case(toml)
    except InputError as e:
        raise AssertionError(f"import wrote a case that loading refuses: {e}") from None
    for axis in back.axes:
        bad = _all_finite(back.report(axis))
        assert not bad, f"non-finite {bad} after importing {key} = {value!r}"
    want = _expected(case, key, value)
    if want is not None:                  # the number typed is the number imported
        group, field_ = key.split(".", 1)
        sheet = _BOOKS[name][2][k][4]
        designs = read_inputs(book)
        for title, design in designs.items():
            if len(designs) > 1 and sheet != f"{title} Inputs":
                continue                  # another axis' sheet
            got = getattr(getattr(design, group), field_, None)
            if field_ == "incline" or got is None:
                continue
            assert got == pytest.approx(want, rel=1e-12, abs=0), (key, value, got, want)
    return "accepted"


def test_hypothesis_over_tampered_workbooks_through_import():
    """Hypothesis sets one Inputs cell of an exported example case to a generated value
    (numbers of every size, TRUE, blanks, formulas, error values, text, long text) and the
    command line's ``import`` reads the workbook back: either one InputError line naming the
    workbook and the cell, or a case file that loads, sizes to finite numbers and holds the
    number typed."""
    if not _BOOKS:
        _BOOKS.update(_exported_books())
    counts = collections.Counter()
    items = [(name, k) for name, (_, _, rows) in _BOOKS.items() for k in range(len(rows))]
    assert len(items) > 100

    @settings(max_examples=examples(40), deadline=None, derandomize=True, database=None,
              phases=_NO_SHRINK,
              suppress_health_check=list(HealthCheck))
    @given(st.sampled_from(items), _cell_values)
    @example(("machine_xyz.toml", 137), None)    # a blank rotor inertia: a TypeError before
    # silent changes (issue 18): each was read as something else without a word
    @example(("vertical_axis.toml", 1), None)     # a blank orientation: horizontal
    @example(("vertical_axis.toml", 3), None)     # a blank friction: the default 0
    @example(("vertical_axis.toml", 0), "1_000")  # Python's float() reads it as 1000
    @example(("vertical_axis.toml", 20), "=A1*2")  # the formula's source as the designation
    @example(("teaching.toml", 65), 2.5)          # 2.5 microsteps
    # and what a spreadsheet reads exactly is still read: a number typed as text, a blank
    # optional cell ('no value'), a longer screw
    @example(("vertical_axis.toml", 0), " 30 ")
    @example(("vertical_axis.toml", 74), None)
    @example(("vertical_axis.toml", 27), 700)
    def run(item, value):
        outcome = _run_book(*item, value)
        counts[outcome] += 1
        event(outcome)

    run()
    print("\ntampered workbooks (hypothesis):", dict(counts))
    assert counts["InputError naming the cell"] > examples(40) // 4 \
        and counts["accepted"] > examples(40) // 8


def test_mutated_case_files_as_a_subprocess_print_one_line_and_no_traceback():
    """Two of the mutations above run as a user runs them (python -m leadscrew): a refused
    value (report) and an accepted one (export): no traceback on stderr."""
    import subprocess
    import sys
    bad = _WORK / "sub-bad.toml"
    bad.write_text(_dumps(_mutated("thk_transfer.toml", ("profile", "stroke"), "1e-300 mm")),
                   encoding="utf-8")
    ok = _WORK / "sub-ok.toml"
    ok.write_text(_dumps(_mutated("teaching.toml", ("notes",), "é" * 5000 + "\t\u202e")),
                  encoding="utf-8")
    for argv, status in ((["report", bad], 2), (["export", ok, "-o", _WORK / "sub.xlsx",
                                                 "--force"], 0)):
        r = subprocess.run([sys.executable, "-m", "leadscrew", *map(str, argv)],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == status, r.stderr
        assert "Traceback" not in r.stderr
        if status:
            assert r.stderr.count("\n") == 1 and "sub-bad.toml: profile.stroke" in r.stderr


# --- the ranking's fast paths (top rows by partitioning, best mountings by reductions) give
# the rows of the plain full sort, on random margins with many ties, NaN and infinities
def _reference_order(r, unique):
    """The ranking as a plain lexsort of every candidate (the code before to_frame(top=N))."""
    idx = np.arange(r.count)
    gm, passed = r.governing_margin, r.passed
    tier = np.where(passed, 0, np.where(r.below_minimum, 1, 2))
    names = np.array([s.designation for s in r.screws], dtype=str)
    name = np.unique(names, return_inverse=True)[1].reshape(-1)[r.screw_index]
    d = np.array([s.nominal_diameter for s in r.screws])[r.screw_index]
    key_pass = np.lexsort((idx, name, -gm, d))
    key_fail = np.lexsort((idx, name, -gm))
    full = np.concatenate([key_pass[passed[key_pass]], key_fail[~passed[key_fail]]])
    if not unique:
        return full
    key = np.lexsort((idx, -gm, tier, r.screw_index))
    s = r.screw_index[key]
    best = key[np.r_[True, s[1:] != s[:-1]]]
    keep = np.zeros(r.count, bool)
    keep[best] = True
    return full[keep[full]]


@settings(max_examples=examples(60), deadline=None, derandomize=True, database=None)
@given(n_screws=st.integers(1, 6), per=st.integers(1, 3000), seed=st.integers(0, 2**32 - 1),
       top=st.integers(0, 40), min_margin=st.sampled_from([None, 0.0, 0.1]),
       shuffled=st.booleans())
def test_the_top_rows_of_the_ranking_are_those_of_the_full_sort(n_screws, per, seed, top,
                                                                 min_margin, shuffled):
    from dataclasses import replace
    from leadscrew.selection import CHECKS, SelectionResult
    from leadscrew.cases import catalogue_screw
    rng = np.random.default_rng(seed)
    base = catalogue_screw("1-5 ACME", 1.0)
    screws = tuple(replace(base, designation=f"S{j % 3}", nominal_diameter=0.03 * (1 + j % 2))
                   for j in range(n_screws))
    n = n_screws * per
    si = np.repeat(np.arange(n_screws), per)
    if shuffled:
        si = rng.permutation(si)
    margins = rng.choice([-0.5, 0.0, 0.05, 0.2, np.nan, np.inf, -np.inf], size=(n, len(CHECKS)))
    margins[:, :3] = np.round(rng.normal(0.1, 0.3, size=(n, 3)), 1)    # many ties
    sup = np.array(["fixed-fixed"] * n)
    r = SelectionResult("t", screws, si, sup, sup, np.ones(n), np.ones(n), margins,
                        length_ok=rng.random(n) > 0.1, fits=rng.random(n) > 0.05,
                        min_margin=min_margin)
    for unique in (True, False):
        want = _reference_order(r, unique)
        assert np.array_equal(r.order(unique), want)
        assert np.array_equal(r.order(unique, top=top), want[:top])
        if top:                            # (an empty frame's dtypes may differ)
            head = r.to_frame(unique=unique, top=top)
            assert head.equals(r.to_frame(unique=unique).head(top))


@pytest.mark.parametrize("where, build", [
    ("axes['X\\x01'] (the axis name)", lambda c, a: ({"X\x01": a.design}, {})),
    ("meta['name']", lambda c, a: ({"X": a.design}, {"name": "line\x0bbreak"})),
    ("meta['notes']", lambda c, a: ({"X": a.design}, {"name": "n", "notes": "bell\x07"})),
    ("designation", lambda c, a: ({"X": a.design._replace(
        screw=__import__("dataclasses").replace(a.screw, designation="S\x1b[31m"))}, {})),
])
def test_control_characters_given_through_the_python_api_are_refused(tmp_path, where, build):
    """A text with a control character never reaches the worksheet (openpyxl would raise its
    own IllegalCharacterError): the export refuses it naming the argument, and writes
    nothing."""
    from leadscrew.cases import load_case
    from leadscrew.export import export_axes
    case = load_case(ROOT / "data" / "cases" / "thk_transfer.toml")
    axis = next(iter(case.axes.values()))
    with pytest.raises(InputError, match="control characters") as err:
        axes, meta = build(case, axis)
        export_axes(tmp_path / "x.xlsx", axes, meta)
    assert err.value.parameter == where
    assert list(tmp_path.iterdir()) == []


def test_an_axis_case_is_taken_and_a_wrong_object_named(tmp_path):
    """``export_axes`` takes a case's axis as it is (its design) and names a wrong object
    instead of raising TypeError."""
    from leadscrew.cases import load_case
    from leadscrew.export import export_axes
    axis = next(iter(load_case(ROOT / "data" / "cases" / "thk_transfer.toml").axes.values()))
    export_axes(tmp_path / "a.xlsx", {"X": axis})
    assert (tmp_path / "a.xlsx").stat().st_size > 0
    with pytest.raises(InputError, match=r"axes\['Y'\]: got 'int', must be a Design"):
        export_axes(tmp_path / "b.xlsx", {"Y": 7})


def test_a_workbook_that_unpacks_to_gigabytes_is_refused_unread(tmp_path):
    """A small file whose parts unpack to far more than any sizing workbook (a zip bomb) is
    refused before openpyxl parses it, naming the path and the sizes."""
    import zipfile
    from leadscrew.cases import load_case
    from leadscrew.export import MAX_WORKBOOK_BYTES, export_case, read_case
    from leadscrew.excel.readback import MAX_UNPACKED_BYTES
    book = tmp_path / "bomb.xlsx"
    export_case(load_case(ROOT / "data" / "cases" / "thk_transfer.toml"), book)
    with zipfile.ZipFile(book, "a", zipfile.ZIP_DEFLATED) as z:
        z.writestr("xl/padding.xml", b" " * (MAX_UNPACKED_BYTES + 1))
    assert book.stat().st_size < MAX_WORKBOOK_BYTES
    with pytest.raises(InputError, match=r"path: .*bomb\.xlsx.*unpacks to [\d,]+ bytes"):
        read_case(book)
