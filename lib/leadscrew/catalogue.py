"""The screw catalogues: every ball screw, Acme and trapezoidal thread the package lists.

:func:`catalogue` reads ``data/ball_screws.csv``, ``data/acme_threads.csv`` and
``data/trapezoidal_threads.csv`` into :class:`CatalogueEntry` rows, each with its source;
:func:`catalogue_screw` finds one by its designation (exactly, or the message lists the near
ones) and gives the :class:`~leadscrew.sizing.Screw` of a length.
"""

import difflib
import re
from dataclasses import dataclass

from . import units as U
from .data import table
from .errors import InputError
from .inputs import Screw
from .life import RATING_BASES
from .thrust import nut_materials

__all__ = ["THREAD_FRICTION", "CatalogueEntry", "catalogue", "catalogue_screws",
           "catalogue_screw"]


#: Thread friction of Acme and trapezoidal nuts on steel when nothing else is known (steel on
#: bronze, Shigley table 8-5: 0.15 is the mid value of the dry-to-lubricated range).
THREAD_FRICTION = 0.15
#: The article's reference screw for the nut-material ratings: 1-in Acme, 0.125-in lead.
_REF_MEAN_DIAMETER = (1.0 - 0.125 / 2) * U.inch


@dataclass(frozen=True)
class CatalogueEntry:
    """One catalogue screw before a length is chosen.

    ``spec`` holds the :class:`~leadscrew.sizing.Screw` fields in SI (no ``length``);
    ``max_length`` is the longest shaft the maker lists [m] (None: not listed); ``notes`` says
    what was estimated.
    """

    designation: str
    kind: str
    maker: str
    spec: dict
    max_length: float = None
    notes: tuple = ()
    source: str = ""

    def screw(self, length, **overrides):
        return Screw(designation=self.designation, kind=self.kind, length=length,
                     **{**self.spec, **overrides})


def _f(row, key, scale=1.0):
    v = (row.get(key) or "").strip()
    return float(v) * scale if v else None


def _grade(text):
    """Lead-accuracy (grade, standard) of a catalogue class: HIWIN 'T7' is ISO 3408 class 7;
    'T5/T7' offers both, the better (T5) is taken."""
    if not text:
        return None, None
    first = text.split("/")[0].strip()
    have = {(r["standard"], r["grade"]) for r in table("lead_accuracy")}
    for std, g in sorted(have):
        if g == first:
            return g, std
    for std, g in sorted(have):
        if g == first.lstrip("T") and std == "ISO 3408":
            return g, std
    return None, None


def catalogue(nut_materials_=None, friction=THREAD_FRICTION):
    """Every catalogue screw with enough data for the sizing checks, as :class:`CatalogueEntry`.

    Reads ``data/ball_screws.csv``, ``data/acme_threads.csv`` and
    ``data/trapezoidal_threads.csv``.

    Rules, so that every entry can go through every check of the sizing report:

    * A ball-screw row without a root diameter (buckling, root section and critical speed need
      it) or without a static rating (static safety) is **skipped**: the article's two unnamed
      1-in ball screws are.
    * A HIWIN row without a ball-centre diameter takes the nominal size of its code (R16 -> 16
      mm) as the ball-centre diameter for the DN limit: HIWIN quotes DN with that nominal
      diameter d0. The entry's ``notes`` say so.
    * A missing number of starts is taken as 1 (it enters no check).
    * The accuracy class 'T7' is ISO 3408 class 7, 'T5/T7' the better T5.
    * Each ball-screw row states the basis of its dynamic rating (``rating_basis``: '1e6 rev'
      or '1e6 in', from its catalogue); a row used for sizing without one is an error.
    * Acme (ASME B1.5, 2G minor diameter max as the root) and trapezoidal (ISO 2904) threads
      give one entry per nut material of ``data/nut_materials.csv`` (bronze, resin), with
      thread friction ``friction`` (default 0.15, steel on bronze, used for both materials) and
      an **estimated** nut rating: the article's rating on its 1-in, 0.125-in-lead reference
      screw scaled by the square of the mean diameter (the same bearing pressure over a nut
      whose length grows with the diameter). No maker's rating stands behind it: replace it
      with the nut maker's value (``nut_rating`` in the case file's [screw]).

    Parameters
    ----------
    nut_materials_ : sequence of str, optional
        Nut materials for the threads (default all of ``data/nut_materials.csv``)
    friction : float
        Thread friction of the Acme and trapezoidal nuts [-]
    """
    out = []
    for r in table("ball_screws"):
        root = _f(r, "root_mm", U.mm)
        C0 = _f(r, "static_N")
        if root is None or C0 is None:
            continue
        notes = []
        D = _f(r, "ball_center_mm", U.mm)
        if D is None:
            m = re.search(r"\bR(\d+)-", r["designation"])
            if not m:
                continue
            D = float(m.group(1)) * U.mm
            notes.append(f"ball-centre diameter taken as the nominal size {m.group(1)} mm")
        starts = r.get("starts") or ""
        if not starts:
            notes.append("starts not listed, taken as 1")
        grade, std = _grade(r.get("accuracy_class", ""))
        spec = dict(nominal_diameter=_f(r, "nominal_mm", U.mm), root_diameter=root,
                    lead=_f(r, "lead_mm", U.mm), starts=int(starts) if starts else 1,
                    ball_center_diameter=D, dynamic_rating=_f(r, "dynamic_N"),
                    static_rating=C0, accuracy_grade=grade, accuracy_standard=std)
        basis = (r.get("rating_basis") or "").strip()
        if not basis:
            raise InputError("rating_basis", f"{r['designation']} (blank)", "must be given "
                             "for a catalogue row used for sizing: one of "
                             + ", ".join(repr(b) for b in RATING_BASES))
        spec["rating_basis"] = basis
        out.append(CatalogueEntry(r["designation"], "ball", r["maker"], spec,
                                  _f(r, "max_length_mm", U.mm), tuple(notes), r["source"]))
    nuts = nut_materials()
    chosen = tuple(nuts) if nut_materials_ is None else tuple(nut_materials_)
    for kind in ("acme", "trapezoidal"):
        for r in table(f"{kind}_threads"):
            if kind == "acme":
                D, root = _f(r, "nominal_in", U.inch), _f(r, "minor_max_in", U.inch)
                lead, maker = _f(r, "lead_in", U.inch), "ASME B1.5 2G"
                d2 = _f(r, "pitch_max_in", U.inch)
            else:
                D, root = _f(r, "nominal_mm", U.mm), _f(r, "minor_mm", U.mm)
                lead, maker = _f(r, "lead_mm", U.mm), "ISO 2904"
                d2 = _f(r, "pitch_diameter_mm", U.mm)
            if None in (D, root, lead):
                continue
            dm = (D + root) / 2
            for nut in chosen:
                if nut not in nuts:
                    raise InputError("nut_material", nut, "must be one of "
                                     + ", ".join(repr(n) for n in nuts))
                rating = nuts[nut]["rating"] * (dm / _REF_MEAN_DIAMETER) ** 2
                spec = dict(nominal_diameter=D, root_diameter=root, lead=lead,
                            starts=int(r.get("starts") or 1), nut_rating=rating,
                            nut_material=nut, friction=friction, pitch_diameter=d2)
                note = (f"{nut} nut rating estimated from the article's 1-in reference screw "
                        f"x (d_m / 0.9375 in)^2")
                out.append(CatalogueEntry(f"{r['designation']} ({nut} nut)", kind, maker, spec,
                                          None, (note,), r["source"]))
    return tuple(out)


def catalogue_screws(length=1.0, kinds=None, nut_materials=None, friction=THREAD_FRICTION):
    """Catalogue screws as :class:`~leadscrew.sizing.Screw` objects of one ``length`` [m].

    See :func:`catalogue` for the rows that are skipped and the values that are estimated.

    >>> screws = catalogue_screws(1.0)
    >>> any(s.designation == "THK WTF2040-2" for s in screws)
    True
    """
    return tuple(e.screw(length) for e in catalogue(nut_materials, friction)
                 if kinds is None or e.kind in kinds)


def _norm(text):
    return re.sub(r"[\s_]+", "", text).lower()


_MAKER = re.compile(r"^[A-Z][A-Za-z]+\s+(?=\S*\d)")     # 'THK ', 'HIWIN ' before the code
_THREAD_CLASS = re.compile(r"-\d[GC]$")                  # Acme class of fit: '-2G', '-3C'


def _names(entry):
    """Every way a designation may be written exactly: as catalogued; a thread without its nut
    ('(bronze nut)') and without its class of fit ('-2G'); without the maker's name."""
    names = {entry.designation}
    if entry.kind != "ball":
        base = entry.designation.split(" (")[0]
        names |= {base, _THREAD_CLASS.sub("", base)}
    names |= {_MAKER.sub("", n) for n in names}
    return {_norm(n) for n in names}


def catalogue_screw(designation, length, nut_material=None, friction=THREAD_FRICTION):
    """The catalogue screw called ``designation``, of ``length`` [m].

    The designation must match exactly, up to spaces and case, the maker's name
    ('WTF2040-2' is 'THK WTF2040-2'), and, for a thread, the class of fit ('1-5 ACME' is
    '1-5 ACME-2G'); ``nut_material`` picks a thread's nut (default bronze). A designation that
    matches nothing is an error that names the nearest catalogue designations.
    """
    if not isinstance(designation, str) or not designation.strip():
        raise InputError("designation", designation, "must be a catalogue designation")
    entries = catalogue(None, friction)
    wanted = _norm(designation)
    nut = nut_material or "bronze"
    found = [e for e in entries if wanted in _names(e)]
    if any(e.kind != "ball" for e in found):
        found = [e for e in found if e.kind == "ball" or e.spec["nut_material"] == nut]
    if len(found) == 1:
        return found[0].screw(length)
    names = [e.designation for e in entries]
    if not found:
        close = difflib.get_close_matches(designation, names, n=3, cutoff=0.3)
        hint = ("did you mean " + " or ".join(repr(c) for c in close) + "? ") if close else ""
        raise InputError("designation", designation, f"is not in the catalogues; {hint}see "
                         "leadscrew.cases.catalogue() for the list")
    raise InputError("designation", designation, "matches several catalogue screws: "
                     + ", ".join(repr(e.designation) for e in found[:6]) + "; give one exactly")
