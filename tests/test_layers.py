"""The package's layers: every import of leadscrew points down, and no imports go round in a circle.

Each module of ``lib/leadscrew`` has a layer (:data:`LAYERS`, bottom to top). A module may
import a module of its own layer or of a layer below, never one above; and no set of modules
may import each other round in a circle (a strongly connected component of the import graph
with more than one module), within a layer or across. Every ``import`` and ``from ... import``
counts: the ones at the top of a module and the lazy ones inside a function; relative imports
are resolved, and ``from . import x`` is an import of module ``x``. A new module must be given
its layer here, or the test fails.
"""

import ast
from pathlib import Path

import leadscrew

PACKAGE = Path(leadscrew.__file__).parent

#: the layers, bottom to top: a module's name inside leadscrew ('' is the package itself), a
#: subpackage's name standing for all of its modules
LAYERS = (
    ("core", {"", "errors", "units", "quantities", "data", "checks", "margins", "files",
              "formula"}),
    ("schema", {"schema"}),
    ("topics", {"accuracy", "backlash", "life", "nuts", "resolution", "speed", "stiffness",
                "supports", "threads", "thrust", "drive", "motion"}),
    ("sizing", {"inputs", "results", "model", "evaluations", "sizing"}),
    ("cases and catalogues", {"catalogue", "selection", "compare", "cases", "case_writer",
                              "exercises"}),
    ("workbook and review", {"excel", "review", "export"}),
    ("views and command line", {"views", "__main__", "cli"}),
)


def module_of(path, package=PACKAGE):
    """(dotted name of the module in ``path``, dotted name of the package it is in)."""
    parts = (package.name,) + path.relative_to(package).with_suffix("").parts
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), ".".join(parts[:-1])
    return ".".join(parts), ".".join(parts[:-1])


def is_module(dotted, package=PACKAGE):
    """Whether ``dotted`` (``leadscrew.x.y``) names a module or subpackage of ``package``."""
    path = package.parent.joinpath(*dotted.split("."))
    return path.with_suffix(".py").exists() or (path / "__init__.py").exists()


def imported_from(node, package):
    """The dotted module a ``from ... import`` reads, relative imports resolved."""
    if not node.level:
        return node.module or ""
    parts = package.split(".")
    base = parts[:len(parts) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports_of(path, package=PACKAGE):
    """``[(line, module)]``: every module of ``package`` that the module in ``path`` imports,
    at its top or inside a function; ``from .x import name`` imports ``x`` (or ``x.name`` when
    that is a module), ``import leadscrew.x.y`` imports ``leadscrew.x.y``."""
    me, here = module_of(path, package)
    root = package.name
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            source = imported_from(node, here)
            if source != root and not source.startswith(root + "."):
                continue
            for a in node.names:
                sub = f"{source}.{a.name}"
                found.append((node.lineno, sub if is_module(sub, package) else source))
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name == root or a.name.startswith(root + "."):
                    found.append((node.lineno, a.name))
    return sorted({(line, m) for line, m in found if m != me})


def modules(package=PACKAGE):
    """The dotted names of every module of ``package``, by file."""
    return {module_of(p, package)[0]: p for p in sorted(package.rglob("*.py"))}


def import_graph(package=PACKAGE):
    """``{module: {imported module: [lines]}}`` over every module of ``package``."""
    graph = {}
    for name, path in modules(package).items():
        edges = graph.setdefault(name, {})
        for line, target in imports_of(path, package):
            edges.setdefault(target, []).append(line)
    return graph


def circles(graph):
    """The strongly connected components of ``graph`` with more than one module (Tarjan),
    each as a sorted list."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        """Number ``v``, visit what it imports, and pop its component if ``v`` is its root."""
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(found)


def layer_of(module, layers=LAYERS):
    """The index in ``layers`` of ``module``'s layer (a module of a subpackage takes the
    subpackage's), None if it has none."""
    inner = module.split(".")[1:]
    name, top = ".".join(inner), inner[0] if inner else ""
    for i, (_, members) in enumerate(layers):
        if name in members or top in members:
            return i
    return None


def upward_imports(graph, layers=LAYERS):
    """``["a -> b, line n (layer x imports layer y)"]`` for every import of a higher layer."""
    found = []
    for module, edges in sorted(graph.items()):
        mine = layer_of(module, layers)
        for target, lines in sorted(edges.items()):
            theirs = layer_of(target, layers)
            if mine is not None and theirs is not None and theirs > mine:
                found += [f"{module} -> {target}, line {line} (layer '{layers[mine][0]}' "
                          f"imports layer '{layers[theirs][0]}')" for line in lines]
    return found


def describe_circles(graph):
    """One text per circle: its modules, and every import that closes it (a -> b, line n)."""
    out = []
    for component in circles(graph):
        members = set(component)
        edges = [f"{a} -> {b}, line {line}" for a in component
                 for b, lines in sorted(graph[a].items()) if b in members for line in lines]
        out.append(" <-> ".join(component) + ": " + "; ".join(edges))
    return out


def test_the_scanner_sees_lazy_and_relative_imports(tmp_path):
    """The contract is not vacuous: an import inside a function, ``from . import x`` and
    ``from .. import x`` are found; a circle and an upward import are reported."""
    fake = tmp_path / "leadscrew"
    (fake / "excel").mkdir(parents=True)
    (fake / "__init__.py").write_text("")
    (fake / "errors.py").write_text("def late():\n    from . import schema\n")
    (fake / "schema.py").write_text("from .errors import late\n")
    (fake / "speed.py").write_text("import leadscrew.errors\n")
    (fake / "excel" / "__init__.py").write_text("")
    (fake / "excel" / "book.py").write_text("from .. import speed\nfrom . import charts\n")
    (fake / "excel" / "charts.py").write_text("def f():\n    from ..schema import late\n")
    assert imports_of(fake / "errors.py", fake) == [(2, "leadscrew.schema")]
    assert imports_of(fake / "excel" / "book.py", fake) == [
        (1, "leadscrew.speed"), (2, "leadscrew.excel.charts")]
    assert imports_of(fake / "excel" / "charts.py", fake) == [(2, "leadscrew.schema")]
    assert imports_of(fake / "speed.py", fake) == [(1, "leadscrew.errors")]
    graph = import_graph(fake)
    assert circles(graph) == [["leadscrew.errors", "leadscrew.schema"]]
    assert describe_circles(graph) == [
        "leadscrew.errors <-> leadscrew.schema: leadscrew.errors -> leadscrew.schema, line 2; "
        "leadscrew.schema -> leadscrew.errors, line 1"]
    assert upward_imports(graph) == [
        "leadscrew.errors -> leadscrew.schema, line 2 (layer 'core' imports layer 'schema')"]
    assert layer_of("leadscrew.excel.charts") == layer_of("leadscrew.export")
    assert layer_of("leadscrew.new_module") is None


def test_the_scan_reads_the_whole_package():
    names = modules()
    assert len(names) >= 40 and {"leadscrew", "leadscrew.excel", "leadscrew.views",
                                 "leadscrew.excel.book", "leadscrew.views.base"} <= set(names)
    graph = import_graph()
    assert "leadscrew.errors" in graph["leadscrew"]
    assert "leadscrew.excel.book" in graph["leadscrew.excel"]


def test_every_module_has_a_layer():
    unplaced = [m for m in modules() if layer_of(m) is None]
    assert not unplaced, "modules with no layer (give each one in LAYERS of " \
                         "tests/test_layers.py):\n  " + "\n  ".join(unplaced)


def test_no_import_circles():
    found = describe_circles(import_graph())
    assert not found, "modules that import each other round in a circle:\n  " + \
                      "\n  ".join(found)


def test_imports_point_down():
    found = upward_imports(import_graph())
    assert not found, "imports from a lower layer to a higher one:\n  " + "\n  ".join(found)


def test_the_package_uses_no_shim_of_its_own():
    """``leadscrew.export`` (``leadscrew.excel`` by its old name) is kept for outside users:
    no module of the package imports it."""
    found = [f"{module} -> leadscrew.export, line {line}"
             for module, edges in sorted(import_graph().items())
             for line in edges.get("leadscrew.export", [])]
    assert not found, "modules that import the shim leadscrew.export (import leadscrew.excel " \
                      "instead):\n  " + "\n  ".join(found)
