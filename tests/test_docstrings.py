"""Docstrings hold no control characters: help() and the rendered docs show what was written.

A LaTeX formula in a docstring that is not a raw string turns ``\\frac`` into a form feed,
``\\begin`` into a backspace, ``\\text`` into a tab and ``\\right`` into a carriage return
(issue 17). Two scans find them: the imported objects (every module of leadscrew, walked with
pkgutil, including leadscrew.excel and leadscrew.views, and each module's classes, functions,
methods and properties), and the source files themselves (``ast``: every string constant used as
a docstring), so that a module that fails to import is still read. Only the newline is allowed;
no docstring of the package uses a tab, so a tab is forbidden too.
"""

import ast
import importlib
import inspect
import pkgutil
import unicodedata
from pathlib import Path

import pytest

import leadscrew

PACKAGE = Path(leadscrew.__file__).parent

#: the one control character a docstring may hold
ALLOWED = {"\n"}


def control_characters(text):
    """The control characters (Unicode category Cc: C0, DEL, C1) in ``text`` other than the
    allowed, each as ``'U+000C'``, in order of first appearance."""
    seen = []
    for c in text or "":
        if unicodedata.category(c) == "Cc" and c not in ALLOWED:
            name = f"U+{ord(c):04X}"
            if name not in seen:
                seen.append(name)
    return seen


def module_names():
    """Every module of leadscrew, subpackages included, by its dotted name."""
    names = ["leadscrew"]
    for info in pkgutil.walk_packages(leadscrew.__path__, "leadscrew."):
        names.append(info.name)
    return sorted(names)


def documented(module):
    """``[(qualified name, docstring)]`` of ``module`` and of every class, function, method and
    property it defines (not those it imports)."""
    found = [(module.__name__, module.__doc__)]

    def owned(obj):
        return getattr(obj, "__module__", None) == module.__name__

    def members(owner, prefix):
        for name, obj in vars(owner).items():
            if isinstance(obj, (staticmethod, classmethod)):
                obj = obj.__func__
            if isinstance(obj, property):
                for part in (obj.fget, obj.fset, obj.fdel):
                    if part is not None:
                        found.append((f"{prefix}.{name}", part.__doc__))
                found.append((f"{prefix}.{name}", obj.__doc__))
            elif inspect.isclass(obj) and owned(obj):
                if inspect.ismodule(owner) or obj.__qualname__.startswith(f"{owner.__qualname__}."):
                    found.append((f"{prefix}.{name}", obj.__doc__))
                    members(obj, f"{prefix}.{name}")
            elif inspect.isfunction(obj) and owned(obj):
                found.append((f"{prefix}.{name}", obj.__doc__))
                wrapped = getattr(obj, "__wrapped__", None)
                if wrapped is not None and wrapped.__doc__ != obj.__doc__:
                    found.append((f"{prefix}.{name} (wrapped)", wrapped.__doc__))

    members(module, module.__name__)
    return list(dict.fromkeys(found))           # a property's docstring is its getter's


def source_docstrings(path):
    """``[(line, name, docstring)]`` of every module, class and function docstring in the
    source file ``path``, read with ``ast`` (nothing is imported)."""
    tree = ast.parse(path.read_bytes(), filename=str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            text = ast.get_docstring(node, clean=False)
            if text is not None:
                line = node.body[0].lineno
                found.append((line, getattr(node, "name", "<module>"), text))
    return found


def test_every_module_of_the_package_is_walked():
    """The walk reaches the subpackages and their modules, not only the top level."""
    names = module_names()
    assert {"leadscrew", "leadscrew.life", "leadscrew.stiffness", "leadscrew.excel",
            "leadscrew.excel.book", "leadscrew.views", "leadscrew.views.plots"} <= set(names)
    files = sorted(PACKAGE.rglob("*.py"))
    assert len(names) == len(files)                    # one module per source file


def test_the_scans_find_a_control_character(tmp_path):
    """The rule is not vacuous: the LaTeX escapes of a non-raw docstring are found, by the
    object scan and by the source scan, and the character is named."""
    source = ('"""Module."""\n'
              'class C:\n'
              '    """k = \\frac{1}{2}"""\n'
              '    def m(self):\n'
              '        """\\begin{cases} x"""\n'
              '    @property\n'
              '    def p(self):\n'
              '        """a\\tb"""\n'
              'def f():\n'
              '    r"""\\frac is fine in a raw string"""\n')
    path = tmp_path / "fake.py"
    path.write_text(source)
    assert [(line, name, control_characters(text)) for line, name, text
            in source_docstrings(path) if control_characters(text)] == [
        (3, "C", ["U+000C"]), (5, "m", ["U+0008"]), (8, "p", ["U+0009"])]
    namespace = {"__name__": "fake"}
    exec(compile(source, str(path), "exec"), namespace)
    module = type(importlib)("fake", "Module.")
    module.C, module.f = namespace["C"], namespace["f"]
    assert [(name, control_characters(doc)) for name, doc in documented(module)
            if control_characters(doc)] == [
        ("fake.C", ["U+000C"]), ("fake.C.m", ["U+0008"]), ("fake.C.p", ["U+0009"])]
    assert control_characters("a\r\nb\x7f\x85") == ["U+000D", "U+007F", "U+0085"]
    assert control_characters("one line\nand the next, 10⁶ · ±") == []


@pytest.mark.parametrize("name", module_names())
def test_no_docstring_of_an_imported_module_holds_a_control_character(name):
    module = importlib.import_module(name)
    bad = {obj: control_characters(doc) for obj, doc in documented(module)
           if control_characters(doc)}
    assert bad == {}


def test_no_docstring_in_the_source_files_holds_a_control_character():
    """Read from the source, so a module that fails to import is checked too."""
    files = sorted(PACKAGE.rglob("*.py"))
    bad = {f"{path.relative_to(PACKAGE)}:{line} {name}": control_characters(text)
           for path in files for line, name, text in source_docstrings(path)
           if control_characters(text)}
    assert bad == {}
