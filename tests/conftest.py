"""Shared test set-up: throw-away config folders and system programs.

Tests that need a system program ask for it with ``needs_program("soffice")``: where it is
missing, pytest skips the test and names the command that installs it; under CI (``CI=true``)
a missing program fails the test instead, since ``.ci/run`` installs it.
"""

import ast
import functools
import os
import shutil
import tempfile
from pathlib import Path

import pytest

_TMP = os.environ.get("LEADSCREW_TMP") or tempfile.mkdtemp(prefix="leadscrew-test-")
for var, sub in [("JUPYTER_CONFIG_DIR", "jupyter"), ("JUPYTER_DATA_DIR", "jupyter-data"),
                 ("JUPYTER_RUNTIME_DIR", "jupyter-runtime"), ("IPYTHONDIR", "ipython"),
                 ("MPLCONFIGDIR", "mpl")]:
    os.environ.setdefault(var, os.path.join(_TMP, sub))
os.environ.setdefault("MPLBACKEND", "Agg")

#: ``make check`` (and CI) sets LEADSCREW_CHECK=1: the property tests run their full example
#: counts there, and an eighth of them (at least 20) in the everyday ``make test``
FULL = os.environ.get("LEADSCREW_CHECK", "") == "1"


def examples(n):
    """Hypothesis example count for a property test written for ``n`` examples."""
    return n if FULL else max(20, n // 8)

def _programs():
    """{program: Debian package} from the PROGRAMS table of .ci/run, the one list CI installs."""
    text = (Path(__file__).resolve().parents[1] / ".ci" / "run").read_text()
    table = text.split('PROGRAMS="', 1)[1].split('"', 1)[0]
    return dict(line.split() for line in table.splitlines() if line.strip())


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
        raise LookupError(f"{name} is not in .ci/run's PROGRAMS: add it with its Debian package, "
                          "so that CI installs it")
    path = shutil.which(name)
    if path:
        return path
    message = (f"{name} is not installed; install it with: "
               f"apt-get install -y --no-install-recommends {PROGRAMS[name]}")
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(message + " (CI must install it: see .ci/run)")
    pytest.skip(message)


def load_script(path):
    """The repository's script at ``path`` (e.g. "tools/screenshot.py") as a module."""
    import importlib.util
    file = Path(__file__).resolve().parents[1] / path
    spec = importlib.util.spec_from_file_location(file.stem, file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium for the whole test run (Playwright drives Debian's chromium:
    no `playwright install`); each test opens its own pages in it."""
    chromium = needs_program("chromium")
    playwright = pytest.importorskip("playwright.sync_api")
    args = load_script("tools/screenshot.py").ARGS
    with playwright.sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium, args=args)
        yield b
        b.close()


@pytest.fixture
def tmp_out(tmp_path):
    return tmp_path


#: test files that drive the product around the engine (widgets, browser, server, workbook
#: files, command line, fuzzing through them); every other test but an external one, and the
#: library's doctests, test the engine itself and carry the ``engine`` mark, unless what they
#: import reaches a widget or plotting module (:func:`reaches_widgets`): ``pytest -m engine``
#: runs them alone in seconds, and imports no widget
_AROUND_THE_ENGINE = {"test_views.py", "test_browser.py", "test_serving.py", "test_export.py",
                      "test_cli.py", "test_fuzz.py", "test_review.py", "test_recalc.py",
                      # imports every module of the package, views too, with pkgutil
                      "test_docstrings.py"}

#: top-level modules of the user interface: a test that imports them is not an engine test
WIDGET_MODULES = {"ipywidgets", "matplotlib", "IPython", "ipykernel"}

_LIB = Path(__file__).resolve().parents[1] / "lib"


def _module_file(name):
    """The source file of module ``name`` of the leadscrew package, or None."""
    base = _LIB.joinpath(*name.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imports(path):
    """Dotted names of every module the file imports (imports inside functions included,
    relative ones resolved; ``from pkg import name`` counts ``pkg.name`` where that is a
    module of the package)."""
    try:
        rel = path.resolve().relative_to(_LIB)
        parts = list(rel.with_suffix("").parts)
        package = parts if parts[-1] == "__init__" else parts[:-1]
        package = [p for p in package if p != "__init__"]
    except ValueError:
        package = []
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            module = ".".join(base + ([node.module] if node.module else []))
            out.add(module)
            out.update(f"{module}.{a.name}" for a in node.names
                       if _module_file(f"{module}.{a.name}"))
    return out


@functools.lru_cache(maxsize=None)
def reaches_widgets(path):
    """Whether the file at ``path``, or a leadscrew module it imports (followed through the
    package), imports a module of :data:`WIDGET_MODULES`."""
    seen, todo = set(), [Path(path)]
    while todo:
        file = todo.pop()
        if file in seen:
            continue
        seen.add(file)
        for name in _imports(file):
            if name.split(".")[0] in WIDGET_MODULES:
                return True
            parts = name.split(".")
            for i in range(1, len(parts) + 1):          # a package's __init__ runs too
                found = _module_file(".".join(parts[:i]))
                if found and parts[0] == "leadscrew":
                    todo.append(found)
    return False


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = item.path
        if path.suffix == ".ipynb" or path.name in _AROUND_THE_ENGINE \
                or "views" in path.parts or "excel" in path.parts \
                or item.get_closest_marker("external") or reaches_widgets(path):
            continue
        item.add_marker(pytest.mark.engine)
