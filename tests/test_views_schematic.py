"""The end-support schematic of 01 and 02 (leadscrew.views.schematic): the symbols of each
end-support case, the dimension L and the nut, and the views' cached schematic that follows
the supports chosen."""

import pytest

from leadscrew import views
from leadscrew.views.schematic import draw_supports, place_nut


def test_schematic_follows_the_chosen_supports():
    v = views.SpeedView()
    png = v.schematic_image.value
    v.controls["supports"].value = "fixed-free"
    assert v.schematic_image.value != png
    assert v._sax.get_title() == "fixed – free"



# --- draw_supports on an axes of its own -------------------------------------------------------

def schematic_axes():
    from leadscrew.views.plots import new_figure
    return new_figure(3.4, 1.3, dpi=90).add_subplot()


@pytest.mark.parametrize("case, title, walls, rollers", [
    ("fixed-free", "fixed – free", 1, 0),
    ("supported-supported", "supported – supported", 0, 2),
    ("fixed-supported", "fixed – supported", 1, 1),
    ("fixed-fixed", "fixed – fixed", 2, 0)])
def test_each_end_support_case_is_drawn_with_its_symbols(case, title, walls, rollers):
    """A fixed end: two bearing blocks and a hatched wall (three rectangles beside the shaft
    and the nut); a supported end: one block on a triangle; a free end: nothing."""
    from matplotlib.patches import Polygon, Rectangle
    ax = schematic_axes()
    draw_supports(ax, case)
    assert ax.get_title() == title
    rects = [p for p in ax.patches if isinstance(p, Rectangle)]
    triangles = [p for p in ax.patches if isinstance(p, Polygon)]
    assert len(triangles) == rollers
    assert len(rects) == 2 + 3 * walls + rollers       # the shaft and the nut, then the ends


def test_the_nut_dimension_follows_the_nut_and_the_span_dimension_does_not():
    """'nut': L runs from the left bearing to the nut, its label at the middle; 'span': L is
    the whole span between the bearings (to the free end of a fixed-free screw), the nut moves
    alone. A nut outside the span is drawn at its end."""
    ax = schematic_axes()
    a = draw_supports(ax, "fixed-supported", nut=0.3)
    assert list(a["dimension"].get_xdata()) == [0, 0.3]
    assert a["label"].get_position()[0] == pytest.approx(0.15)
    assert a["nut"].get_x() == pytest.approx(0.3 - 0.04)
    place_nut(a, 1.7)
    assert list(a["dimension"].get_xdata()) == [0, 1.0] and a["nut"].get_x() == \
        pytest.approx(0.96)
    assert any(t.get_text() == "L = nut to bearing" for t in ax.texts)
    b = draw_supports(schematic_axes(), "fixed-supported", nut=0.3, dimension="span")
    assert list(b["span"].get_xdata()) == [0, 1.0] and b["nut"].get_x() == pytest.approx(0.26)
    ax = schematic_axes()
    c = draw_supports(ax, "fixed-free", dimension="span")
    assert list(c["span"].get_xdata()) == [0, 1.04]
    assert any(t.get_text() == "L = bearing to free end" for t in ax.texts)


def test_an_unknown_dimension_is_refused():
    with pytest.raises(ValueError, match="dimension must be one of"):
        draw_supports(schematic_axes(), "fixed-free", dimension="nut-to-nut")


def test_a_case_once_drawn_is_reused_and_the_nut_follows_the_length():
    """01 (nut to bearing): the nut stands at the nut-to-bearing length over the screw
    length; choosing a case again takes its figure from the cache, no new drawing."""
    v = views.ThrustView()
    first = v._schematic_of(v.controls["supports"].value)
    png = v.schematic_image.value
    v.controls["length"].value = 0.5 * v.controls["screw_length"].value
    assert list(first[2]["dimension"].get_xdata()) == [0, pytest.approx(0.5)]
    assert v.schematic_image.value != png
    case = v.controls["supports"].value
    other = "fixed-free" if case != "fixed-free" else "fixed-fixed"
    v.controls["supports"].value = other
    v.controls["supports"].value = case
    assert v._schematic_of(case) is first and v._sax is first[1]
    assert set(v._schematics) == {case, other}
