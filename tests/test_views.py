"""The notebook views as a package (leadscrew.views): what holds for every module of it.

Each module's own tests are in tests/test_views_<module>.py (the views driven without a
browser: set a control, check the table and the plot data against the engine's numbers);
what every view shares, SectionView's machinery, in tests/test_views_base.py.
"""

from leadscrew import views


def test_views_package_imports_no_pyplot():
    from pathlib import Path
    files = sorted(Path(views.__file__).parent.glob("*.py"))
    assert len(files) > 10                       # the package, every module of it
    for path in files:
        src = path.read_text(encoding="utf-8")
        assert "import matplotlib.pyplot" not in src and "from matplotlib import pyplot" \
            not in src, path.name


def test_views_modules_import_no_private_name_of_another():
    """No module of the package imports another module's private (_x) names: what they
    share is public."""
    import re
    from pathlib import Path
    for path in Path(views.__file__).parent.glob("*.py"):
        src = path.read_text(encoding="utf-8")
        for m in re.finditer(r"^from \S+ import \(?([^)]*?)\)?$", src, flags=re.M | re.S):
            names = [n.strip().split(" as ")[0] for n in m.group(1).split(",")]
            assert not [n for n in names if n.startswith("_")], (path.name, m.group(0))
