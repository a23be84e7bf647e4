"""Views: the widgets, results tables and plots of the workbook's notebooks.

The engine (every other module of the package) computes; this module only shows. Each section
of the article has one view class. A view owns

* ``controls``: a dict of controls (sliders with a typed readout, drop-downs) whose ``.value``
  is in SI units whatever unit system is displayed;
* ``unit_toggle``: inch-pound or metric; switching relabels and converts every control, the
  table and the plot, and changes no result;
* ``table_rows()``: the spreadsheet-style results (:class:`Row`: quantity, value, limit,
  margin, pass/fail) in SI units, and ``table`` that shows them as HTML;
* ``figure``: one persistent matplotlib figure (Agg canvas, no pyplot) whose artists are updated
  with ``set_data`` and rendered to PNG into ``image``; the artists are kept in ``lines`` so
  tests can read the plotted data;
* ``update()``: recompute, refresh table and plot. An input the engine refuses
  (:class:`~leadscrew.errors.InputError`), or a typed value outside a control's range, shows its
  message in ``message`` and keeps the last good result on screen.

``widget`` is what a notebook displays. Every callback runs inside ``output`` (an ipywidgets
``Output``), so an unexpected error is shown there instead of being lost.

Numbers shown are computed by the engine's functions; the few helpers here only format them.

The package, one module per part:

* :mod:`.tables`: number formats, the results table (:class:`Row`) as HTML and text, a
  DataFrame as a table, candidates side by side;
* :mod:`.plots`: the persistent figure rendered to PNG (:class:`Blitter`), a lesson's axes,
  its lines and markers, plain tick numbers, limits;
* :mod:`.controls`: :class:`NumberControl` (slider, typed box, unit) and :class:`ChoiceControl`;
* :mod:`.downloads`: safe file names, download links, :class:`ExportControl`;
* :mod:`.base`: :class:`SectionView`, what every lesson's calculator shares;
* :mod:`.schematic`: the end-support schematic of 01 and 02;
* :mod:`.defaults`: what a lesson's export assumes for the inputs it has no controls for, and
  the controls several lessons share (the article's starting screw, supports, factor sets);
* one module per lesson: :mod:`.thrust` (01), :mod:`.speed` (02), :mod:`.accuracy` (03),
  :mod:`.backlash` (04), :mod:`.resolution` (05), :mod:`.letter` (06), :mod:`.sizing` (07).
"""

from .accuracy import AccuracyView, grade_key
from .backlash import BacklashView, PreloadView, reversing_path
from .base import SectionView
from .controls import ChoiceControl, NumberControl
from .downloads import ExportControl, download_link, link_bytes, safe_filename, slug
from .letter import ReadersLetterView
from .plots import Blitter, decade_limits, new_figure, nice_ceil, render_png
from .resolution import ResolutionView
from .schematic import draw_supports
from .sizing import SizingView
from .speed import SpeedView
from .tables import (Row, compare, comparison_table, fmt, render_comparison, render_frame,
                     render_table, sig4, text_table)
from .thrust import ThrustView

__all__ = ["Row", "fmt", "sig4", "render_table", "text_table", "render_frame",
           "render_comparison", "compare", "comparison_table", "render_png", "new_figure",
           "Blitter", "nice_ceil", "decade_limits", "NumberControl", "ChoiceControl",
           "ExportControl", "safe_filename", "slug", "download_link", "link_bytes",
           "SectionView", "draw_supports", "ThrustView", "SpeedView", "AccuracyView",
           "BacklashView", "PreloadView", "ResolutionView", "ReadersLetterView", "SizingView", "VIEWS",
           "grade_key", "reversing_path"]

#: the lessons' calculators (01-06) by name
VIEWS = {"thrust": ThrustView, "speed": SpeedView, "accuracy": AccuracyView,
         "backlash": BacklashView, "resolution": ResolutionView, "letter": ReadersLetterView}
