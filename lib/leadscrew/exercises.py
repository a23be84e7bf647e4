"""Self-checking questions for the "Try this" lists of the lessons.

A :class:`Question` shows a prompt, an answer box and a **Check** button. A number question
takes a number in the unit the question states and accepts it when it lies within a relative
tolerance of the answer (±2 % unless the question says otherwise); a choice question offers a
drop-down. A wrong answer gets a hint (and whether the number is too high or too low), something
that is not a number gets a message saying what to type; nothing a student types raises.

The expected answers are not typed into the notebooks: each lesson computes them with the
library's functions in the cell that builds its :class:`Quiz`, so they follow the engine.
:func:`solve` inverts a library function where a question asks for an input ("at what length
does ..."). The worked answers are in ``notebooks/teacher_notes.md``.

>>> q = Question("1 + 1?", 2.0, unit="lbf", hint="Add them.")
>>> q.check("2.01").ok, q.check("2.5 lbf").ok, q.check("two").ok
(True, False, None)
>>> solve(lambda x: x**2, 2.0, 0.0, 2.0)  # doctest: +ELLIPSIS
1.41421356...
"""

import html
import math
import re
from dataclasses import dataclass

import ipywidgets as widgets

__all__ = ["Question", "Quiz", "Feedback", "solve", "parse_number", "DEFAULT_TOLERANCE"]

#: relative tolerance of a number question unless it gives its own: ±2 % of the answer
DEFAULT_TOLERANCE = 0.02
#: what a choice question's drop-down shows before the student picks
CHOOSE = "— choose —"

_STYLE = {"ok": "color:#1b5e20;background:#e8f5e9;border:1px solid #2e7d32",
          "wrong": "color:#b71c1c;background:#ffebee;border:1px solid #c62828",
          "info": "color:#7a5200;background:#fff3cd;border:1px solid #d39e00"}
_MARK = {"ok": "✔ ", "wrong": "✘ ", "info": "⚠ "}


@dataclass(frozen=True)
class Feedback:
    """The verdict on one response: ``ok`` True (right), False (wrong) or None (no verdict:
    nothing or not a number was given); ``text`` is what the student reads."""

    ok: object
    text: str

    @property
    def kind(self):
        return "info" if self.ok is None else "ok" if self.ok else "wrong"

    def html(self):
        return (f"<div style='{_STYLE[self.kind]};padding:3px 8px;font:13px sans-serif;"
                f"max-width:760px'>{_MARK[self.kind]}{html.escape(self.text)}</div>")


def _show(x):
    """A number as a student would write it: 4 significant figures, thousands grouped."""
    x = float(x)
    if x != 0 and (abs(x) >= 1e7 or abs(x) < 1e-4):
        return f"{x:.4g}"
    if abs(x) >= 1000:
        return f"{x:,.0f}"
    return f"{x:.4g}"


_GROUPED = re.compile(r"^[+-]?\d{1,3}(,\d{3})+(\.\d*)?$")


def parse_number(text, unit=""):
    """The number a student typed, or None if ``text`` is not one.

    Accepts ``1414``, ``1,414`` or ``1 414`` (thousands grouped), ``0,5`` (decimal comma),
    ``1.4e3``, a typographic minus, and the question's own ``unit`` written after the number
    (``43 in``). Not finite numbers are refused.

    >>> parse_number("1,414"), parse_number("0,5"), parse_number("−2.5 in", "in")
    (1414.0, 0.5, -2.5)
    >>> parse_number("abc") is None, parse_number("nan") is None, parse_number("") is None
    (True, True, True)
    """
    if isinstance(text, bool):
        return None
    if isinstance(text, (int, float)):
        value = float(text)
        return value if math.isfinite(value) else None
    if text is None:
        return None
    s = str(text).strip().replace("−", "-").replace("\u2009", " ").replace("\u00a0", " ")
    for u in sorted({unit, unit.replace("·", "*"), unit.replace("·", "-"), "%"} - {""},
                    key=len, reverse=True):
        if s.endswith(u):
            s = s[: -len(u)].strip()
            break
    s = re.sub(r"(?<=\d) (?=\d{3}\b)", "", s)          # 1 414 -> 1414
    if _GROUPED.match(s):
        s = s.replace(",", "")
    elif s.count(",") == 1 and "." not in s:
        s = s.replace(",", ".")
    try:
        value = float(s)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def solve(f, target, lo, hi, rtol=1e-12):
    """The ``x`` in [lo, hi] at which ``f(x) == target``, by bisection (``f`` continuous and
    monotonic there). The lessons use it to invert a library function, for a question such as
    "at what length does the screw stop carrying 300 lbf?".

    Raises ValueError if ``f(x) - target`` has the same sign at both ends.
    """
    flo, fhi = float(f(lo)) - target, float(f(hi)) - target
    if flo == 0:
        return float(lo)
    if fhi == 0:
        return float(hi)
    if (flo > 0) == (fhi > 0):
        raise ValueError(f"no solution in [{lo}, {hi}]: f - target is {flo:.4g} and {fhi:.4g}")
    for _ in range(300):
        mid = 0.5 * (lo + hi)
        fm = float(f(mid)) - target
        if fm == 0 or abs(hi - lo) <= rtol * max(abs(lo), abs(hi)):
            return float(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return float(0.5 * (lo + hi))


class Question:
    """One self-checking question.

    Parameters
    ----------
    prompt : str
        The question; it states the case (or says "the view's starting values").
    answer : float or str
        A number in ``unit`` (computed with the library), or, with ``choices``, the right
        choice.
    unit : str
        The unit the answer is typed in, shown beside the box ("in", "lbf", "%").
    tolerance : float
        Relative tolerance of a number answer: right when ``|x - answer| <= tolerance·|answer|``.
    hint : str
        Shown with a wrong answer.
    choices : list of str, optional
        Makes it a choice question (a drop-down); ``answer`` must be one of them.
    label : str
        Its number in the lesson's list ("1a").
    """

    def __init__(self, prompt, answer, unit="", tolerance=DEFAULT_TOLERANCE, hint="",
                 choices=None, label=""):
        self.prompt, self.unit, self.hint, self.label = prompt, unit, hint, label
        self.choices = list(choices) if choices is not None else None
        if self.choices is not None:
            if answer not in self.choices:
                raise ValueError(f"answer {answer!r} is not one of the choices {self.choices}")
            self.answer, self.tolerance = answer, None
        else:
            a = float(answer)
            if not math.isfinite(a) or a == 0:
                raise ValueError(f"a number answer must be finite and not 0 (relative "
                                 f"tolerance), got {answer!r}: ask a choice question instead")
            if not 0 < tolerance < 1:
                raise ValueError(f"tolerance is relative, in (0, 1), got {tolerance!r}")
            self.answer, self.tolerance = a, float(tolerance)
        self.last = None
        self._widget = None

    @property
    def is_choice(self):
        return self.choices is not None

    def unit_text(self):
        """How the answer is typed: 'answer in lbf', or 'answer as a factor (×)'."""
        if not self.unit:
            return "answer as a number"
        if self.unit.startswith("×"):
            return f"answer as a factor ({self.unit})"
        return f"answer in {self.unit}"

    def tolerance_text(self):
        """The stated tolerance, e.g. '±2 %'."""
        return "" if self.is_choice else f"±{100 * self.tolerance:g} %"

    def check(self, response):
        """The :class:`Feedback` on ``response`` (typed text, a number or a choice)."""
        if self.is_choice:
            if response is None or response == CHOOSE or response == "":
                fb = Feedback(None, "Pick one of the choices first.")
            elif response not in self.choices:
                fb = Feedback(None, f"{response!r} is not one of the choices.")
            elif response == self.answer:
                fb = Feedback(True, "Right.")
            else:
                fb = Feedback(False, "Not this one." + (f" Hint: {self.hint}" if self.hint
                                                         else ""))
            self.last = fb
            return fb
        unit = f" {self.unit}" if self.unit else ""
        if response is None or (isinstance(response, str) and not response.strip()):
            fb = Feedback(None, "Type a number first" + (f" (unit: {self.unit})" if self.unit
                                                           else "") + ", then press Enter or "
                                "Check.")
            self.last = fb
            return fb
        x = parse_number(response, self.unit)
        if x is None:
            fb = Feedback(None, f"{str(response).strip()!r} is not a number: type a number "
                                "only" + (f" (unit: {self.unit})" if self.unit else "")
                                + ", for example 12.5 or 1,250.")
        elif abs(x - self.answer) <= self.tolerance * abs(self.answer):
            fb = Feedback(True, f"Right: {_show(x)}{unit} (the engine gives "
                                f"{_show(self.answer)}{unit}; {self.tolerance_text()} "
                                "counts as right).")
        else:
            side = "high" if x > self.answer else "low"
            fb = Feedback(False, f"Not yet: {_show(x)}{unit} is too {side} (more than "
                                 f"{self.tolerance_text()} off)."
                                 + (f" Hint: {self.hint}" if self.hint else ""))
        self.last = fb
        return fb

    # --- the widget
    def _build(self):
        lab = f"<b>{html.escape(self.label)}.</b> " if self.label else ""
        self.prompt_html = widgets.HTML(f"<div style='font:14px sans-serif;max-width:820px'>"
                                        f"{lab}{html.escape(self.prompt)}</div>")
        self.feedback = widgets.HTML()
        self.button = widgets.Button(description="Check", layout=widgets.Layout(width="80px"))
        if self.is_choice:
            self.entry = widgets.Dropdown(options=[CHOOSE] + self.choices, value=CHOOSE,
                                          layout=widgets.Layout(width="auto"))
            row = [self.entry, self.button]
        else:
            self.entry = widgets.Text(placeholder="a number", continuous_update=False,
                                      layout=widgets.Layout(width="150px"))
            self.entry.observe(lambda change: self._checked(), names="value")
            note = f"{html.escape(self.unit)} <span style='color:#666'>" \
                   f"({self.tolerance_text()})</span>"
            row = [self.entry, widgets.HTML(note), self.button]
        self.button.on_click(lambda b: self._checked())
        return widgets.VBox([self.prompt_html,
                             widgets.HBox(row, layout=widgets.Layout(align_items="center")),
                             self.feedback],
                            layout=widgets.Layout(margin="0 0 8px 0"))

    def _checked(self):
        fb = self.check(self.entry.value)
        self.feedback.value = fb.html()
        if self.on_checked is not None:
            self.on_checked()

    on_checked = None

    @property
    def widget(self):
        if self._widget is None:
            self._widget = self._build()
        return self._widget

    def static_text(self):
        """The question as plain text (no answer)."""
        lab = f"{self.label}. " if self.label else ""
        if self.is_choice:
            return f"{lab}{self.prompt}\n    choices: " + " | ".join(self.choices)
        return f"{lab}{self.prompt}  [{self.unit_text()}, {self.tolerance_text()}]"


_FALLBACK = ("Self-check questions: run the notebook (Run ▸ Run All Cells) or open it in "
             "Voilà to type your answers and have them checked.")


class Quiz:
    """A list of :class:`Question` with a heading and a running score.

    Display it (the last line of a cell): a live widget when the notebook runs; a notebook
    opened without running shows the questions as text instead (``_repr_mimebundle_``).
    """

    def __init__(self, questions, title="Check your answers"):
        self.questions = list(questions)
        if not self.questions:
            raise ValueError("a quiz needs at least one question")
        self.title = title
        self._widget = None

    def answers(self):
        """{label: answer} (for the teacher notes and the tests)."""
        return {q.label or str(i + 1): q.answer for i, q in enumerate(self.questions)}

    def __getitem__(self, label):
        for q in self.questions:
            if q.label == label:
                return q
        raise KeyError(label)

    def score(self):
        """(right, total) over the questions answered so far."""
        return sum(1 for q in self.questions if q.last is not None and q.last.ok), \
            len(self.questions)

    def _score_text(self):
        right, total = self.score()
        return f"<div style='font:13px sans-serif;color:#333'>Right so far: {right} of " \
               f"{total}.</div>"

    @property
    def widget(self):
        if self._widget is None:
            head = widgets.HTML(
                f"<div style='font:bold 15px sans-serif;margin:4px 0'>"
                f"{html.escape(self.title)}</div><div style='font:13px sans-serif;"
                "color:#333;max-width:820px;margin-bottom:6px'>Type a number in the unit shown "
                "and press Enter or Check, or pick a choice. A number counts as right within "
                "the tolerance beside its box (relative: ± per cent of the answer).</div>")
            self._score = widgets.HTML(self._score_text())
            for q in self.questions:
                q.on_checked = self._rescored
            self._widget = widgets.VBox([head] + [q.widget for q in self.questions]
                                        + [self._score])
            self._widget.add_class("ls-quiz")
        return self._widget

    def _rescored(self):
        self._score.value = self._score_text()

    def static_text(self):
        return "\n".join([f"{self.title}. {_FALLBACK}", ""]
                         + [q.static_text() for q in self.questions])

    def static_html(self):
        items = []
        for q in self.questions:
            how = ("choose: " + " · ".join(html.escape(c) for c in q.choices)) if q.is_choice \
                else f"{html.escape(q.unit_text())}, {q.tolerance_text()}"
            lab = f"<b>{html.escape(q.label)}.</b> " if q.label else ""
            items.append(f"<li style='margin:3px 0'>{lab}{html.escape(q.prompt)} "
                         f"<span style='color:#555'>({how})</span></li>")
        return (f"<div style='font:14px sans-serif;max-width:820px'>"
                f"<div style='font-weight:bold'>{html.escape(self.title)}</div>"
                f"<div style='background:#fff3cd;border:1px solid #d39e00;padding:3px 8px;"
                f"margin:4px 0'>{html.escape(_FALLBACK)}</div>"
                f"<ul style='list-style:none;padding-left:0'>{''.join(items)}</ul></div>")

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        data = dict(self.widget._repr_mimebundle_())
        data["text/plain"] = self.static_text()
        data["text/html"] = self.static_html()
        return data
