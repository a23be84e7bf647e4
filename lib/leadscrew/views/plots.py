"""The plots of the views: one persistent Agg figure per view (no pyplot), rendered to PNG fast
(:class:`Blitter`: static parts cached); a lesson's axes, its limit and demand lines, the
operating-point and capacity markers, the side legend; plain tick numbers; axis limits that
stay put."""

import base64
import io
import math

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import Formatter, NullFormatter
from PIL import Image as PILImage


#: where a lesson's axes end (figure fraction): the rest, on the right, holds the side legend
AXES_RIGHT = 0.69


def lesson_axes(figure, title, left=0.1, bottom=0.14, top=0.9, log_y=False):
    """The one axes of a lesson's plot: room on the right for :func:`side_legend`, a light
    grid (with the minor lines of a log ``y`` axis) and the plot's ``title``."""
    figure.subplots_adjust(left=left, right=AXES_RIGHT, top=top, bottom=bottom)
    ax = figure.add_subplot()
    if log_y:
        ax.set_yscale("log")
    ax.grid(True, which="both" if log_y else "major", alpha=0.3)
    ax.set_title(title, fontsize=10)
    return ax


def limit_line(ax, label):
    """The green dashed line of a limit the user sets (a tolerance, a required accuracy), at a
    height :func:`set_level` gives it."""
    return ax.axhline(1.0, color="#2ca02c", ls="--", lw=1.2, label=label)


def demand_line(ax, label=None):
    """The black dashed line of a demand or requirement (the peak thrust, the speed needed),
    at a height :func:`set_level` gives it; without ``label`` it stays out of the legend."""
    return ax.axhline(1.0, color="k", ls="--", lw=1, **({} if label is None else
                                                         {"label": label}))


def set_level(line, y):
    """Move a horizontal line (:func:`limit_line`, :func:`demand_line`) to height ``y``."""
    line.set_ydata([y, y])


def capacity_marker(ax, label):
    """The small black diamond of the capacity at the user's length, beside the operating
    point's circle (01, 02); never cut off at the edge of the axes."""
    marker, = ax.plot([], [], "D", ms=5, color="k", clip_on=False, label=label)
    return marker


def point_marker(ax, label="operating point", ms=9):
    """The open black circle that marks the operating point on every plot."""
    marker, = ax.plot([], [], "o", ms=ms, mfc="none", mec="k", mew=2, label=label,
                      clip_on=False)      # never cut off at the edge of the axes
    return marker


def side_legend(ax, *handles_and_labels):
    """A small legend outside the axes, on the right (room is left for it by each view)."""
    return ax.legend(*handles_and_labels, fontsize=10, loc="upper left",
                     bbox_to_anchor=(1.01, 1.0), frameon=False)


def tick_text(x, step):
    """A tick value as a reader writes it: thousands grouped, as many decimals as the value
    and the ticks' spacing ``step`` need (0.25, 1,500, 0.0005), a true minus sign."""
    decimals = next((d for d in range(9) if all(
        math.isclose(v * 10**d, round(v * 10**d), abs_tol=1e-6 * step * 10**d)
        for v in (x, step))), 8)
    text = f"{abs(x):,.{decimals}f}"
    return "\u2212" + text if x < 0 and float(text.replace(",", "")) != 0 else text


class PlainFormatter(Formatter):
    """Linear-axis ticks as :func:`tick_text` writes them (2,500 rpm, not 2500)."""

    _ticks = ()

    def set_locs(self, locs):
        self._ticks = tuple(locs)       # all the ticks, to know their spacing

    def __call__(self, x, pos=None):
        locs = sorted(self._ticks)
        steps = [b - a for a, b in zip(locs, locs[1:]) if b > a]
        return tick_text(x, min(steps) if steps else abs(x) or 1.0)


class PlainLogFormatter(Formatter):
    """Log-axis ticks as plain numbers (0.001, 100, 10,000; a lead of 0.2 in, not 2×10⁻¹)
    when the whole axis lies between 10⁻⁵ and 10⁶; an axis that reaches beyond, where plain
    numbers run too long, keeps powers of ten on every decade (one style per axis). With
    ``minor`` it labels only the ticks at 2 and 5 times a decade, plain axes only."""

    PLAIN = (1e-5, 1e6)

    def __init__(self, minor=False):
        self.minor = minor

    def plain(self):
        lo, hi = sorted(self.axis.get_view_interval()) if self.axis is not None else (1, 1)
        return lo >= self.PLAIN[0] * (1 - 1e-9) and hi < self.PLAIN[1] * (1 - 1e-9)

    def __call__(self, x, pos=None):
        if x <= 0:
            return ""
        e = math.floor(math.log10(x) + 1e-9)
        decade = math.isclose(x, 10.0**e, rel_tol=1e-6)
        if self.minor:
            if not self.plain() or not any(math.isclose(x, m * 10.0**e, rel_tol=1e-6)
                                           for m in (2, 5)):
                return ""
        elif not self.plain():
            return f"$10^{{{e}}}$" if decade else ""
        return tick_text(x, 10.0**e)


def plain_ticks(ax, minor_x=False):
    """Every axis of ``ax`` with plain tick numbers (:class:`PlainFormatter`,
    :class:`PlainLogFormatter`); ``minor_x`` also labels a log x axis at 2 and 5 (an axis of
    under two decades: 0.02, 0.05, 0.1, 0.2 ...)."""
    for axis in (ax.xaxis, ax.yaxis):
        if axis.get_scale() == "log":
            axis.set_major_formatter(PlainLogFormatter())
            axis.set_minor_formatter(NullFormatter())
        else:
            axis.set_major_formatter(PlainFormatter())
    if minor_x and ax.xaxis.get_scale() == "log":
        ax.xaxis.set_minor_formatter(PlainLogFormatter(minor=True))


def render_png(figure):
    """Draw an Agg figure completely and encode it as PNG bytes (fast compression)."""
    figure.canvas.draw()
    return encode_png(figure.canvas)


def encode_png(canvas):
    w, h = canvas.get_width_height()
    img = PILImage.frombuffer("RGBA", (w, h), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    buf = io.BytesIO()
    img.convert("RGB").save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


class Blitter:
    """Renders a persistent figure fast: the static parts (axes, ticks, labels, legend) are
    drawn once and cached; an update redraws only the ``animated`` artists over the cache.

    The cache is redrawn whenever ``key`` (axis limits, labels, units ...) changes.
    """

    #: how many static backgrounds are kept (a unit toggle goes back and forth between two)
    KEEP = 4

    def __init__(self, figure, animated):
        self.figure = figure
        self.animated = list(animated)
        for a in self.animated:
            a.set_animated(True)
        self._key = None
        self._background = None
        self._cache = {}
        self.full_draws = 0

    def static_key(self):
        return tuple((ax.get_xlim(), ax.get_ylim(), ax.get_xlabel(), ax.get_ylabel(),
                      ax.get_title(), ax.get_xscale(), ax.get_yscale())
                     for ax in self.figure.axes)

    def render(self, extra_key=(), state=None):
        """Draw and encode the figure. ``state`` (hashable: the inputs) lets a background drawn
        earlier for the same inputs be reused when the key comes back (a unit toggle there and
        back), never one drawn for other inputs."""
        canvas = self.figure.canvas
        key = (self.static_key(), extra_key)
        if key != self._key or self._background is None:
            cached = self._cache.get(key)
            if cached is not None and state is not None and cached[1] == state:
                self._background = cached[0]
                canvas.restore_region(self._background)
            else:
                canvas.draw()
                self._background = canvas.copy_from_bbox(self.figure.bbox)
                self._cache[key] = (self._background, state)
                while len(self._cache) > self.KEEP:
                    self._cache.pop(next(iter(self._cache)))
                self.full_draws += 1
            self._key = key
        else:
            canvas.restore_region(self._background)
        for a in self.animated:
            a.axes.draw_artist(a)
        return encode_png(canvas)


_NICE = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)


def nice_ceil(x):
    """The next 'round' number at or above x > 0 (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10^n):
    axis limits that stay put while a slider moves a little."""
    if x <= 0:
        return 1.0
    e = math.floor(math.log10(x))
    m = x / 10**e
    return next(n for n in _NICE if n >= m - 1e-12) * 10**e


def decade_limits(lo, hi):
    """Whole decades enclosing [lo, hi] (for a log axis)."""
    lo, hi = max(lo, 1e-300), max(hi, 1e-300)
    return 10.0 ** math.floor(math.log10(lo)), 10.0 ** math.ceil(math.log10(hi))


def new_figure(width, height, dpi=90):
    fig = Figure(figsize=(width, height), dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def snapshot_png(png):
    """A saved picture of a plot: the PNG re-encoded with a 128-colour palette (about a
    quarter of the size; it is stored in the notebook), base64 text."""
    img = PILImage.open(io.BytesIO(png)).convert("RGB").quantize(colors=128)
    buf = io.BytesIO()
    img.save(buf, format="PNG", optimize=True)
    return base64.b64encode(buf.getvalue()).decode("ascii")
