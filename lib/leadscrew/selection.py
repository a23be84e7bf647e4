"""Catalogue selection: every candidate screw through every check of the sizing report, at once.

A *candidate* is one catalogue screw (with its nut option) on one end-support choice and one
pair of spans. :func:`screen` computes, with numpy arrays over all candidates, the same checks
as :func:`leadscrew.sizing.size_axis` — buckling, root section, critical speed, DN limit,
static safety, life, preload, nut rating, backlash, accuracy, and the motor's peak and RMS
torque, speed, inertia ratio and resolution when the case has a motor — and ranks them.

The duty cycle (phase forces, times, distances, peak force, equivalent load) does not depend on
the screw: it comes once from :func:`leadscrew.motion.phases`. Everything that does depends on
the screw is array arithmetic through the engine's own functions and kernels
(:func:`~leadscrew.thrust.buckling_load_article`, :func:`~leadscrew.speed.dn_speed_limit`,
:func:`~leadscrew.life.life_revolutions`, the drive's per-phase torque kernel ...), so a
candidate's margins equal those of its own :func:`~leadscrew.sizing.size_axis` report
(``tests/test_selection.py`` checks sampled candidates to 1e-9).

The candidates of the catalogue screen (``screws`` not given) are built as follows:

* **The case's own screw** — the catalogue entry whose designation equals that of the axis'
  ``[screw]`` — is the case's screw itself, with every override of the case file (length,
  inertia, efficiency, material, DN limit, accuracy class, preload ...), so that its candidate
  gives exactly the numbers of ``python -m leadscrew report``.
* **Every other candidate** is the catalogue entry (:func:`leadscrew.cases.catalogue`) with
  length ``[selection] length``, else the longer of the installation's buckling length and
  speed span; material and (ball nuts) DN value of the ``[selection]``; efficiency from the
  lead angle and friction; and, with no inertia in the catalogue, the inertia of a solid
  cylinder of the nominal diameter over that length in the selection's material
  (:func:`leadscrew.drive.screw_inertia`). Nothing of the case's ``[screw]`` carries over to
  other screws.

    >>> from leadscrew.cases import load_case, example_cases
    >>> case = load_case([p for p in example_cases() if p.name == "thk_transfer.toml"][0])
    >>> result = screen(case.axis())
    >>> result.count > 50 and result.passed_count > 0
    True
"""

import functools
from dataclasses import dataclass, field, replace

import numpy as np

from .catalogue import catalogue
from .errors import InputError
from .evaluations import Candidates, CandidateValues, grid_blocks
from .inputs import Installation
from .model import CHECK_DECLARATIONS, declare
from .motion import phases
from .supports import end_fixity_factor, end_supports
from .units import unit_system

__all__ = ["CHECKS", "CHECK_NAMES", "BELOW_MINIMUM", "check_name", "SelectionResult", "screen",
           "catalogue_candidates", "candidate_table"]

#: The checks of the screen, in the order of :func:`leadscrew.sizing.size_axis` (a ball screw
#: has dn_limit ... preload, a thread nut_rating in their place), with their sense: every
#: check the report declares (sizing.CHECK_DECLARATIONS) that has a limit to screen against
#: (the brake torque to hold is information, not a check of the screen).
CHECKS = tuple((key, sense) for key, _, sense in CHECK_DECLARATIONS if key != "holding")
_KEYS = tuple(k for k, _ in CHECKS)
#: The human name of each check, as the sizing report names it: the ranking, its tables and
#: the views show these, never the keys.
CHECK_NAMES = {key: name for key, name, _ in CHECK_DECLARATIONS}
_NAMES = tuple(CHECK_NAMES[k] for k in _KEYS)
#: what a candidate that passes every check, but by less than the minimum margin, is called
BELOW_MINIMUM = "below the minimum margin"
#: rows of the margin table reduced at a time (SelectionResult._governing): small enough to
#: stay in the cache
_BLOCK = 4096
#: candidates the screen evaluates at a time (screen's ``chunk``), arrays of at most 8 MB: a
#: grid up to that size at once, the fastest (each block's values are copied into the grid's);
#: a larger one in blocks, whose temporaries the allocator reuses instead of mapping fresh
#: memory for each (5·10^6 candidates: at once 0.5-3.2 s, in blocks 0.44-1.1 s, measured)
CHUNK = 2 ** 20
#: a candidate set this small is sorted outright (_smallest)
_SORT_OUTRIGHT = 4096


def check_name(key):
    """The human name of check ``key`` ('dn_limit' -> 'ball nut DN limit'); other text as
    given ('catalogue length')."""
    return CHECK_NAMES.get(key, key)


def _with_case_screw(screws, own):
    """The catalogue screws with the case's own screw, overrides and all, in place of the
    catalogue entry of the same designation."""
    if own is None:
        return screws
    return tuple(own if s.designation == own.designation else s for s in screws)



def catalogue_candidates(selection, length):
    """Screws and their catalogue length limits for an axis' [selection] settings.

    Returns ``(screws, max_lengths)``: a tuple of :class:`~leadscrew.sizing.Screw` of
    ``length`` [m] (material and DN value from the selection) and an array of the longest shaft
    each maker lists (NaN: not listed). The same settings give the same (immutable) screws, so
    they are built once: a view that screens again on every slider move reuses them.
    """
    try:
        hash(selection)
    except TypeError:                       # a hand-made Selection holding a list
        return _catalogue_candidates.__wrapped__(selection, float(length))
    screws, limits = _catalogue_candidates(selection, float(length))
    return screws, limits.copy()


@functools.lru_cache(maxsize=32)
def _catalogue_candidates(selection, length):
    screws, limits = [], []
    for e in catalogue(selection.nut_materials, selection.friction):
        if e.kind not in selection.kinds:
            continue
        if selection.designations and not any(d.lower() in e.designation.lower()
                                               for d in selection.designations):
            continue
        extra = {"material": selection.material}
        if e.kind == "ball":
            extra["dn_limit"] = selection.dn_limit
        screws.append(e.screw(length, **extra))
        limits.append(np.nan if e.max_length is None else e.max_length)
    return tuple(screws), np.array(limits, dtype=float)


#: what rejects a candidate whose spans cannot hold the nut's travel (sizing.check_spans)
SPANS_SHORT = "span shorter than the nut's travel"


def _spans_hold(stroke, screws, screw_index, buckling_length, speed_span):
    """Per candidate: the buckling length at least the stroke, the speed span at least the
    stroke plus the screw's thread-nut length (:func:`leadscrew.sizing.check_spans`)."""
    nut = np.array([0.0 if s.nut_length is None else s.nut_length for s in screws])
    tol = 1 - 1e-12
    return ((np.asarray(buckling_length) >= stroke * tol)
            & (np.asarray(speed_span) >= (stroke + nut[np.asarray(screw_index)]) * tol))


@dataclass
class SelectionResult:
    """The screened candidates: margins of every check, the governing check, pass or fail.

    Arrays run over candidates. ``margins[:, j]`` is the margin of check ``CHECKS[j]`` (NaN
    where the check does not apply to that candidate); a screen's table is built when first
    asked for (:class:`_MarginTable`). ``governing`` indexes ``CHECKS``.
    """

    name: str
    screws: tuple
    screw_index: np.ndarray
    buckling_supports: np.ndarray
    speed_supports: np.ndarray
    buckling_length: np.ndarray
    speed_span: np.ndarray
    margins: np.ndarray
    values: dict = field(default_factory=dict)   # key -> array, SI
    length_ok: np.ndarray = None
    installation: Installation = None
    axis_case: object = None
    #: the stroke and both spans fit on the candidate's screw (else it fails, and its report
    #: is refused: sizing.check_fits)
    fits: np.ndarray = None
    #: the least governing margin a candidate must have to pass (a fraction, >= 0); None: the
    #: axis' ``[selection] min_margin`` (0 without an axis case)
    min_margin: float = None

    def __post_init__(self):
        if isinstance(self.margins, _MarginTable):
            self._margin_table = self.margins      # the table is built when first asked for
            del self.margins

    def __getattr__(self, name):
        # only for an attribute not found: the margin table of a screen, on first use
        if name == "margins" and "_margin_table" in self.__dict__:
            self.margins = self.__dict__.pop("_margin_table").dense()
            return self.margins
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    @property
    def count(self):
        return int(self.screw_index.size)

    @property
    def required_margin(self):
        """The minimum governing margin in force: :attr:`min_margin`, else the axis'
        ``[selection] min_margin``, else 0."""
        if self.min_margin is not None:
            return float(self.min_margin)
        sel = getattr(self.axis_case, "selection", None)
        return float(getattr(sel, "min_margin", 0.0) or 0.0)

    @property
    def screw_count(self):
        """How many screws were screened (each on every mounting)."""
        return int(np.unique(self.screw_index).size)

    @property
    def passed_screws(self):
        """How many screws pass on at least one mounting (the rows of the ranking that
        pass)."""
        return int(np.unique(self.screw_index[self.passed]).size)

    # computed once per result (the margins do not change after the screen)
    @functools.cached_property
    def _governing(self):
        """(governing check index, its margin) per candidate: the least margin, NaN (a check
        that does not apply) counted as +inf, the first check on a tie
        (:func:`_least_margin`). Worked out in blocks of rows, so no copy of the whole margin
        table is made (at 10^6 candidates a copy costs more than the reduction). The screen
        works it out block by block as it goes and gives it to its result."""
        M = np.asarray(self.margins, dtype=float)
        n = M.shape[0]
        arg = np.zeros(n, np.intp)
        best = np.full(n, np.inf)
        if M.ndim == 2 and M.shape[1]:
            for i in range(0, n, _BLOCK):
                _least_margin(enumerate(M[i:i + _BLOCK].T), arg[i:i + _BLOCK],
                              best[i:i + _BLOCK])
        return arg, best

    @property
    def governing(self):
        return self._governing[0]

    @property
    def governing_margin(self):
        return self._governing[1]

    def _buildable(self, index=None):
        """The screw is listed that long and the axis fits on it (per candidate, or for the
        candidates ``index``)."""
        ok = np.ones(self.count if index is None else len(index), bool)
        if self.length_ok is not None:
            ok &= self.length_ok if index is None else self.length_ok[index]
        if self.fits is not None:
            ok &= self.fits if index is None else self.fits[index]
        return ok

    @property
    def passed(self):
        """Per candidate: every check passes with at least :attr:`required_margin` to spare,
        the screw is listed that long and the axis fits on it."""
        return (self.governing_margin >= self.required_margin) & self._buildable()

    @property
    def below_minimum(self):
        """Per candidate: every check passes, but the governing margin is below
        :attr:`required_margin` (not a pass: :data:`BELOW_MINIMUM`)."""
        gm = self.governing_margin
        return (gm >= 0) & (gm < self.required_margin) & self._buildable()

    @property
    def passed_count(self):
        return int(self.passed.sum())

    @property
    def governing_names(self):
        """Per candidate: the human name of its governing check (:data:`CHECK_NAMES`)."""
        return np.array(_NAMES, dtype=object)[self.governing]

    def status(self):
        """Per candidate: 'pass', :data:`BELOW_MINIMUM` or 'fail'."""
        return np.where(self.passed, "pass", np.where(self.below_minimum, BELOW_MINIMUM,
                                                      "fail")).astype(object)

    def rejected_by(self, index=None):
        """Per candidate: what rejects it, or '' when it passes: its least-margin failing check
        by name ('ball nut DN limit', :data:`CHECK_NAMES`), 'catalogue length' when the screw is
        longer than the maker lists, 'screw too short' when the stroke or a span does not fit
        on it, :data:`SPANS_SHORT` when a span cannot hold the nut's travel,
        :data:`BELOW_MINIMUM` when every check passes by less than
        :attr:`required_margin`. ``index`` (candidate indices): for those candidates only,
        in that order (the same as ``rejected_by()[index]``)."""
        idx = np.arange(self.count) if index is None else np.asarray(index, dtype=np.intp)
        gm = self.governing_margin[idx]
        names = np.array(_NAMES, dtype=object)[self.governing[idx]]
        out = np.where(gm < 0, names, "").astype(object)
        if self.length_ok is not None:
            out = np.where(~self.length_ok[idx] & (out == ""), "catalogue length", out)
        if self.fits is not None:
            short = np.ones(len(idx), bool)       # the screw is too short: said first
            if self.axis_case is not None:
                stroke = self.axis_case.profile.stroke
                length = np.array([s.length for s in self.screws])[self.screw_index[idx]]
                longest = length * (1 + 1e-12)
                short = ((stroke > longest) | (self.buckling_length[idx] > longest)
                         | (self.speed_span[idx] > longest))
            out = np.where(~self.fits[idx], np.where(short, "screw too short", SPANS_SHORT),
                           out)
        below = (gm >= 0) & (gm < self.required_margin) & self._buildable(idx)
        out = np.where(below, BELOW_MINIMUM, out)
        return out

    def candidate(self, i):
        """``(screw, installation)`` of candidate ``i``, to run through
        :func:`~leadscrew.sizing.size_axis`."""
        s = self.screws[int(self.screw_index[i])]
        inst = replace(self.installation, buckling_supports=str(self.buckling_supports[i]),
                       speed_supports=str(self.speed_supports[i]),
                       buckling_length=float(self.buckling_length[i]),
                       speed_span=float(self.speed_span[i]))
        return s, inst

    def report(self, i):
        """The full :class:`~leadscrew.sizing.SizingReport` of candidate ``i``."""
        ax = self.axis_case
        s, inst = self.candidate(i)
        return ax.design._replace(screw=s, installation=inst).size(s.designation)

    def _tier(self):
        """0 pass, 1 below the minimum margin, 2 fail (per candidate, int8)."""
        gm, ok = self.governing_margin, self._buildable()
        tier = np.full(self.count, 2, dtype=np.int8)
        tier -= (gm >= 0) & ok                    # every check passes: 1 ...
        tier -= (gm >= self.required_margin) & ok     # ... with the margin too: 0 (>= 0)
        return tier

    def _designation_rank(self):
        """Per screw: the rank of its designation in alphabetical order."""
        names = np.array([s.designation for s in self.screws], dtype=str)
        return np.unique(names, return_inverse=True)[1].reshape(-1)

    def best_mountings(self):
        """The candidate index of each screw's best mounting (its support pair and spans), in
        the order of :attr:`screws`: a passing mounting before one below the minimum margin
        before a failing one, then the largest governing margin, then the first screened."""
        n = self.count
        s = np.asarray(self.screw_index, dtype=np.intp)
        if n == 0:
            return np.zeros(0, np.intp)
        tier = self._tier()
        gm = self.governing_margin
        if np.all(s[1:] >= s[:-1]):
            # the screen's grid: each screw's candidates in one run of rows
            start = np.flatnonzero(np.r_[True, s[1:] != s[:-1]])
            keep = tier == np.repeat(np.minimum.reduceat(tier, start), np.diff(np.r_[start, n]))
            g = np.where(keep, gm, -np.inf)
            best = np.maximum.reduceat(g, start)
            keep &= gm == np.repeat(best, np.diff(np.r_[start, n]))
            hit = np.flatnonzero(keep)
            sh = s[hit]
            return hit[np.r_[True, sh[1:] != sh[:-1]]] if hit.size else hit
        n_screws = int(s.max()) + 1
        best_tier = np.full(n_screws, 3, dtype=tier.dtype)
        np.minimum.at(best_tier, s, tier)
        keep = tier == best_tier[s]
        best_gm = np.full(n_screws, -np.inf)
        np.maximum.at(best_gm, s[keep], gm[keep])
        keep &= gm == best_gm[s]
        first = np.full(n_screws, n, dtype=np.intp)
        np.minimum.at(first, s[keep], np.flatnonzero(keep))
        return first[first < n]

    def order(self, unique=True, top=None):
        """The ranking, as candidate indices.

        Passing candidates first, smallest screw first (nominal diameter), the larger governing
        margin breaking ties; then the others, nearest to passing first (the largest governing
        margin). Equal keys go by designation, then by the order screened, so the ranking is
        the same on every run.

        ``unique`` (the default): each screw once, on its best mounting
        (:meth:`best_mountings`); ``unique=False``: every candidate, each screw on every
        mounting screened. ``top``: the first ``top`` of the ranking only (the same as
        ``order()[:top]``, without sorting the rest).
        """
        if top is not None:
            top = max(int(top), 0)
        cand = self.best_mountings() if unique else np.arange(self.count)
        passed = self.passed[cand]
        s = np.asarray(self.screw_index, dtype=np.intp)
        d = np.array([sc.nominal_diameter for sc in self.screws], dtype=float)
        name = self._designation_rank()
        gm = self.governing_margin

        def neg_margin(i):
            return -gm[i]

        def diameter(i):
            return d[s[i]]

        def designation(i):
            return name[s[i]]

        def screened(i):
            return i

        head = _smallest(cand[passed], (diameter, neg_margin, designation, screened), top)
        rest = None if top is None else top - head.size
        tail = _smallest(cand[~passed], (neg_margin, designation, screened), rest)
        return np.concatenate([head, tail]).astype(np.intp, copy=False)

    def to_frame(self, units="metric", unique=True, top=None):
        """Ranked table of the candidates (see :meth:`order`; ``unique``: each screw once on
        its best mounting), shown in ``units``. The checks are named as the sizing report
        names them (:data:`CHECK_NAMES`). ``top``: the first ``top`` rows only, the same as
        ``to_frame(...).head(top)`` but built from those rows alone (at 10^6 candidates
        the whole table costs about a second, the first rows milliseconds)."""
        import pandas as pd
        us = unit_system(units)
        idx = self.order(unique, top)
        s = self.screw_index[idx]
        sc = self.screws
        gov = np.array(_NAMES, dtype=object)[self.governing[idx]]
        L = us.label("length")
        columns = {
            "designation": [sc[j].designation for j in s],
            "kind": [sc[j].kind for j in s],
            f"lead [{L}]": [us.to_display(sc[j].lead, "length") for j in s],
            "buckling supports": self.buckling_supports[idx],
            "speed supports": self.speed_supports[idx],
            f"buckling length [{L}]": us.to_display(self.buckling_length[idx], "length"),
            f"speed span [{L}]": us.to_display(self.speed_span[idx], "length"),
            "governing": gov,
            "margin": self.governing_margin[idx],
            "passed": self.passed[idx] if idx.size else np.zeros(0, bool),
            "rejected by": self.rejected_by(idx),
        }
        for key, kind, label in (("max_screw_speed", "speed", "screw speed"),
                                 ("life_hours", "hours", "life"),
                                 ("rms_torque", "torque", "RMS torque")):
            if key in self.values:
                columns[f"{label} [{us.label(kind)}]"] = us.to_display(
                    self._values_at(key, idx), kind)
        return pd.DataFrame(columns, index=pd.RangeIndex(1, idx.size + 1, name="rank"))

    def _values_at(self, key, idx):
        """The values of quantity ``key`` for the candidates ``idx`` (a screen's values are
        read from their compact form, not expanded to every candidate)."""
        if hasattr(self.values, "at"):
            return self.values.at(key, idx)
        return np.asarray(self.values[key])[idx]

    def summary(self, unique=True):
        """The line that heads a ranking (``python -m leadscrew select`` and notebook 07 show
        the same): how many candidates were screened and pass, how many screws that is, the
        minimum margin in force and how many fall below it (``unique``: the ranking lists each
        screw once, else every mounting)."""
        need = self.required_margin
        text = f"{self.count} candidates screened, {self.passed_count} pass"
        if need > 0:
            text += f" with a margin of at least {100 * need:+.1f} %"
        text += (f" ({self.passed_screws} of {self.screw_count} screws, "
                 + ("each ranked once on its best mounting)" if unique else
                    "each on every mounting screened)"))
        below = int(self.below_minimum.sum())
        if need > 0 and below:
            text += f"; {below} {BELOW_MINIMUM}"
        return text

    def rejections(self, unique=False):
        """How many candidates each check rejects (``unique``: how many screws, each judged
        on its best mounting), the most first; equal counts by name."""
        import pandas as pd
        r = self.rejected_by(self.best_mountings() if unique else None)
        names, counts = np.unique(r[r != ""].astype(str), return_counts=True)
        first = np.lexsort((names, -counts))
        counts = pd.Series(counts[first], index=pd.Index(names[first], dtype=object))
        return counts.rename_axis("rejected by").rename("screws" if unique else "candidates")

    def by_screw(self, units="metric"):
        """One row per screw: its best mounting (:meth:`to_frame` with ``unique=True``)."""
        return self.to_frame(units, unique=True).reset_index(drop=True)

    def _repr_html_(self):
        return self.to_frame(top=20).to_html(float_format=lambda x: f"{x:.4g}")


class _MarginTable:
    """The screen's margins as it keeps them: each check's margins over the grid in compact
    form (:class:`~leadscrew.evaluations.CandidateValues`: a check of the screw alone is one
    value per screw). :meth:`dense` is the (candidates, checks) table of
    :attr:`SelectionResult.margins`, built only when that is first asked for: the ranking,
    its tables and the views never need it, and at 10^6 candidates it is 145 MB to write."""

    def __init__(self, checked):
        self.checked = checked

    def dense(self):
        return self.checked.table(_KEYS)


def _smallest(cand, keys, k=None):
    """The candidates ``cand`` sorted by ``keys`` (functions of candidate indices giving one
    sort key each, the first the primary; the last must tell every candidate apart), the
    first ``k`` only (None: all). For ``k`` much smaller than the set, the ``k`` smallest are
    picked out by partitioning on one key after another, and only they are sorted: the
    result is that of the full sort, cut at ``k``."""
    cand = np.asarray(cand, dtype=np.intp)
    if k is not None and k <= 0:
        return cand[:0]
    if k is not None and cand.size > max(k, _SORT_OUTRIGHT):
        cand = _pick_smallest(cand, keys, k)
    out = cand[np.lexsort(tuple(f(cand) for f in reversed(keys)))]
    return out if k is None else out[:k]


def _pick_smallest(cand, keys, k):
    """The ``k`` smallest of ``cand`` by ``keys``, in no particular order."""
    if cand.size <= k:
        return cand
    key = keys[0](cand)
    kth = np.partition(key, k - 1)[k - 1]
    below, tied = cand[key < kth], cand[key == kth]
    need = k - below.size
    if tied.size > need:
        tied = _pick_smallest(tied, keys[1:], need)
    return np.concatenate([below, tied])


def _least_margin(checked, arg, best):
    """The governing check of candidates, from ``checked`` (pairs of a check's index and its
    margins, arrays that broadcast to the candidates' shape, in the checks' order): its index
    into ``arg`` and its margin into ``best`` (arrays of the candidates' shape, filled in
    place). The least margin; NaN (a check that does not apply) never governs, a candidate
    without any has index 0 and margin +inf; of equal margins the first check.

    The checks of one compact shape (those of the screw alone: one margin per screw) are
    reduced among themselves first, at that shape, and only their least margin is taken
    over every candidate."""
    arg[...] = 0
    best[...] = np.inf
    by_shape = {}
    for j, m in checked:
        m = np.asarray(m, float)
        by_shape.setdefault(m.shape, []).append((j, m))
    less = np.empty(best.shape, bool)
    for j, m in by_shape.pop(best.shape, ()):     # in the checks' order: less is enough
        np.less(m, best, out=less)
        np.copyto(best, m, where=less)
        np.copyto(arg, j, where=less)
    for shape, group in by_shape.items():
        a, b = np.zeros(shape, np.intp), np.full(shape, np.inf)
        for j, m in group:
            _take_less(a, b, j, m)
        _take_less(arg, best, a, b)


def _take_less(arg, best, index, margin):
    """Where (``margin``, ``index``) is less than (``best``, ``arg``) — a smaller margin, or
    the same from an earlier check — take it (in place; a NaN margin is never less)."""
    less = margin < best
    less |= (margin == best) & (index < arg)
    np.copyto(best, margin, where=less)
    np.copyto(arg, index, where=less)


def _evaluate(design, table, screws, supports, spans, chunk):
    """The declared sizing over the grid ``screws`` × (``supports`` × ``spans``), in blocks of
    at most ``chunk`` candidates (None: at once, :func:`~leadscrew.evaluations.grid_blocks`).

    Returns ``(checked, values, governing)``: the margins of each check some candidate has
    and the quantities, both over the grid in compact form
    (:class:`~leadscrew.evaluations.CandidateValues`), and the governing check and margin per
    candidate (:func:`_least_margin`, worked out on each block's margins as they come). Each
    candidate's numbers are the same, whatever the blocks: every operation of the
    declaration is element by element over candidates."""
    shape = (len(screws), len(supports) * len(spans))
    arg, best = np.empty(shape, np.intp), np.empty(shape)
    checked, values = CandidateValues(shape), CandidateValues(shape)
    blocks = grid_blocks(*shape, chunk)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for k, block in enumerate(blocks):
            evaluation = Candidates(design, table, screws, supports, spans, _KEYS, block)
            declare(evaluation)
            values.take(k, block, evaluation.values)
            checked.take(k, block, evaluation.checked)
            mine = evaluation.checked                 # the block's margins, compact
            _least_margin([(j, dict.__getitem__(mine, key)) for j, key in enumerate(_KEYS)
                           if key in mine], arg[block], best[block])
    values.finish(blocks)
    checked.finish(blocks)
    return checked, values, (arg.reshape(-1), best.reshape(-1))


def screen(axis_case, screws=None, *, supports=None, spans=None, max_lengths=None, name=None,
           chunk=CHUNK):
    """Screen candidate screws for an axis, vectorized over every candidate.

    Parameters
    ----------
    axis_case : leadscrew.cases.AxisCase
        The axis, profile, installation, motor and requirements
    screws : sequence of Screw, optional
        Default: the catalogue screws of the axis' [selection] (:func:`catalogue_candidates`),
        the case's own screw in place of its catalogue entry (see the module's docstring)
    supports : sequence of (str, str), optional
        (buckling supports, speed supports) choices; default the selection's, else the
        installation's pair
    spans : sequence of (float, float), optional
        (buckling length, speed span) pairs [m]; default the installation's
    max_lengths : array, optional
        Longest catalogue shaft of each screw [m] (NaN: not listed)
    chunk : int or None, optional
        Candidates evaluated at a time (default :data:`CHUNK`; None: all at once). The
        results are the same whatever the chunk; a large grid is faster in chunks.

    Returns
    -------
    SelectionResult
        ``count`` = len(screws) × len(supports) × len(spans) candidates
    """
    ax = axis_case
    inst = ax.installation
    if screws is None:
        length = ax.selection.length or max(inst.buckling_length, inst.speed_span)
        screws, max_lengths = catalogue_candidates(ax.selection, length)
        screws = _with_case_screw(screws, ax.screw)
    screws = tuple(screws)
    if not screws:
        raise InputError("screws", "none", "must hold at least one screw (check the "
                         "[selection] kinds and designations)")
    if supports is None:
        supports = ax.selection.supports or ((inst.buckling_supports, inst.speed_supports),)
    supports = tuple((end_supports(b), end_supports(v)) for b, v in supports)
    conv = inst.convention_used
    for b_, v_ in supports:       # a choice the convention has no factor for: say so first
        end_fixity_factor(b_, "buckling", conv)
        end_fixity_factor(v_, "critical_speed", conv)
    if spans is None:
        spans = ((inst.buckling_length, inst.speed_span),)
    spans = np.asarray(spans, dtype=float).reshape(-1, 2)
    checked, values, governing = _evaluate(ax.design, phases(ax.axis, ax.profile), screws,
                                           supports, spans, chunk)
    # per candidate: its screw, its supports (shared strings, no copy of the text per
    # candidate) and spans, as the grid's rows (screws) by columns (pair, spans)
    n_mountings = len(supports) * len(spans)
    si = np.repeat(np.arange(len(screws)), n_mountings)
    b_sup, v_sup = (np.tile(np.repeat(np.array([p[j] for p in supports], dtype=object),
                                      len(spans)), len(screws)) for j in (0, 1))
    Lb, Ls = (np.tile(spans[:, j], len(supports) * len(screws)) for j in (0, 1))

    lengths = np.array([s.length for s in screws])
    length_ok = None
    if max_lengths is not None:
        lim = np.asarray(max_lengths, float)
        length_ok = np.repeat(np.isnan(lim) | (lengths <= lim + 1e-12), n_mountings)
    # the axis must fit on the screw (sizing.check_fits, which the report raises)
    tol = 1 + 1e-12
    longest = lengths[:, None] * tol
    fits = ((ax.profile.stroke <= longest) & (Lb[None, :n_mountings] <= longest)
            & (Ls[None, :n_mountings] <= longest)).reshape(-1)
    # and the spans hold the nut's travel (sizing.check_spans, which the report raises)
    fits &= _spans_hold(ax.profile.stroke, screws, si, Lb, Ls)
    result = SelectionResult(name or ax.name, screws, si, b_sup, v_sup,
                             Lb, Ls, _MarginTable(checked), values, length_ok, inst, ax, fits)
    result.__dict__["_governing"] = governing     # the cached property, worked out above
    return result


def candidate_table(axis_case, top=None, units="metric", show_all=False, unique=True,
                    min_margin=None):
    """The ranked candidates of an axis as ``python -m leadscrew select`` lists them.

    Returns ``(result, table)``: the :class:`SelectionResult` and the first ``top`` rows
    (default the axis' [selection] top) of :meth:`SelectionResult.to_frame` in ``units``, the
    passing candidates only unless ``show_all``, without the 'passed' column. ``unique`` (the
    default): each screw once, on its best mounting; ``unique=False``: every mounting.
    ``min_margin`` (a fraction) overrides the axis' ``[selection] min_margin``. The Excel export
    writes the same table to its Candidates sheet.

    >>> from leadscrew.cases import load_case, example_cases
    >>> case = load_case([p for p in example_cases() if p.name == "thk_transfer.toml"][0])
    >>> result, table = candidate_table(case.axis(), top=3)
    >>> len(table), "passed" in table.columns, table.index.name
    (3, False, 'rank')
    >>> table["designation"].is_unique
    True
    """
    if min_margin is not None:
        axis_case = replace(axis_case, selection=replace(axis_case.selection,
                                                         min_margin=min_margin))
    result = screen(axis_case)
    n = top if top is not None else axis_case.selection.top
    # the first n rows of the ranking are all it shows (passing candidates rank first)
    frame = result.to_frame(units, unique=unique, top=n)
    shown = frame if show_all else frame[frame["passed"]]
    return result, shown.drop(columns="passed").head(n)
