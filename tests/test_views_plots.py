"""The plots of the views (leadscrew.views.plots): plain tick numbers, axis limits that stay
put, the persistent figure rendered to PNG and its cached background."""

import base64
import io
import pytest
from PIL import Image

from leadscrew.views.plots import (AXES_RIGHT, Blitter, PlainLogFormatter, decade_limits,
                                   demand_line, lesson_axes, limit_line, new_figure, nice_ceil,
                                   plain_ticks, point_marker, render_png, set_level,
                                   snapshot_png, tick_text)


@pytest.mark.parametrize("x, step, text", [
    (1500.0, 500.0, "1,500"), (0.25, 0.25, "0.25"), (0.0005, 0.0005, "0.0005"),
    (-2.0, 1.0, "\u22122"), (-0.0, 0.5, "0.0"), (2.5, 0.5, "2.5"), (3.0, 0.5, "3.0"),
    (12345.0, 5000.0, "12,345")])
def test_ticks_are_written_as_a_reader_writes_them(x, step, text):
    """Thousands grouped, a true minus, and as many decimals as value and spacing need: ticks
    every 0.5 show one decimal even on 3.0."""
    assert tick_text(x, step) == text


@pytest.mark.parametrize("x, nice", [
    (0.9, 1.0), (1.0, 1.0), (1.01, 1.2), (1.3, 1.5), (2.2, 2.5), (7.0, 8.0), (8.5, 10.0),
    (1234.0, 1500.0), (0.031, 0.04), (0.0, 1.0), (-5.0, 1.0)])
def test_nice_ceil_is_the_next_round_number(x, nice):
    assert nice_ceil(x) == pytest.approx(nice, rel=1e-12)


def test_decade_limits_enclose_the_range_in_whole_decades():
    assert decade_limits(0.03, 450.0) == pytest.approx((0.01, 1000.0))
    assert decade_limits(1.0, 10.0) == pytest.approx((1.0, 10.0))
    lo, hi = decade_limits(0.0, 5.0)                        # no log of 0
    assert lo > 0 and hi == pytest.approx(10.0)


def test_a_log_axis_is_plain_between_1e_minus_5_and_1e6_and_powers_of_ten_beyond():
    fig = new_figure(4, 3)
    ax = lesson_axes(fig, "t", log_y=True)
    ax.set_ylim(1e-3, 1e4)
    f = PlainLogFormatter()
    f.set_axis(ax.yaxis)
    assert [f(x) for x in (1e-3, 1.0, 1e4)] == ["0.001", "1", "10,000"]
    assert f(0.0) == ""
    ax.set_ylim(1e-8, 1e2)
    assert f(1e-8) == "$10^{-8}$" and f(3e-8) == ""
    minor = PlainLogFormatter(minor=True)
    minor.set_axis(ax.yaxis)
    assert minor(2e-3) == ""                                 # not a plain axis any more
    ax.set_ylim(0.01, 1)
    assert minor(0.02) == "0.02" and minor(0.03) == ""


def test_a_lesson_axes_leaves_room_for_the_side_legend_and_lines_move():
    fig = new_figure(6, 3, dpi=50)
    ax = lesson_axes(fig, "Column buckling")
    assert fig.subplotpars.right == AXES_RIGHT and ax.get_title() == "Column buckling"
    limit, demand = limit_line(ax, "tolerance"), demand_line(ax)
    set_level(limit, 2.5)
    assert list(limit.get_ydata()) == [2.5, 2.5]
    assert demand.get_label().startswith("_")               # no label: not in the legend
    plain_ticks(ax)
    assert type(ax.yaxis.get_major_formatter()).__name__ == "PlainFormatter"


def test_render_png_is_a_png_of_the_figures_pixel_size():
    fig = new_figure(4, 2, dpi=50)
    lesson_axes(fig, "t")
    png = render_png(fig)
    img = Image.open(io.BytesIO(png))
    assert img.format == "PNG" and img.size == (200, 100)
    small = Image.open(io.BytesIO(base64.b64decode(snapshot_png(png))))
    assert small.size == (200, 100) and small.mode == "P"    # a 128-colour palette


def test_the_blitter_draws_the_static_part_once_per_key():
    """Moving the point redraws only it; a new axis limit redraws everything; going back to
    the first limits with the same inputs reuses the background drawn for them."""
    fig = new_figure(4, 3, dpi=40)
    ax = lesson_axes(fig, "t")
    point = point_marker(ax)
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 1)
    blit = Blitter(fig, [point])
    point.set_data([1], [0.5])
    first = blit.render(state="a")
    point.set_data([8], [0.5])
    moved = blit.render(state="a")
    assert blit.full_draws == 1 and first != moved
    ax.set_xlim(0, 20)
    blit.render(state="a")
    assert blit.full_draws == 2
    ax.set_xlim(0, 10)
    blit.render(state="a")
    assert blit.full_draws == 2                              # cached background reused
    ax.set_xlim(0, 20)
    blit.render(state="b")                                   # other inputs: drawn anew
    assert blit.full_draws == 3
