"""Accuracy and repeatability: lead-accuracy classes and a positioning-error budget.

*Accuracy* is the systematic error between where the axis is told to go and where it goes
(lead deviation, thermal growth, elastic deflection); it can be mapped and compensated.
*Repeatability* is the scatter about the mean of repeated approaches to one point: from one
direction (unidirectional) or from both (bidirectional, which adds the reversal value, mostly
backlash). The budget keeps the two apart, as the article insists.

All values in SI units.
"""

import functools
from dataclasses import dataclass

import numpy as np

from . import checks
from .data import material, table
from .errors import InputError, UnknownNameError
from .formula import absolute, formula, sumproduct
from .units import mm, um

__all__ = ["accuracy_classes", "accuracy_table", "lead_deviation", "travel_variation",
           "thermal_growth", "elastic_deflection", "ErrorBudget", "error_budget",
           "TRANSPORT_LENGTH", "BAND_TOLERANCE"]

#: Reference length of a transport class: ep = ℓu / 300 mm · v300p [m]
TRANSPORT_LENGTH = 300 * mm
#: A travel band (min, max] is taken as (min + tol, max + tol]: a travel typed as the band's
#: upper edge (400 mm) stays in that band whatever the last bit of its SI value, and the bands
#: still cover every travel exactly once [m]
BAND_TOLERANCE = 1e-12


@checks.guarded
def accuracy_classes():
    """Lead-accuracy classes from ``data/lead_accuracy.csv`` as ``{(standard, grade): rows}``.

    Each row has ``kind`` ('positioning': ep tabulated by useful travel; 'transport': ep grows
    with travel as v300·travel/300 mm), the travel band [m], ``ep`` and ``v300`` [m].
    """
    out = {}
    for r in table("lead_accuracy"):
        def num(key, scale):
            v = r.get(key, "")
            return float(v) * scale if v not in ("", None) else None
        v300 = num("v300_um", um)
        if v300 is None:
            v300 = num("per_length_um_per_300mm", um)
        out.setdefault((r["standard"], r["grade"]), []).append({
            "kind": r["kind"],
            "travel_min": num("travel_min_mm", mm) or 0.0,
            "travel_max": num("travel_max_mm", mm),
            "ep": num("ep_um", um),
            "vu": num("vu_um", um),
            "v300": v300,
            "source": r["source"],
        })
    return out


#: other spellings of the standards in ``data/lead_accuracy.csv``, by their lower-case form
#: (the standards' own names are here too, so that any case of them is accepted, as Excel's
#: text comparison does)
STANDARD_ALIASES = {"iso 3408": "ISO 3408", "iso 3408-3": "ISO 3408", "iso3408": "ISO 3408",
                    "din 69051": "ISO 3408", "iso": "ISO 3408", "jis b1192": "JIS B1192",
                    "jis b 1192": "JIS B1192", "jis b 1192-3": "JIS B1192", "jis": "JIS B1192"}


def standard_name(standard):
    """The standard of ``data/lead_accuracy.csv`` that ``standard`` spells (None stays None;
    an unknown name is returned as given). The workbook's rule is the same: a VLOOKUP of
    ``LOWER(TRIM(standard))`` in the alias table of the Tables sheet, else the text itself."""
    if standard is None or str(standard).strip() == "":
        return None
    return STANDARD_ALIASES.get(str(standard).strip().lower(), str(standard))


@checks.guarded
@functools.lru_cache(maxsize=None)
def accuracy_table():
    """:func:`accuracy_classes` flattened to one row per band, as read-only arrays in SI.

    Keys: ``standard``, ``grade``, ``kind`` (str arrays), ``transport`` (1.0 for a transport
    class), ``travel_min``, ``travel_max``, ``ep``, ``vu``, ``v300`` [m] (0.0 where the table
    has no value: the kernels never use those, being masked by ``transport``). The workbook's Tables
    sheet holds these rows, and :func:`lead_deviation` looks a class up in them with the same
    kernels as the workbook's formula.
    """
    rows = [(std, grade, r) for (std, grade), rs in accuracy_classes().items() for r in rs]
    out = {
        "standard": np.array([std for std, _, _ in rows]),
        "grade": np.array([grade for _, grade, _ in rows]),
        "kind": np.array([r["kind"] for _, _, r in rows]),
        "transport": np.array([1.0 if r["kind"] == "transport" else 0.0 for *_, r in rows]),
    }
    for key in ("travel_min", "travel_max", "ep", "vu", "v300"):
        out[key] = np.array([r[key] if r[key] is not None else 0.0 for *_, r in rows])
    for a in out.values():
        a.setflags(write=False)
    return out


@formula
def class_rows(grade_match, standard_given, standard_match):
    """1 on the table rows of the class: the grade matches, and the standard too when given."""
    return grade_match * (1 - standard_given * (1 - standard_match))


@formula
def in_band(travel, travel_min, travel_max):
    """1 where the travel lies in the band (min, max] (both edges moved by BAND_TOLERANCE)."""
    return (travel_min + BAND_TOLERANCE < travel) * (travel <= travel_max + BAND_TOLERANCE)


@formula
def _transport_deviation(travel, v300):
    """Lead deviation of a transport class, ep = ℓu / 300 mm · v300p [m]."""
    return travel / TRANSPORT_LENGTH * v300


@formula
def class_hits(travel, rows, transport, travel_min, travel_max):
    """How many table rows give the class's ep at this travel: 1 when the class is known and
    (positioning class) a band holds the travel."""
    return sumproduct(rows, transport + (1 - transport) * in_band(travel, travel_min,
                                                                  travel_max))


@formula
def class_deviation(travel, rows, transport, v300, travel_min, travel_max, ep):
    """ep of a class over a travel from the table rows: a transport row's ℓu/300 mm · v300p,
    or the tabulated ep of the positioning band (min, max] that holds the travel [m]."""
    positioning = (1 - transport) * in_band(travel, travel_min, travel_max)
    return sumproduct(rows, transport * _transport_deviation(travel, v300) + positioning * ep)


@formula
def class_variation(travel, rows, transport, travel_min, travel_max, vu):
    """Travel variation vu of a class over a travel from the table rows: the tabulated vu of
    the positioning band (min, max] that holds the travel; 0 for a transport class, whose
    ep = ℓu/300 mm · v300p already bounds the whole deviation [m]."""
    return sumproduct(rows, (1 - transport) * in_band(travel, travel_min, travel_max) * vu)


def class_mask(grade, standard):
    """The :func:`class_rows` mask of (grade, standard) over :func:`accuracy_table`, as the
    workbook computes it (text compared without regard to case)."""
    tab = accuracy_table()
    std = standard_name(standard)
    grade_match = (np.char.lower(tab["grade"]) == str(grade).strip().lower()) * 1.0
    std_match = (np.char.lower(tab["standard"]) == (std or "").lower()) * 1.0
    return class_rows(grade_match, 0.0 if std is None else 1.0, std_match)


def _grade_rows(grade, standard):
    classes = accuracy_classes()
    standard = standard_name(standard)
    g = str(grade).strip().lower()
    matches = [k for k in classes if k[1].lower() == g
               and (standard is None or k[0].lower() == standard.lower())]
    if not matches:
        names = sorted({f"{s} {g}" for s, g in classes})
        raise UnknownNameError("grade", grade if standard is None else f"{standard} {grade}",
                               names)
    if len(matches) > 1:
        raise InputError("grade", grade, "is listed by several standards; give standard= one of "
                         + ", ".join(repr(s) for s, _ in matches))
    return classes[matches[0]]


@checks.guarded
def lead_deviation(travel, grade, standard=None):
    r"""Permissible cumulative lead deviation of a lead-accuracy class over a travel [m].

    .. math::
        e_p = \begin{cases} e_p(\ell_u) & \text{positioning class (tabulated)} \\
        \dfrac{\ell_u}{300\text{ mm}} \, v_{300p} & \text{transport class} \end{cases}

    The class is looked up in :func:`accuracy_table` with the kernels the workbook's formula
    is written from (:func:`class_hits`, :func:`class_deviation`): the rows of the grade (and
    the standard, when given; case is ignored), then a transport row's ℓu/300 mm · v300p or the
    ep of the positioning band (min, max] that holds ℓu.

    Parameters
    ----------
    travel : float
        Useful travel ℓu [m]
    grade : str
        Class as listed in ``data/lead_accuracy.csv`` (e.g. '7', 'C5', 'rolled')
    standard : str, optional
        Standard or source ('ISO 3408', 'JIS B1192', ...) when a grade name is not unique

    Returns
    -------
    float
        Permissible lead deviation ±ep over the travel [m]

    References
    ----------
    .. [1] ISO 3408-3:2006, Ball screws - Acceptance conditions and acceptance tests.
    .. [2] JIS B 1192-3:2018; MISUMI technical data, lead accuracy of ball screws (JIS C5
       by useful travel, C7 and C10 per 300 mm).
    """
    lu = checks.positive("travel", travel, "m")
    rows = _grade_rows(grade, standard)            # an unknown or ambiguous class: an error
    tab = accuracy_table()
    mask = class_mask(grade, standard)
    cols = dict(transport=tab["transport"], travel_min=tab["travel_min"],
                travel_max=tab["travel_max"])
    if class_hits(lu, mask, **cols) == 1:
        return class_deviation(lu, mask, v300=tab["v300"], ep=tab["ep"], **cols)
    bands = ", ".join(f"{r['travel_min'] / mm:g}-{(r['travel_max'] or 0) / mm:g} mm" for r in rows)
    raise InputError("travel", lu, f"has no tabulated ep for grade {grade!r} (bands: {bands})",
                     unit="m")


@checks.guarded
def travel_variation(travel, grade, standard=None):
    r"""Permissible travel variation v_up of a lead-accuracy class over a travel [m].

    The actual travel of a positioning-class screw wanders about its mean travel line (the
    least-squares line through the measured travel): v_up is the width of the band, parallel
    to that line, that holds the actual travel over the useful travel ℓu (JIS: the
    *fluctuation*, THK's vu; ISO 3408-3: v_up). The mean line itself deviates from the
    nominal travel by at most ±e_p (:func:`lead_deviation`); the two are separate limits.

    A transport class tabulates no v_up: its e_p = ℓu/300 mm · v300p bounds the whole
    deviation (HIWIN formula F 3.1), so its travel variation is 0 here.

    The class and band are looked up as in :func:`lead_deviation` (the same table rows and
    band rule, kernel :func:`class_variation`).

    Parameters
    ----------
    travel : float
        Useful travel ℓu [m]
    grade : str
        Class as listed in ``data/lead_accuracy.csv`` (e.g. 'C3', '5', '7')
    standard : str, optional
        Standard when a grade name is not unique

    Returns
    -------
    float
        Permissible travel variation v_up over the travel [m]

    Examples
    --------
    JIS C5 over 1000 mm: band 800-1000 mm, v_u = 27 µm (THK Table 1):

    >>> round(travel_variation(1.0, "C5", "JIS") * 1e6, 6)
    27.0

    References
    ----------
    .. [1] THK General Catalog, A Technical Descriptions, Ball Screw, "Accuracy of the Ball
       Screw", p. A-677 (terms: representative travel distance, fluctuation) and p. A-678,
       Table 1 (JIS B 1192-1997 values of ep and fluctuation by effective thread length).
    .. [2] HIWIN Ballscrews & Accessories BS-08-2-EN-1704-K, §3.5.3 and Table 3.4 (e_p and
       v_up by useful path, to DIN ISO 3408), and formula F 3.1 (transport classes).
    """
    return _tabulated_variation(checks.positive("travel", travel, "m"), grade, standard)


def _tabulated_variation(lu, grade, standard):
    """:func:`travel_variation` of a checked travel (error_budget's keyword of that name
    hides the function there)."""
    lead_deviation(lu, grade, standard)            # an unknown class or band: the same error
    tab = accuracy_table()
    mask = class_mask(grade, standard)
    return class_variation(lu, mask, transport=tab["transport"], travel_min=tab["travel_min"],
                           travel_max=tab["travel_max"], vu=tab["vu"])


@formula
def thermal(expansion, delta_t, length):
    """Thermal growth of a length, α·ΔT·L [m]."""
    return expansion * delta_t * length


@checks.guarded
def thermal_growth(length, delta_t, expansion=None):
    r"""Thermal elongation of a screw, ΔL = α·ΔT·L [m].

    Parameters
    ----------
    length : float or array
        Length from the fixed (locating) bearing, L [m]
    delta_t : float or array
        Temperature rise of the screw over the machine frame, ΔT [K]
    expansion : float, optional
        α [1/K]; default 'steel' (11.7e-6 /K)

    Examples
    --------
    HIWIN: ΔL = 11.6e-6·ΔT·L; 3 K over 1000 mm is 34.8 µm:

    >>> round(thermal_growth(1.0, 3.0, 11.6e-6) * 1e6, 1)
    34.8

    References
    ----------
    .. [1] HIWIN Ball Screws Technical Information, thermal expansion.
    """
    L = checks.non_negative("length", length, "m")
    dT = checks.finite("delta_t", delta_t, "K")
    a = checks.non_negative("expansion",
                            material("steel")["expansion"] if expansion is None else expansion,
                            "1/K")
    return thermal(a, dT, L)


@checks.guarded
def elastic_deflection(axial_force, stiffness):
    """Elastic lost motion of an axis of axial stiffness k under a force, δ = F/k [m].

    >>> round(elastic_deflection(500.0, 200e6) * 1e6, 2)   # 500 N on 200 N/µm
    2.5

    Source: Hooke's law for the axis as a spring; HIWIN Ball Screws Technical Information, axial stiffness and elastic deformation.
    """
    F = checks.finite("axial_force", axial_force, "N")
    k = checks.positive("stiffness", stiffness, "N/m")
    return elastic(F, k)


@formula
def elastic(axial_force, stiffness):
    """Elastic lost motion δ = F/k [m]."""
    return axial_force / stiffness


@formula
def _lead_error(lead_deviation, position, travel):
    """Cumulative lead error at a position: the class limit reached linearly over the travel."""
    return lead_deviation * position / travel


@formula
def worst_case_varied(lead, variation, thermal, elastic):
    """Worst-case sum of the systematic terms with the travel variation about the mean
    travel line, |lead| + |variation| + |thermal| + |elastic| [m]."""
    return absolute(lead) + absolute(variation) + absolute(thermal) + absolute(elastic)


@dataclass(frozen=True)
class ErrorBudget:
    """Positioning error over a travel, systematic and random parts kept apart [m].

    Arrays are over ``position``. ``lead`` is the mean travel line's deviation from the
    nominal travel (the class limit ep reached at the end of the travel), ``variation`` the
    travel variation v_up of the actual travel about that line (a band of the class's width,
    the same at every position). ``accuracy`` is the worst-case sum of the systematic terms;
    ``accuracy_rss`` their root-sum-square (the likely value when the terms are independent).
    ``repeatability_uni`` is the unidirectional scatter, ``repeatability_bi`` adds the reversal
    value (backlash plus the elastic lost motion of a reversing force).
    """

    position: np.ndarray
    lead: np.ndarray
    thermal: np.ndarray
    elastic: np.ndarray
    backlash: float
    repeatability_uni: float
    variation: np.ndarray = 0.0

    @property
    def accuracy(self):
        return worst_case_varied(self.lead, self.variation, self.thermal, self.elastic)

    @property
    def accuracy_rss(self):
        return np.sqrt(self.lead**2 + self.variation**2 + self.thermal**2 + self.elastic**2)

    @property
    def reversal(self):
        return self.backlash + 2 * np.abs(self.elastic)

    @property
    def repeatability_bi(self):
        return self.repeatability_uni + self.reversal

    def summary(self):
        """Worst values over the travel, by term [m]."""
        return {
            "lead deviation": float(np.max(np.abs(self.lead))),
            "travel variation": float(np.max(np.abs(self.variation))),
            "thermal growth": float(np.max(np.abs(self.thermal))),
            "elastic deflection": float(np.max(np.abs(self.elastic))),
            "accuracy (worst case)": float(np.max(self.accuracy)),
            "accuracy (RSS)": float(np.max(self.accuracy_rss)),
            "repeatability, unidirectional": float(self.repeatability_uni),
            "reversal value (backlash + elastic)": float(np.max(self.reversal)),
            "repeatability, bidirectional": float(np.max(self.repeatability_bi)),
        }

    def to_frame(self):
        import pandas as pd
        return pd.DataFrame({"position [m]": self.position, "lead [m]": self.lead,
                             "variation [m]": np.broadcast_to(self.variation,
                                                              np.shape(self.position)),
                             "thermal [m]": self.thermal, "elastic [m]": self.elastic,
                             "accuracy [m]": self.accuracy,
                             "bidirectional repeatability [m]": self.repeatability_bi})

    def _repr_html_(self):
        import pandas as pd
        frame = pd.DataFrame({"worst over travel [µm]": {k: v / um for k, v in
                                                           self.summary().items()}})
        return frame.to_html(float_format=lambda x: f"{x:.1f}")


@checks.guarded
def error_budget(travel, grade, *, standard=None, delta_t=0.0, expansion=None, axial_force=0.0,
                 stiffness=None, backlash=0.0, repeatability=0.0, points=51,
                 travel_variation=None):
    r"""Positioning-error budget of a screw axis over its travel.

    .. math::
        e(x) = e_p\frac{x}{\ell_u} \pm v_{up} + \alpha \Delta T x + \frac{F}{k}, \qquad
        R_{bi} = R_{uni} + b + 2\frac{F}{k}

    Parameters
    ----------
    travel : float
        Useful travel ℓu [m]
    grade, standard
        Lead-accuracy class (:func:`lead_deviation`)
    delta_t : float
        Screw temperature rise ΔT [K]
    expansion : float, optional
        α [1/K]
    axial_force : float
        Axial force on the nut while positioning F [N]
    stiffness : float, optional
        Axial stiffness of the axis k [N/m] (required when ``axial_force`` is not zero)
    backlash : float
        Axial backlash b [m]
    repeatability : float
        Unidirectional repeatability of the nut and drive R_uni [m]
    points : int
        Number of positions from 0 to ℓu
    travel_variation : float, optional
        Travel variation v_up about the mean travel line [m]; default the class's tabulated
        value over ℓu (:func:`travel_variation`; 0 for a transport class); 0 leaves it out

    Notes
    -----
    The mean travel line is taken to deviate linearly up to the class limit ±e_p at the end of
    the travel (a straight-line envelope). The actual travel wanders about that line inside a
    band of width v_up (THK, p. A-677: the *fluctuation* is the width between two lines
    parallel to the representative travel that hold the actual travel). The band holds the
    mean line, so no point lies farther than v_up from it: the budget takes ±v_up at every
    position, the worst case (a band centred on the line would give v_up/2). Thermal growth
    grows from the fixed bearing at x = 0.

    Examples
    --------
    ISO 3408 transport class 7 (no v_up: its ep bounds the whole deviation):

    >>> b = error_budget(1.0, "7", standard="ISO 3408", delta_t=2.0, backlash=10e-6)
    >>> round(b.summary()["accuracy (worst case)"] * 1e6, 1)
    196.7

    JIS C3 over 1000 mm: ep 21 µm and v_u 15 µm (THK Table 1), 36 µm before heat and load:

    >>> b = error_budget(1.0, "C3", standard="JIS")
    >>> round(b.summary()["travel variation"] * 1e6, 6), round(float(b.accuracy[-1]) * 1e6, 6)
    (15.0, 36.0)

    References
    ----------
    .. [1] ISO 230-2:2014, accuracy and repeatability of positioning of numerically controlled
       axes (definitions of accuracy, unidirectional and bidirectional repeatability, reversal).
    .. [2] ISO 3408-3:2006 (lead deviation e_p and travel variation v_up), as tabulated in THK
       General Catalog, Ball Screw, pp. A-677 to A-678, Table 1 (JIS B 1192-1997) and HIWIN
       BS-08-2-EN-1704-K, Table 3.4; HIWIN technical information (thermal growth).
    """
    lu = checks.positive("travel", travel, "m")
    n = int(checks.at_least("points", points, 2))
    x = np.linspace(0.0, lu, n)
    ep = lead_deviation(lu, grade, standard)
    vu = (_tabulated_variation(lu, grade, standard) if travel_variation is None
          else checks.non_negative("travel_variation", travel_variation, "m"))
    F = checks.finite("axial_force", axial_force, "N")
    if F != 0 and stiffness is None:
        raise InputError("stiffness", None, "must be given (> 0 N/m) when axial_force is not 0")
    elastic = elastic_deflection(F, stiffness) if F != 0 else 0.0
    return ErrorBudget(
        position=x,
        lead=_lead_error(ep, x, lu),
        thermal=thermal_growth(x, delta_t, expansion),
        elastic=np.full(n, elastic),
        backlash=checks.non_negative("backlash", backlash, "m"),
        repeatability_uni=checks.non_negative("repeatability", repeatability, "m"),
        variation=np.full(n, vu),
    )
