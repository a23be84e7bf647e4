"""What the tests cover, stated as tests: every module of leadscrew has a test file of its own,
and every check the sizing declares is evaluated by an example case (issue 17, item 5).

The test-file convention: module ``leadscrew.X`` (lib/leadscrew/X.py) is tested in
``tests/test_X.py``; a module of a subpackage, ``leadscrew.excel.X`` or ``leadscrew.views.X``,
in ``tests/test_excel_X.py`` or ``tests/test_views_X.py``; a package's ``__init__`` in
``tests/test_<package>.py`` (``leadscrew`` itself: ``tests/test_package.py``). Tests that span
many modules (the examples, the workbook end to end, the notebooks' views together) stay in
their own files; this only asks that each module also has the file that says what of it is
tested. A new module without one fails :func:`test_every_module_has_a_test_file_of_its_own`.
"""

import ast
import inspect
import math
from pathlib import Path

import pytest

import leadscrew
from leadscrew import model
from leadscrew.cases import example_cases, load_case
from leadscrew.model import CHECK_DECLARATIONS

PACKAGE = Path(leadscrew.__file__).parent
TESTS = Path(__file__).parent

#: modules with no test file of their own, on purpose: each says where it is tested
EXEMPT = {
    # a re-export of leadscrew.excel's modules' public names (tests/test_export.py, and each
    # module's tests/test_excel_*.py)
    "leadscrew.excel",
    # the command line, `python -m leadscrew` (tests/test_cli.py runs it)
    "leadscrew.__main__",
}

#: modules waiting for a test file of their own: none now; a name here must be a module
#: without one (test_every_exemption_is_a_module_without_a_test_file), so the list can only
#: shrink
WITHOUT_TESTS_YET = set()


def module_name(path):
    """The dotted name of the module in ``path`` (under lib/leadscrew)."""
    parts = ("leadscrew",) + path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def expected_test_file(name):
    """The test file that module ``name`` must have, by the convention above."""
    parts = name.split(".")[1:]
    if not parts:
        return "test_package.py"
    return "test_" + "_".join(parts) + ".py"


def package_modules():
    return sorted(module_name(p) for p in PACKAGE.rglob("*.py"))


def test_the_convention_names_a_file_for_each_kind_of_module():
    assert expected_test_file("leadscrew") == "test_package.py"
    assert expected_test_file("leadscrew.life") == "test_life.py"
    assert expected_test_file("leadscrew.excel.book") == "test_excel_book.py"
    assert expected_test_file("leadscrew.views.plots") == "test_views_plots.py"
    assert expected_test_file("leadscrew.views") == "test_views.py"
    names = package_modules()
    assert {"leadscrew", "leadscrew.views", "leadscrew.excel.book",
            "leadscrew.views.sizing"} <= set(names) and len(names) >= 60


def test_every_module_has_a_test_file_of_its_own():
    """A module (and a subpackage's module) of leadscrew without tests/test_<module>.py fails
    here, so the next new module is not forgotten; exemptions are listed in EXEMPT."""
    missing = [f"{name}: tests/{expected_test_file(name)}" for name in package_modules()
               if name not in EXEMPT | WITHOUT_TESTS_YET
               and not (TESTS / expected_test_file(name)).is_file()]
    assert missing == []


def test_every_exemption_is_a_module_without_a_test_file():
    """EXEMPT stays true: each name is a module of the package, and none has gained a file."""
    names = set(package_modules())
    assert EXEMPT | WITHOUT_TESTS_YET <= names and not EXEMPT & WITHOUT_TESTS_YET
    assert [n for n in EXEMPT | WITHOUT_TESTS_YET
            if (TESTS / expected_test_file(n)).is_file()] == []


# --- every declared check is evaluated by an example case -------------------------------------

#: checks no example case evaluates (with a value and a limit), each with why: a check listed
#: here fails nothing today; one that an example case comes to evaluate fails
#: test_the_known_uncovered_checks_are_still_uncovered, so the list only shrinks. Empty: every
#: declared check is evaluated by some example case.
KNOWN_UNCOVERED = set()

#: checks declared with no limit (information, never pass or fail): an example case must
#: evaluate them with a value; the AST test below proves each is declared with ``None``
NO_LIMIT = {
    "holding",      # the brake torque to hold the load: a number for choosing a brake
}


def declared_check_calls():
    """``{key: [limit argument (ast node)]}`` of every ``check(...)`` or ``ev.check(...)``
    call in :mod:`leadscrew.model` (:func:`~leadscrew.model.declare` and the section functions
    it calls), read from its source: a call with the key as a literal, and a call with a loop
    variable, with the keys of the tuples the loop runs over."""
    tree = ast.parse(inspect.getsource(model))
    calls = {}

    def is_check(node):
        if not isinstance(node, ast.Call):
            return False
        f = node.func
        return (isinstance(f, ast.Name) and f.id == "check") or (
            isinstance(f, ast.Attribute) and f.attr == "check"
            and isinstance(f.value, ast.Name) and f.value.id == "ev")

    for node in ast.walk(tree):
        if is_check(node) and isinstance(node.args[0], ast.Constant):
            calls.setdefault(node.args[0].value, []).append(node.args[2])
        elif isinstance(node, ast.For) and isinstance(node.target, ast.Tuple):
            names = [t.id for t in node.target.elts]
            for call in (n for n in ast.walk(node) if is_check(n)):
                if isinstance(call.args[0], ast.Name) and call.args[0].id in names:
                    at = names.index(call.args[0].id)
                    for row in node.iter.elts:
                        calls.setdefault(row.elts[at].value, []).append(call.args[2])
    return calls


@pytest.fixture(scope="module")
def evaluated():
    """``{check key: [(case file, axis, value, limit)]}`` over every example case's axes."""
    found = {}
    for path in example_cases():
        case = load_case(path)
        for axis_name, report in case.reports().items():
            for c in report.checks:
                found.setdefault(c.key, []).append((path.name, axis_name, c.value, c.limit))
    return found


def test_the_declaration_and_the_checks_of_declare_are_the_same_set():
    """Every check declare() evaluates is declared in CHECK_DECLARATIONS, and every declared
    check is evaluated somewhere in declare(): the list the test below walks is complete."""
    keys = [key for key, _, _ in CHECK_DECLARATIONS]
    assert len(keys) == len(set(keys))
    assert set(declared_check_calls()) == set(keys)


def test_the_checks_without_a_limit_are_declared_with_none():
    """NO_LIMIT is not an excuse: those checks are declared with the limit None, and only
    those."""
    calls = declared_check_calls()
    no_limit = {key for key, limits in calls.items()
                if all(isinstance(a, ast.Constant) and a.value is None for a in limits)}
    assert no_limit == NO_LIMIT


def test_the_example_cases_are_found():
    names = {p.name for p in example_cases()}
    assert {"article_acme.toml", "machine_xyz.toml", "thk_transfer.toml",
            "vertical_axis.toml", "teaching.toml"} <= names


@pytest.mark.parametrize("key", [key for key, _, _ in CHECK_DECLARATIONS])
def test_every_declared_check_is_evaluated_by_an_example_case(key, evaluated):
    """Each check of CHECK_DECLARATIONS is evaluated, a finite value against a finite limit
    (a value only for the NO_LIMIT checks), in the report of some example case's axis."""
    if key in KNOWN_UNCOVERED:
        pytest.skip(f"{key}: known to be evaluated by no example case (KNOWN_UNCOVERED)")
    real = [(case, axis) for case, axis, value, limit in evaluated.get(key, [])
            if math.isfinite(value)
            and (key in NO_LIMIT and limit is None
                 or key not in NO_LIMIT and limit is not None and math.isfinite(limit))]
    assert real, f"no example case evaluates the check {key!r}"


def test_the_known_uncovered_checks_are_still_uncovered(evaluated):
    """KNOWN_UNCOVERED only shrinks: a listed check that an example case evaluates fails."""
    assert KNOWN_UNCOVERED <= {key for key, _, _ in CHECK_DECLARATIONS}
    assert [key for key in KNOWN_UNCOVERED if key in evaluated] == []
