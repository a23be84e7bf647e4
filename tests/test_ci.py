"""CI installs every system program a test calls.

A test asks for a program with ``needs_program("name")`` or runs it with ``subprocess`` by a
literal name; each such name must be in the PROGRAMS table of ``.ci/run`` (which it installs), so that a
program installed by hand on one machine cannot hide a missing install step in CI.
"""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import PROGRAMS

TESTS = Path(__file__).parent
ROOT = TESTS.parent

#: programs that every machine the tests run on has (the venv's own, or the OS's)
ALWAYS_THERE = {"python", "python3", "sh", "bash", "make", "git", "env", "true", "kill"}

_RUNNERS = {"run", "Popen", "check_output", "check_call", "call"}


def programs_called(source):
    """Names of the programs a test module's source asks for or runs by a literal name."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call) or not node.args:
            continue
        func = node.func
        name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
        first = node.args[0]
        if name == "needs_program" and isinstance(first, ast.Constant):
            found.add(first.value)
        elif name in _RUNNERS and isinstance(first, (ast.List, ast.Tuple)) and first.elts \
                and isinstance(first.elts[0], ast.Constant) \
                and isinstance(first.elts[0].value, str):
            found.add(Path(first.elts[0].value).name)
    return found - ALWAYS_THERE


def test_the_scan_finds_both_ways_of_calling_a_program():
    source = ("import subprocess\nneeds_program('soffice')\n"
              "subprocess.run(['pdfinfo', 'x.pdf'])\nsubprocess.Popen(('/usr/bin/convert',))\n"
              "subprocess.run([sys.executable, '-m', 'x'])\nsubprocess.run(['python3', '-c', ''])")
    assert programs_called(source) == {"soffice", "pdfinfo", "convert"}


def test_every_program_a_test_calls_is_installed_by_ci():
    called = {}
    for path in sorted(TESTS.glob("*.py")):
        for program in programs_called(path.read_text()):
            called.setdefault(program, path.name)
    assert called, "the scan found no program at all: it no longer reads the tests"
    missing = {p: f for p, f in called.items() if p not in PROGRAMS}
    assert not missing, f"called by tests but not in .ci/run's PROGRAMS: {missing}"


def test_ci_run_installs_the_listed_packages():
    """.ci/run installs its PROGRAMS table (dry run of its loop with no program on PATH: every
    package is asked for)."""
    run = (ROOT / ".ci" / "run").read_text()
    assert '<<< "$PROGRAMS"' in run and "make check" in run
    script = run[run.index('PROGRAMS="'):run.index("if command -v apt-get")] + \
        run[run.index('need=""'):run.index("if [ -n")] + 'echo "$need"'
    out = subprocess.run([shutil.which("bash"), "-c", script], cwd=ROOT, capture_output=True,
                         text=True, env={"PATH": "/nonexistent"}, check=True).stdout.split()
    assert set(out) == set(PROGRAMS.values())


def test_the_engine_mark_imports_no_widget():
    """Importing every test file that carries the ``engine`` mark, and the library modules
    whose doctests do, loads no widget or plotting module (a fresh interpreter, so what this
    run has loaded does not count)."""
    import conftest
    files = [p for p in sorted(TESTS.glob("test_*.py"))
             if p.name not in conftest._AROUND_THE_ENGINE and not conftest.reaches_widgets(p)]
    lib = ROOT / "lib" / "leadscrew"
    modules = [p for p in sorted(lib.glob("*.py")) if not conftest.reaches_widgets(p)]
    assert len(files) >= 10 and len(modules) >= 20
    script = "\n".join([
        "import importlib, sys",
        f"sys.path[:0] = [{str(TESTS)!r}, {str(ROOT / 'lib')!r}]",
        f"for name in {[p.stem for p in files]!r}: importlib.import_module(name)",
        f"for name in {[p.stem for p in modules]!r}: importlib.import_module('leadscrew.' + name)",
        f"print(sorted({{m.split('.')[0] for m in sys.modules}} & {set(conftest.WIDGET_MODULES)!r}))",
    ])
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]", f"the engine tests load {out}"
