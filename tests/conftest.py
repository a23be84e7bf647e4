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

INSTALL = {
    "soffice": "apt-get install -y --no-install-recommends libreoffice-calc-nogui",
    "chromium": "apt-get install -y chromium",
    "ssconvert": "apt-get install -y --no-install-recommends gnumeric",
}


def needs_program(name):
    """Path of system program ``name``; skip (or fail under CI) when it is not installed."""
    path = shutil.which(name)
    if path:
        return path
    message = f"{name} is not installed; install it with: {INSTALL.get(name, name)}"
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(message + " (CI must install it: see .ci/run)")
    pytest.skip(message)


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


#: test files that drive the product around the engine (widgets, browser, server, workbook
#: files, command line, fuzzing through them); every other test but a slow one, and the
#: library's doctests, test the engine itself and carry the ``engine`` mark:
#: ``pytest -m engine`` runs them alone in about 20 s
_AROUND_THE_ENGINE = {"test_views.py", "test_browser.py", "test_serving.py", "test_export.py",
                      "test_cli.py", "test_fuzz.py", "test_review.py"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = item.path
        if path.suffix == ".ipynb" or path.name in _AROUND_THE_ENGINE \
                or "views" in path.parts or "excel" in path.parts \
                or item.get_closest_marker("slow"):
            continue
        item.add_marker(pytest.mark.engine)
