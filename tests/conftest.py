"""Shared test set-up: throw-away config folders and system programs.

Tests that need a system program ask for it with ``needs_program("soffice")``: where it is
missing, pytest skips the test and names the command that installs it; under CI (``CI=true``)
a missing program fails the test instead, since ``.ci/run`` installs it.
"""

import os
import shutil
import tempfile

import pytest

_TMP = os.environ.get("LEADSCREW_TMP") or tempfile.mkdtemp(prefix="leadscrew-test-")
for var, sub in [("JUPYTER_CONFIG_DIR", "jupyter"), ("JUPYTER_DATA_DIR", "jupyter-data"),
                 ("JUPYTER_RUNTIME_DIR", "jupyter-runtime"), ("IPYTHONDIR", "ipython"),
                 ("MPLCONFIGDIR", "mpl")]:
    os.environ.setdefault(var, os.path.join(_TMP, sub))
os.environ.setdefault("MPLBACKEND", "Agg")

def _programs():
    """{program: Debian package} from .ci/programs, the one list .ci/run installs."""
    table = {}
    with open(os.path.join(os.path.dirname(__file__), "..", ".ci", "programs")) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if words:
                program, package = words
                table[program] = package
    return table


#: the system programs the tests may call, each with the Debian package that installs it
PROGRAMS = _programs()


#: the test running now (set by the autouse fixture below), so that needs_program can tell
#: whether the test that asks for a program carries the ``external`` mark
_CURRENT = {}


@pytest.fixture(autouse=True)
def _current_test(request):
    _CURRENT["node"] = request.node
    yield
    _CURRENT.pop("node", None)


def needs_program(name):
    """Path of system program ``name``; skip (or fail under CI) when it is not installed."""
    node = _CURRENT.get("node")
    if node is not None and node.get_closest_marker("external") is None:
        pytest.fail(f"{node.nodeid} runs {name} but has no @pytest.mark.external: make test "
                    "must run no system program")
    if name not in PROGRAMS:     # even where it is installed: CI would not have it
        raise LookupError(f"{name} is not in .ci/programs: add it with its Debian package, "
                          "so that CI installs it")
    path = shutil.which(name)
    if path:
        return path
    message = (f"{name} is not installed; install it with: "
               f"apt-get install -y --no-install-recommends {PROGRAMS[name]}")
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(message + " (CI must install it: see .ci/run)")
    pytest.skip(message)


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


#: test files that drive the product around the engine (widgets, browser, server, workbook
#: files, command line, fuzzing through them); every other test but an external one, and the
#: library's doctests, test the engine itself and carry the ``engine`` mark:
#: ``pytest -m engine`` runs them alone in about 20 s
_AROUND_THE_ENGINE = {"test_views.py", "test_browser.py", "test_serving.py", "test_export.py",
                      "test_cli.py", "test_fuzz.py", "test_review.py", "test_recalc.py"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = item.path
        if path.suffix == ".ipynb" or path.name in _AROUND_THE_ENGINE \
                or "views" in path.parts or "excel" in path.parts \
                or item.get_closest_marker("external"):
            continue
        item.add_marker(pytest.mark.engine)
