"""Catalogue selection: the vectorized screen equals the sizing report, candidate by candidate."""

from dataclasses import replace

import numpy as np
import pytest

from leadscrew.cases import example_cases, load_case
from leadscrew.data import data_dir
from leadscrew.errors import InputError
from leadscrew.selection import CHECKS, catalogue_candidates, screen
from leadscrew.supports import SUPPORT_CASES, end_fixity_factor

KEYS = [k for k, _ in CHECKS]
CASES = data_dir() / "cases"


def _pairs(inst):
    conv = inst.convention
    if inst.form != "article" and conv == "article":
        conv = "euler"
    out = []
    for b in SUPPORT_CASES:
        for v in SUPPORT_CASES:
            try:
                end_fixity_factor(b, "buckling", conv)
                end_fixity_factor(v, "critical_speed", conv)
            except InputError:
                continue
            out.append((b, v))
    return out


def _axes():
    for path in example_cases():
        case = load_case(path)
        for name, ax in case.axes.items():
            yield pytest.param(ax, id=f"{path.stem}-{name}")


@pytest.mark.parametrize("ax", list(_axes()))
def test_vectorized_equals_size_axis(ax):
    _equals_size_axis(ax)


@pytest.mark.parametrize("ax", list(_axes()))
def test_vectorized_equals_size_axis_with_axial_load_on_whirl(ax):
    """The critical-speed limit under the peak force, where the speed supports have a
    buckling factor (THK's supported-supported has none: margin·N_c, as in the report)."""
    inst = replace(ax.installation, axial_load_on_whirl=True)
    result = _equals_size_axis(replace(ax, installation=inst))
    assert np.isfinite(result.values["critical_speed_loaded"]).any()


def _equals_size_axis(ax):
    inst = ax.installation
    spans = [(0.3, 0.35), (inst.buckling_length, inst.speed_span), (2.0, 2.2)]
    result = screen(ax, supports=_pairs(inst), spans=spans)
    rng = np.random.default_rng(1)
    assert not result.fits[result.buckling_length > 1.0].all()   # 2 m spans on short screws
    for i in rng.choice(np.flatnonzero(result.fits), 40, replace=False):
        report = result.report(i)
        assert KEYS[result.governing[i]] == report.governing.key
        rated = {c.key: c.margin for c in report.checks if c.limit is not None}
        screened = {KEYS[j]: result.margins[i, j] for j in range(len(KEYS))
                    if not np.isnan(result.margins[i, j])}
        assert set(screened) == set(rated)
        for key, m in rated.items():
            assert screened[key] == pytest.approx(m, rel=1e-9, abs=1e-9), key
        assert bool(result.governing_margin[i] >= 0) == report.passed
    return result


def test_thk_case_ranks_and_rejects():
    ax = load_case(CASES / "thk_transfer.toml").axis()
    result = screen(ax)
    every = result.to_frame(unique=False)
    assert len(every) == result.count
    frame = result.to_frame()
    assert len(frame) == result.screw_count and frame["designation"].is_unique
    assert frame["passed"].iloc[0]
    # the case's own screw is among the passing candidates
    assert "THK WTF2040-2" in set(frame.loc[frame["passed"], "designation"])
    rejected = frame[~frame["passed"]]
    assert (rejected["rejected by"] != "").all()
    # a 5 mm lead at 1 m/s spins 12,000 rpm: the DN or critical speed rejects it
    r5 = rejected[rejected["lead [mm]"] == 5]
    assert set(r5["rejected by"]) <= {"ball nut DN limit", "critical speed", "motor speed",
                                      "motor peak torque", "catalogue length"}
    assert result.rejections().sum() == (~result.passed).sum()


def test_selection_settings_filter_kinds():
    ax = load_case(CASES / "teaching.toml").axis()
    result = screen(ax)
    kinds = {s.kind for s in result.screws}
    assert kinds == {"acme", "trapezoidal"}
    # two nut materials per thread
    assert {s.nut_material for s in result.screws} == {"bronze", "resin"}


def test_by_screw_one_row_each():
    ax = load_case(CASES / "vertical_axis.toml").axis()
    result = screen(ax)
    rows = result.by_screw()
    assert rows["designation"].is_unique
    assert len(rows) == len(result.screws)


def test_unpublished_support_case_is_refused():
    ax = load_case(CASES / "thk_transfer.toml").axis()
    with pytest.raises(InputError, match=r"convention 'thk' gives buckling factors only for"):
        screen(ax, supports=[("supported-supported", "fixed-supported")])


def test_catalogue_candidates_use_selection_material():
    ax = load_case(CASES / "thk_transfer.toml").axis()
    screws, limits = catalogue_candidates(ax.selection, 1.2)
    assert all(s.material == "steel-thk" and s.kind == "ball" for s in screws)
    assert len(limits) == len(screws)


def test_a_screen_of_100000_candidates_agrees_with_the_report_anywhere_in_it():
    """The vectorised screen at scale (its speed is measured by benchmarks/selection.py):
    candidates drawn from across the grid have the margins of their own size_axis reports."""
    ax = load_case(CASES / "thk_transfer.toml").axis()
    screws, _ = catalogue_candidates(ax.selection, 1.2)
    spans = [(L, L) for L in np.linspace(0.4, 2.0, 400)]
    result = screen(ax, screws, supports=_pairs(ax.installation), spans=spans)
    assert result.count >= 100_000
    for i in np.random.default_rng(7).choice(np.flatnonzero(result.fits), 5, replace=False):
        rep = result.report(int(i))
        for j, (key, _) in enumerate(CHECKS):
            m = result.margins[i, j]
            if not np.isnan(m):
                assert m == pytest.approx(rep.check(key).margin, rel=1e-9, abs=1e-12), key


def test_the_cases_own_screw_is_screened_with_its_overrides():
    """Rank 1 of the THK case is its own WTF2040-2 as the case file gives it (1200 mm,
    THK's inertia, efficiency 0.9 ...): the numbers of ``python -m leadscrew report``."""
    ax = load_case(CASES / "thk_transfer.toml").axis()
    result = screen(ax)
    own = [s for s in result.screws if s.designation == ax.screw.designation]
    assert own == [ax.screw] and ax.screw.length == pytest.approx(1.2)
    frame = result.to_frame()
    first = result.order()[0]
    assert frame["designation"].iloc[0] == ax.screw.designation
    s, inst = result.candidate(first)
    assert (s, inst) == (ax.screw, ax.installation)
    case_report = ax.report()
    rank1 = result.report(first)
    assert rank1.quantities == case_report.quantities
    assert frame["RMS torque [N·m]"].iloc[0] == pytest.approx(
        case_report.quantities["rms_torque"][0], rel=1e-12)
    assert round(case_report.quantities["rms_torque"][0], 3) == 1.302
    for j, key in enumerate(KEYS):
        if not np.isnan(result.margins[first, j]):
            assert result.margins[first, j] == pytest.approx(case_report.check(key).margin,
                                                             rel=1e-12, abs=1e-12), key
    # the other catalogue screws keep the selection's length (the longer span) and material
    others = [s for s in result.screws if s.designation != ax.screw.designation]
    assert {s.length for s in others} == {1.1}
    assert {s.material for s in others} == {ax.selection.material}
    assert all(s.inertia is None for s in others)


# --- the ranking: each screw once on its best mounting, a minimum margin, check names ---------

def _all_axes():
    return [ax for path in example_cases() for ax in load_case(path).axes.values()]


@pytest.mark.parametrize("ax", list(_axes()))
def test_the_ranking_lists_each_screw_once_on_its_best_mounting(ax):
    result = screen(ax)
    every, once = result.order(unique=False), result.order()
    assert sorted(every) == list(range(result.count))
    assert len(once) == result.screw_count
    assert len(set(result.screw_index[once])) == len(once)
    # the unique ranking keeps the order of the full one
    position = {int(i): k for k, i in enumerate(every)}
    assert [position[int(i)] for i in once] == sorted(position[int(i)] for i in once)
    tier = np.where(result.passed, 0, np.where(result.below_minimum, 1, 2))
    for i in once:
        mine = np.flatnonzero(result.screw_index == result.screw_index[i])
        best = min(mine, key=lambda j: (tier[j], -result.governing_margin[j], j))
        assert i == best
    frame = result.to_frame()
    assert frame["designation"].is_unique and len(frame) == result.screw_count
    assert list(frame.index) == list(range(1, len(frame) + 1))
    assert result.passed_screws == int(frame["passed"].sum())
    assert result.rejections(unique=True).sum() == (~frame["passed"]).sum()


def test_a_passing_mounting_ranks_before_a_failing_one_and_ties_go_to_the_first_screened():
    ax = load_case(CASES / "thk_transfer.toml").axis()
    # fixed-free (screened first) fails screws that pass fixed-fixed
    result = screen(ax, supports=[("fixed-free", "fixed-free"), ("fixed-fixed", "fixed-fixed")])
    split = 0
    for i in result.order():
        mine = np.flatnonzero(result.screw_index == result.screw_index[i])
        if result.passed[mine].any():
            assert result.passed[i]
            split += not result.passed[mine].all()
            assert result.buckling_supports[i] == "fixed-fixed" or result.passed[mine].all()
    assert split >= 10
    # THK's own case: both mountings give WTF2040-2 the same margin; the first one screened
    # (the case's fixed-fixed / fixed-supported) is the one ranked
    result = screen(ax)
    first = result.order()[0]
    assert result.screws[result.screw_index[first]].designation == "THK WTF2040-2"
    assert (result.buckling_supports[first], result.speed_supports[first]) == \
        ("fixed-fixed", "fixed-supported")
    again = screen(ax)
    assert np.array_equal(again.order(), result.order())
    assert np.array_equal(again.order(unique=False), result.order(unique=False))


def test_a_minimum_margin_turns_thin_passes_into_below_the_minimum_margin():
    from leadscrew.selection import BELOW_MINIMUM
    ax = load_case(CASES / "thk_transfer.toml").axis()
    base = screen(ax)
    assert base.required_margin == 0 and not base.below_minimum.any()
    need = replace(base, min_margin=0.1)
    gm = base.governing_margin
    thin = base.passed & (gm < 0.1)
    assert thin.any() and (need.below_minimum == thin).all()
    assert (need.passed == (base.passed & ~thin)).all()
    assert set(need.rejected_by()[thin]) == {BELOW_MINIMUM}
    assert set(need.status()[thin]) == {BELOW_MINIMUM}
    assert set(need.status()[need.passed]) == {"pass"}
    frame = need.to_frame()
    assert (frame.loc[frame["passed"], "margin"] >= 0.1).all()
    # rank 1 (WTF2040-2 at +0.0 %) is no longer a pass; the first pass has >= 10 %
    assert frame["designation"].iloc[0] != "THK WTF2040-2"
    row = frame[frame["designation"] == "THK WTF2040-2"].iloc[0]
    assert not row["passed"] and row["rejected by"] == BELOW_MINIMUM
    # below-minimum screws come right after the passing ones, nearest to passing first
    rest = frame[~frame["passed"]]
    assert (rest["rejected by"].iloc[:int((rest["rejected by"] == BELOW_MINIMUM).sum())]
            == BELOW_MINIMUM).all()


def test_min_margin_from_the_case_file_and_its_checks():
    from leadscrew.cases import CaseError, loads_case
    text = (CASES / "thk_transfer.toml").read_text() + "min_margin = 0.1\n"
    ax = loads_case(text, source="t.toml").axis()
    assert ax.selection.min_margin == 0.1
    result = screen(ax)
    assert result.required_margin == 0.1
    assert result.passed_count == int((result.governing_margin >= 0.1).sum())
    for bad, says in (("-0.1", ">= 0"), ('"ten"', "number")):
        with pytest.raises(CaseError, match=rf"selection\.min_margin: got .*{says}"):
            loads_case(text.replace("min_margin = 0.1", f"min_margin = {bad}"), source="t.toml")
    from leadscrew.selection import candidate_table
    res, table = candidate_table(load_case(CASES / "thk_transfer.toml").axis(), top=50,
                                 min_margin=0.1)
    assert res.required_margin == 0.1 and table["designation"].is_unique
    assert len(table) == res.passed_screws
    _, every = candidate_table(load_case(CASES / "thk_transfer.toml").axis(), top=500,
                               show_all=True, unique=False)
    assert len(every) == res.count


def test_checks_are_named_as_the_report_names_them():
    from leadscrew.selection import CHECK_NAMES, check_name
    assert set(KEYS) <= set(CHECK_NAMES)
    seen = set()
    for ax in _all_axes():
        if ax.screw is None:
            continue
        for c in ax.report().checks:
            assert CHECK_NAMES[c.key] == c.name, c.key
            seen.add(c.key)
    assert len(seen) >= 10
    assert check_name("dn_limit") == "ball nut DN limit"
    assert check_name("catalogue length") == "catalogue length"
    result = screen(load_case(CASES / "thk_transfer.toml").axis())
    frame = result.to_frame()
    assert set(frame["governing"]) <= set(CHECK_NAMES.values())
    assert not set(frame["rejected by"]) & (set(KEYS) - set(CHECK_NAMES.values()))
    assert "ball nut DN limit" in set(result.rejections().index)


# --- the screen in blocks of candidates ---------------------------------------------------

@pytest.mark.parametrize("chunk", [500, 30])
def test_a_screen_in_chunks_equals_the_screen_at_once(chunk):
    """Blocks of several screws (500: six screws of 72 mountings each) and of part of one screw's
    mountings (30), over ball and
    thread screws (a block of threads only has no life, one of balls no nut rating): the
    same margins, quantities, governing checks and ranking as the whole grid at once."""
    ax = load_case(CASES / "thk_transfer.toml").axis()
    sel = replace(ax.selection, kinds=("ball", "acme", "trapezoidal"))
    screws, limits = catalogue_candidates(sel, 1.5)
    assert {s.kind for s in screws} == {"ball", "acme", "trapezoidal"}
    spans = [(L, 1.1 * L) for L in np.linspace(0.3, 1.6, 6)]
    kw = dict(supports=_pairs(ax.installation), spans=spans, max_lengths=limits)
    whole = screen(ax, screws, chunk=None, **kw)
    parts = screen(ax, screws, chunk=chunk, **kw)
    assert whole.count > 20 * chunk and whole.count == parts.count     # many blocks
    assert np.array_equal(whole.governing, parts.governing)
    np.testing.assert_allclose(parts.governing_margin, whole.governing_margin, rtol=1e-12)
    np.testing.assert_allclose(parts.margins, whole.margins, rtol=1e-12, atol=0)
    assert set(parts.values) == set(whole.values)
    for key in whole.values:
        np.testing.assert_allclose(np.broadcast_to(parts.values[key], whole.count),
                                   np.broadcast_to(whole.values[key], whole.count),
                                   rtol=1e-12, atol=0, err_msg=key)
    for unique in (True, False):
        assert np.array_equal(parts.order(unique), whole.order(unique))
    assert parts.to_frame(top=30).equals(whole.to_frame(top=30))
    assert parts.passed_count == whole.passed_count


def test_the_margin_table_of_a_screen_is_built_on_first_use():
    ax = load_case(CASES / "thk_transfer.toml").axis()
    result = screen(ax)
    assert "margins" not in vars(result)
    first = result.order()[0]                  # the ranking does not need the table
    assert "margins" not in vars(result)
    table = result.margins
    assert table.shape == (result.count, len(CHECKS)) and result.margins is table
    j = KEYS.index("rms_torque")
    assert table[first, j] == pytest.approx(ax.report().check("rms_torque").margin, abs=1e-12)
    again = replace(result, min_margin=0.05)   # a copy takes the table as built
    assert again.margins is table


def test_the_screw_inputs_kept_between_screens_follow_the_stroke():
    """The per-screw inputs a screen keeps for the next screen of the same screws (the
    catalogue's lookups) are kept per stroke: the accuracy class's lead deviation grows with
    it, and the second screen's accuracy margins are its own reports'."""
    ax = load_case(CASES / "vertical_axis.toml").axis()
    first = screen(ax)
    inst = ax.installation         # the spans hold the longer stroke (sizing.check_spans)
    longer = replace(ax, profile=replace(ax.profile, stroke=1.3 * ax.profile.stroke),
                     installation=replace(inst, buckling_length=1.3 * inst.buckling_length,
                                          speed_span=1.3 * inst.speed_span))
    again = screen(longer)
    j = KEYS.index("accuracy")
    assert not np.allclose(first.margins[:, j], again.margins[:, j], equal_nan=True)
    rated = np.flatnonzero(again.fits & ~np.isnan(again.margins[:, j]))
    assert rated.size
    for i in rated[:5]:
        assert again.margins[i, j] == pytest.approx(again.report(i).check("accuracy").margin,
                                                    rel=1e-12, abs=1e-12)


def test_values_at_some_candidates_are_those_of_every_candidate():
    """CandidateValues.at (what to_frame reads its rows' quantities with) gives, from the
    compact values, what indexing them expanded to every candidate gives."""
    ax = load_case(CASES / "thk_transfer.toml").axis()
    result = screen(ax, spans=[(0.5, 0.6), (1.1, 1.1), (1.4, 1.5)],
                    supports=_pairs(ax.installation))
    idx = np.random.default_rng(3).choice(result.count, 25)
    compact = [k for k in result.values if not isinstance(dict.get(result.values, k), float)
               and np.ndim(dict.get(result.values, k)) == 2]
    assert {1, result.count // len(result.screws)} <= {
        np.shape(dict.get(result.values, k))[1] for k in compact}   # per screw, per candidate
    for key in list(result.values):
        at = result.values.at(key, idx)
        assert np.array_equal(at, np.broadcast_to(result.values[key], result.count)[idx],
                              equal_nan=True), key
