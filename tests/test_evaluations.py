"""The declaration's evaluations in numbers (leadscrew.evaluations): one design in floats
(DesignEvaluation) and every candidate of a screen in numpy arrays (Candidates), with the
compact candidate values (CandidateValues) and the blocks a large screen is cut in
(grid_blocks); and the one interface (Evaluation) that these two and the workbook's cells
(leadscrew.excel.cells.Cells) implement, against what declare() calls."""

import ast
import inspect
from dataclasses import replace

import numpy as np
import pytest

from leadscrew import model
from leadscrew.cases import example_cases, load_case
from leadscrew.excel.cells import Cells
from leadscrew.evaluations import (Candidates, CandidateValues, DesignEvaluation, Evaluation,
                                   grid_blocks)
from leadscrew.margins import margin
from leadscrew.model import CHECK_DECLARATIONS, declare
from leadscrew.motion import phases
from leadscrew.sizing import declared_check

KEYS = tuple(key for key, _, _ in CHECK_DECLARATIONS)


def axis_case(stem):
    return load_case(next(p for p in example_cases() if p.stem == stem)).axis()


def evaluated(ax, cls, *args):
    design = ax.design
    ev = cls(design, phases(design.axis, design.profile, design.screw.lead), *args)
    declare(ev)
    return ev


@pytest.mark.parametrize("stem", ["thk_transfer", "vertical_axis", "article_acme"])
def test_a_report_evaluation_orders_its_checks_as_declared(stem):
    """DesignEvaluation keeps the checks in the order of CHECK_DECLARATIONS, whatever order
    declare() evaluates them in, each a Check whose margin is margins.margin of its value and
    limit."""
    ev = evaluated(axis_case(stem), DesignEvaluation, declared_check)
    ordered = [c.key for c in ev.ordered_checks]
    assert ordered == sorted(ordered, key=KEYS.index)
    for c in ev.ordered_checks:
        if c.limit is not None:
            assert c.margin == margin(c.value, c.limit, c.sense)
    assert ev.drive_result is not None                  # every example axis has a motor


@pytest.mark.parametrize("stem", ["thk_transfer", "vertical_axis", "article_acme", "teaching"])
def test_one_candidate_of_the_design_itself_has_the_reports_margins_and_quantities(stem):
    """The array evaluation of a grid of one (the axis's own screw and mounting) gives the
    float evaluation's numbers: two evaluations of one declaration."""
    ax = axis_case(stem)
    inst = ax.installation
    report = evaluated(ax, DesignEvaluation, declared_check)
    grid = evaluated(ax, Candidates, [ax.screw], [(inst.buckling_supports, inst.speed_supports)],
                     [(inst.buckling_length, inst.speed_span)], KEYS)
    assert grid.shape == (1, 1) and grid.n == 1
    table = grid.margins()
    for c in report.ordered_checks:
        if c.limit is None:
            continue
        assert table[0, KEYS.index(c.key)] == pytest.approx(c.margin, rel=1e-12, abs=1e-12)
    for key, (value, _, _) in report.quantities.items():
        if isinstance(value, float) and key in grid.values:
            assert float(np.ravel(grid.values[key])[0]) == pytest.approx(value, rel=1e-12), key


def test_candidates_vary_by_screw_in_rows_and_by_mounting_in_columns():
    """Two screws × (one support pair × two spans): candidate (i·P + j)·S + k. The buckling
    load of a screw depends on its root and its span: it falls as 1/L² along a row."""
    ax = axis_case("thk_transfer")
    inst = ax.installation
    other = replace(ax.screw, root_diameter=0.8 * ax.screw.root_diameter)
    grid = evaluated(ax, Candidates, [ax.screw, other],
                     [(inst.buckling_supports, inst.speed_supports)],
                     [(0.5, 0.6), (1.0, 1.1)], KEYS)
    assert grid.shape == (2, 2) and grid.n == 4
    P = np.asarray(grid.values["buckling_load"]).reshape(2, 2)
    assert P[0, 0] / P[0, 1] == pytest.approx((1.0 / 0.5) ** 2, rel=1e-12)   # Euler: 1/L²
    assert P[0, 0] / P[1, 0] == pytest.approx(1 / 0.8 ** 4, rel=1e-12)       # d_r⁴
    assert grid.margins().shape == (4, len(KEYS))


def test_a_check_of_no_candidate_is_nan_and_a_check_not_asked_for_is_left_out():
    ax = axis_case("thk_transfer")                       # a ball screw: no nut pressure
    inst = ax.installation
    grid = evaluated(ax, Candidates, [ax.screw], [(inst.buckling_supports, inst.speed_supports)],
                     [(inst.buckling_length, inst.speed_span)], ("buckling", "nut_pressure"))
    table = grid.margins()
    assert table.shape == (1, 2) and np.isfinite(table[0, 0]) and np.isnan(table[0, 1])
    assert set(grid.checked) == {"buckling"}


def test_candidate_values_are_kept_compact_and_given_out_per_candidate():
    """A float is every candidate's; (screws, 1) a screw's; (1, mountings) a mounting's."""
    v = CandidateValues((2, 3))
    dict.__setitem__(v, "same", 5.0)
    dict.__setitem__(v, "screw", np.array([[1.0], [2.0]]))
    dict.__setitem__(v, "mounting", np.array([[10.0, 20.0, 30.0]]))
    assert v.at("screw", [0, 2, 3, 5]).tolist() == [1.0, 1.0, 2.0, 2.0]
    assert v.at("mounting", [0, 4]).tolist() == [10.0, 20.0]
    assert v.at("same", [1, 2]).tolist() == [5.0, 5.0]
    table = v.table(["screw", "mounting", "missing"])
    assert table.shape == (6, 3)
    assert table[:, 0].tolist() == [1, 1, 1, 2, 2, 2]
    assert table[:, 1].tolist() == [10, 20, 30, 10, 20, 30]
    assert np.isnan(table[:, 2]).all()
    assert v["screw"].tolist() == [1, 1, 1, 2, 2, 2] and v["same"] == 5.0
    assert v.get("absent", "none") == "none"


def test_blocks_put_back_together_are_the_grid():
    """Each block's values taken into the grid's: a screw's value lands in its row, a
    mounting's in its column; a quantity some block lacks is NaN there (finish)."""
    shape = (3, 2)
    blocks = grid_blocks(*shape, chunk=2)              # one screw (row) per block
    assert blocks == [(slice(i, i + 1), slice(0, 2)) for i in range(3)]
    whole = CandidateValues(shape)
    for k, (rows, cols) in enumerate(blocks):
        part = CandidateValues((1, 2))
        dict.__setitem__(part, "per_screw", np.array([[float(rows.start)]]))
        dict.__setitem__(part, "per_mounting", np.array([[7.0, 8.0]]))
        if k != 1:
            dict.__setitem__(part, "sometimes", np.array([[1.0, 1.0]]))
        whole.take(k, (rows, cols), part)
    whole.finish(blocks)
    assert whole["per_screw"].tolist() == [0, 0, 1, 1, 2, 2]
    assert whole["per_mounting"].tolist() == [7, 8, 7, 8, 7, 8]
    assert np.isnan(whole["sometimes"]).tolist() == [False, False, True, True, False, False]


# moved from tests/test_selection.py: grid_blocks is this module's
def test_the_grid_blocks_cover_every_candidate_once():
    for n_screws, n_mountings, chunk in ((5, 7, None), (5, 7, 35), (5, 7, 14), (5, 7, 15),
                                         (5, 7, 3), (5, 7, 1), (1, 10, 4), (3, 1, 2)):
        seen = np.zeros((n_screws, n_mountings), int)
        blocks = grid_blocks(n_screws, n_mountings, chunk)
        for rows, cols in blocks:
            assert chunk is None or seen[rows, cols].size <= chunk
            seen[rows, cols] += 1
        assert (seen == 1).all(), (n_screws, n_mountings, chunk)
        assert len(blocks) == 1 or chunk is not None


#: the three evaluations of the declaration
EVALUATIONS = (DesignEvaluation, Candidates, Cells)
#: the methods of Evaluation that are not abstract, each an answer its docstring gives: the
#: ones each evaluation takes from the base as they are
DEFAULTS = {DesignEvaluation: {"sheet", "section", "step", "given"},
            Candidates: {"sheet", "section", "step", "given", "note", "drive"},
            Cells: {"given", "note", "drive"}}


def called_on_the_evaluation(source):
    """``{name: first line}`` of every attribute the functions of ``source`` take of their
    evaluation ``ev`` (``ev.value(...)``, ``v = ev.value``), and the names of the functions
    that take an ``ev``."""
    tree = ast.parse(source)
    names, takers = {}, set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef) and any(a.arg == "ev" for a in node.args.args):
            takers.add(node.name)
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                and node.value.id == "ev":
            names.setdefault(node.attr, node.lineno)
    return names, takers


def interface():
    """The public methods of Evaluation by name."""
    return {name: fn for name, fn in vars(Evaluation).items()
            if not name.startswith("_") and callable(fn)}


def test_the_scan_finds_what_a_function_takes_of_its_evaluation():
    names, takers = called_on_the_evaluation(
        "def f(ev):\n    v = ev.value\n    with ev.only(v('a.b')):\n        ev.quantity()\n"
        "def g(x):\n    return x.value\n")
    assert names == {"value": 2, "only": 3, "quantity": 4} and takers == {"f"}


def test_every_name_declare_calls_on_its_evaluation_is_on_the_interface():
    """What leadscrew.model's functions take of ``ev`` is declared on Evaluation, and
    everything Evaluation declares is used: the interface is the declaration's."""
    names, takers = called_on_the_evaluation(inspect.getsource(model))
    assert "declare" in takers and len(names) >= 20
    missing = sorted(set(names) - set(interface()))
    assert not missing, "declare() calls names that Evaluation does not declare: " + ", ".join(
        f"ev.{n} (model.py line {names[n]})" for n in missing)
    unused = sorted(set(interface()) - set(names))
    assert not unused, "Evaluation declares what declare() never calls: " + ", ".join(unused)


def test_declare_calls_every_section_and_each_names_its_sources():
    """declare() is split by section: every other function of leadscrew.model that takes an
    evaluation is one, called from declare() itself, with a docstring naming its sources."""
    _, takers = called_on_the_evaluation(inspect.getsource(model))
    sections = takers - {"declare"}
    called = [node.func.id for node in ast.walk(ast.parse(inspect.getsource(model.declare)))
              if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)]
    assert len(sections) >= 10 and sections <= set(called), sorted(sections - set(called))
    for name in sorted(sections):
        assert "Sources:" in (getattr(model, name).__doc__ or ""), name


def test_every_method_of_the_interface_says_what_each_evaluation_gives():
    for name, fn in interface().items():
        doc = inspect.getdoc(fn) or ""
        for word in ("report", "candidates", "workbook"):
            assert word in doc, f"Evaluation.{name}'s docstring does not say what the {word} " \
                                f"gives"


@pytest.mark.parametrize("cls", EVALUATIONS, ids=lambda c: c.__name__)
def test_each_evaluation_implements_the_interface(cls):
    """Each of the three is an Evaluation with no abstract method left, and takes from the
    base only the defaults of DEFAULTS (the answers the base's docstrings give for it)."""
    assert issubclass(cls, Evaluation)
    assert not cls.__abstractmethods__, f"{cls.__name__} does not implement " + \
        ", ".join(sorted(cls.__abstractmethods__))
    inherited = {name for name, fn in interface().items()
                 if getattr(cls, name) is fn and name not in Evaluation.__abstractmethods__}
    assert inherited == DEFAULTS[cls]


def test_an_evaluation_without_a_method_says_which():
    class Partial(DesignEvaluation):
        def value(self, name):
            return super(DesignEvaluation, self).value(name)

    ev = Partial(None, None, None)
    with pytest.raises(NotImplementedError, match=r"Partial does not implement "
                                                  r"Evaluation\.value\(\)"):
        ev.value("screw.lead")
