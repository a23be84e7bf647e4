"""Case files: loading the examples, validation messages, the dump/load round trip."""

import pytest

from leadscrew.case_writer import case_to_dict, dump_case, dumps_case
from leadscrew.cases import (CaseError, catalogue, catalogue_screw, catalogue_screws,
                             example_cases, load_case, loads_case, parse_quantity)
from leadscrew.data import data_dir
from leadscrew.errors import InputError
from leadscrew.units import inch, lbf, lbf_in, rpm

CASES = data_dir() / "cases"

GOOD = """
name = "t"
[axis]
mass = "80 kg"
[profile]
stroke = "1000 mm"
speed = "1 m/s"
ramp_time = "0.15 s"
[installation]
buckling_length = "1100 mm"
speed_span = "1100 mm"
[screw]
designation = "THK WTF2040-2"
"""


def case_text(**changes):
    """GOOD with lines replaced: key 'section.field' -> new line text (None deletes)."""
    lines = GOOD.strip().splitlines()
    section = ""
    out = []
    for line in lines:
        if line.startswith("["):
            section = line.strip("[]")
        key = f"{section}.{line.split('=')[0].strip()}" if "=" in line else None
        if key in changes:
            if changes[key] is not None:
                out.append(changes[key])
            continue
        out.append(line)
    return "\n".join(out) + "\n"


def test_good_text_loads():
    case = loads_case(GOOD)
    assert case.axis().screw.designation == "THK WTF2040-2"
    assert case.axis().profile.stroke == pytest.approx(1.0)


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_every_example_loads_and_reports(path):
    case = load_case(path)
    assert case.name
    for name in case.axes:
        report = case.report(name)
        assert report.governing is not None


def test_examples_present():
    names = {p.name for p in example_cases()}
    assert {"thk_transfer.toml", "article_acme.toml", "vertical_axis.toml", "teaching.toml",
            "machine_xyz.toml"} <= names


def test_thk_transfer_matches_published_chain():
    # THK General Catalog, Ball Screw, selection example "high-speed transfer equipment"
    # (horizontal): buckling 15,500 N, critical speed 2180 rpm, DN 3370 rpm,
    # equivalent load 225 N, life 4.1e9 rev, J 3.39e-3 kg*m^2, T_rms 1305 N*mm.
    r = load_case(CASES / "thk_transfer.toml").report()
    q = {k: v[0] for k, v in r.quantities.items()}
    assert q["buckling_load"] == pytest.approx(15500, rel=0.01)
    assert 0.8 * q["critical_speed"] / rpm == pytest.approx(2180, rel=0.01)
    assert q["dn_speed"] / rpm == pytest.approx(3370, rel=0.01)
    assert q["equivalent_load"] == pytest.approx(225, rel=0.01)
    assert q["life_revolutions"] == pytest.approx(4.1e9, rel=0.01)
    assert q["load_inertia"] == pytest.approx(3.39e-3, rel=0.01)
    assert q["rms_torque"] == pytest.approx(1.305, rel=0.01)


def test_article_acme_torque():
    # Machine Design (2009): 100 lb, 0.2-in lead, 40 % -> 8 lb-in (7.96 with 2*pi)
    case = load_case(CASES / "article_acme.toml")
    assert case.units == "inch"
    ax = case.axis()
    assert ax.screw.lead == pytest.approx(0.2 * inch)
    assert ax.screw.nut_material == "bronze"
    r = case.report()
    run = r.drive.torque[list(r.drive.names).index("out run")]
    assert run / lbf_in == pytest.approx(7.96, abs=0.01)


def test_machine_case_has_three_axes():
    case = load_case(CASES / "machine_xyz.toml")
    assert case.machine
    assert list(case.axes) == ["X", "Y", "Z"]
    assert case.axes["Z"].axis.orientation == "vertical-up"
    with pytest.raises(CaseError, match=r"must be named for a machine case"):
        case.report()
    with pytest.raises(CaseError, match=r"axis: got 'W', must be one of 'X', 'Y', 'Z'"):
        case.report("W")


def test_vertical_axis_needs_a_brake():
    r = load_case(CASES / "vertical_axis.toml").report()
    assert r.check("holding").value > 0
    assert r.quantities["self_locking"][0] == "no"


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_round_trip(path, tmp_path):
    case = load_case(path)
    out = dump_case(case, tmp_path / path.name)
    again = load_case(out)
    assert again.axes == case.axes
    assert (again.name, again.revision, again.date, again.units, again.quantity, again.notes,
            again.machine) == (case.name, case.revision, case.date, case.units, case.quantity,
                               case.notes, case.machine)
    assert case_to_dict(again) == case_to_dict(case)


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_dump_always_writes_how_the_screw_is_held(path):
    case = load_case(path)
    d = case_to_dict(case)
    axes = d["axes"].values() if case.machine else [d]
    for tables in axes:
        inst = tables["installation"]
        assert list(inst)[:2] == ["buckling_length", "speed_span"]
        for key in ("buckling_supports", "speed_supports", "convention", "form"):
            assert key in inst, key
    from dataclasses import replace
    text = dumps_case(replace(case, text=None))        # written afresh, not as its own file
    assert text.count("convention = ") == len(case.axes)
    assert loads_case(text).axes == case.axes


def test_dump_uses_display_units():
    text = dumps_case(load_case(CASES / "article_acme.toml"))
    assert 'stroke = "12 in"' in text
    assert 'external_force = "100 lbf"' in text


# --- units ---


@pytest.mark.parametrize("text,kind,expected", [
    ("1000 mm", "length", 1.0), ("2 in", "length", 0.0508), ("25 µm", "length", 25e-6),
    ("80 kg", "mass", 80.0), ("10 lb", "mass", 4.5359237), ("100 lbf", "force", 100 * lbf),
    ("1.27 N·m", "torque", 1.27), ("1.27 Nm", "torque", 1.27), ("8 lb-in", "torque", 8 * lbf_in),
    ("1e-3 kg*m^2", "inertia", 1e-3), ("1.23 kg·cm²", "inertia", 1.23e-4),
    ("3000 rpm", "angular_speed", 3000 * rpm), ("147 MPa", "stress", 147e6),
    ("1.8 degF", "temperature_difference", 1.0), ("1 m/s", "linear_speed", 1.0),
    ("20 in/s^2", "acceleration", 20 * inch), ("100 N/um", "stiffness", 1e8),
    ("150 ms", "time", 0.15),
])
def test_parse_quantity(text, kind, expected):
    assert parse_quantity(text, kind) == pytest.approx(expected, rel=1e-12)


def test_parse_wrong_kind_names_the_kind():
    with pytest.raises(CaseError, match=r"got '80 kg', is a mass, but must be a length in one "
                                        r"of m, mm"):
        parse_quantity("80 kg", "length", "axis.stroke")


# --- validation messages ---


def test_wrong_unit_names_file_field_value_and_units():
    text = case_text(**{"profile.stroke": 'stroke = "80 kg"'})
    with pytest.raises(CaseError, match=r"^bad\.toml: profile\.stroke: got '80 kg', is a mass, "
                                        r"but must be a length in one of m, mm, cm"):
        loads_case(text, "bad.toml")


def test_missing_unit():
    with pytest.raises(CaseError, match=r"axis\.mass: got 80, needs a unit: write it as a "
                                        r"string \"80 kg\""):
        loads_case(case_text(**{"axis.mass": "mass = 80"}))


def test_missing_required_field():
    with pytest.raises(CaseError, match=r"installation\.speed_span: got nothing, is required"):
        loads_case(case_text(**{"installation.speed_span": None}))


def test_missing_required_table():
    text = GOOD.replace("[profile]", "[profilex]")
    with pytest.raises(CaseError, match=r"'profilex', is not a known field; did you mean "
                                        r"'profile'\?"):
        loads_case(text)


def test_unknown_field_suggests_close_match():
    text = case_text(**{"axis.mass": 'mass = "80 kg"\nfricton = 0.003'})
    with pytest.raises(CaseError, match=r"axis: got 'fricton', is not a known field; did you "
                                        r"mean 'friction'\?"):
        loads_case(text)


def test_negative_mass():
    with pytest.raises(CaseError, match=r"t\.toml: axis\.mass: got '-80 kg', must be a finite "
                                        r"number >= 0.001"):
        loads_case(case_text(**{"axis.mass": 'mass = "-80 kg"'}), "t.toml")


def test_misspelled_end_support():
    text = case_text(**{"installation.speed_span":
                        'speed_span = "1100 mm"\nbuckling_supports = "fixed-suported"'})
    with pytest.raises(CaseError, match=r"installation\.buckling_supports: got 'fixed-suported',"
                                        r" did you mean 'fixed-supported'\? must be an "
                                        r"end-support case"):
        loads_case(text)


def test_machine_field_path():
    text = (CASES / "machine_xyz.toml").read_text().replace('mass = "10 kg"', 'mass = "10 mm"')
    with pytest.raises(CaseError, match=r"axes\.Z\.axis\.mass: got '10 mm', is a length, but "
                                        r"must be a mass"):
        loads_case(text, "machine.toml")


def test_bad_choice_suggests():
    text = case_text(**{"axis.mass": 'mass = "80 kg"\norientation = "vertical up"'})
    with pytest.raises(CaseError, match=r"axis\.orientation: got 'vertical up', did you mean "
                                        r"'vertical-up'\?"):
        loads_case(text)


def test_unknown_designation():
    text = case_text(**{"screw.designation": 'designation = "WTF2050-2"'})
    with pytest.raises(CaseError, match=r"screw\.designation: got 'WTF2050-2', is not in the "
                                        r"catalogues; did you mean"):
        loads_case(text)


def test_constructor_errors_get_the_field_path():
    text = case_text(**{"profile.ramp_time": 'ramp_time = "2 s"'})
    with pytest.raises(CaseError, match=r"profile\.ramp_time: got '2 s', is too long"):
        loads_case(text)


def test_toml_syntax_error():
    with pytest.raises(CaseError, match=r"x\.toml: TOML: got a syntax error"):
        loads_case("name = \n", "x.toml")


def test_missing_file(tmp_path):
    with pytest.raises(CaseError, match=r"nope\.toml: file: got a missing file"):
        load_case(tmp_path / "nope.toml")


def test_case_error_is_input_error():
    assert issubclass(CaseError, InputError) and issubclass(CaseError, ValueError)


def test_screw_without_kind_or_designation():
    text = case_text(**{"screw.designation": 'lead = "10 mm"'})
    with pytest.raises(CaseError, match=r"screw\.designation: got nothing, is required"):
        loads_case(text)


def test_full_screw_spec():
    text = case_text(**{"screw.designation": 'kind = "ball"\ndesignation = "my screw"\n'
                        'nominal_diameter = "20 mm"\nroot_diameter = "17 mm"\nlead = "10 mm"\n'
                        'ball_center_diameter = "20.5 mm"\ndynamic_rating = "10 kN"\n'
                        'static_rating = "20 kN"'})
    s = loads_case(text).axis().screw
    assert s.designation == "my screw" and s.dynamic_rating == 10e3 and s.length == 1.1


# --- catalogue ---


def test_catalogue_skips_rows_without_root_diameter():
    names = [e.designation for e in catalogue()]
    assert not any("(article)" in n for n in names)
    assert "THK WTF2040-2" in names
    assert "1-5 ACME-2G (bronze nut)" in names and "Tr20x4 (resin nut)" in names


def test_catalogue_screws_are_valid():
    screws = catalogue_screws(0.8)
    assert len(screws) > 100
    assert all(s.length == 0.8 for s in screws)
    assert all(s.root_diameter < s.nominal_diameter for s in screws)


def test_catalogue_lookup():
    assert catalogue_screw("WTF2040-2", 1.0).designation == "THK WTF2040-2"
    assert catalogue_screw("thk  wtf2040-2", 1.0).designation == "THK WTF2040-2"
    s = catalogue_screw("1-5 ACME", 1.0, nut_material="resin")
    assert s.nut_material == "resin" and s.friction == 0.15
    # the article's reference: resin 625 lb, bronze 1250 lb on a 1-in screw; scaled by d_m^2
    b = catalogue_screw("1-5 ACME", 1.0)
    assert b.nut_rating / s.nut_rating == pytest.approx(2.0)
    with pytest.raises(InputError, match=r"not in the catalogues; did you mean 'THK WTF2040-2'"):
        catalogue_screw("WTF2040", 1.0)               # a part of a designation is no match
    with pytest.raises(InputError, match=r"'0 ACME', is not in the catalogues"):
        catalogue_screw("0 ACME", 1.0)                # once picked 1/2-10 ACME-2G


def test_physically_impossible_screws_and_axes_are_refused():
    """Wrong passes once: a negative nut rating passed at +102 %, a 5 m stroke on a 1.2 m screw
    passed (and doubled the life), back_efficiency -0.5 gave a brake torque of 0, 2.5 starts."""
    from dataclasses import replace
    ax = load_case(CASES / "teaching.toml").axis()
    with pytest.raises(InputError, match="nut_rating: got -"):
        replace(ax.screw, nut_rating=-1000.0)
    with pytest.raises(InputError, match="back_efficiency: got -0.5"):
        replace(ax.screw, back_efficiency=-0.5)
    with pytest.raises(InputError, match="starts: got 2.5, must be a whole number"):
        replace(ax.screw, starts=2.5)
    with pytest.raises(InputError, match="length: got 1e"):
        replace(ax.screw, length=1e300)
    thk = load_case(CASES / "thk_transfer.toml").axis()
    long_stroke = replace(thk, profile=replace(thk.profile, stroke=5.0))
    with pytest.raises(InputError, match=r"profile.stroke: got 5.0 m, must not exceed the "
                                         r"screw length 1.2 m"):
        long_stroke.report()
    from leadscrew.selection import screen
    result = screen(long_stroke)
    assert result.passed_count == 0 and set(result.rejected_by()) == {"screw too short"}


def test_machine_defaults_expand_to_the_written_out_case():
    """data/cases/machine_xyz.toml writes what its axes share once, under [defaults]: it loads
    as the written-out case (tests/cases/machine_xyz_expanded.toml) did, axis by axis."""
    from pathlib import Path
    short = load_case(CASES / "machine_xyz.toml")
    full = load_case(Path(__file__).parent / "cases" / "machine_xyz_expanded.toml")
    assert "[defaults." in (CASES / "machine_xyz.toml").read_text()
    assert list(short.axes) == list(full.axes) == ["X", "Y", "Z"]
    assert short.axes == full.axes
    for name in full.axes:
        old, new = full.report(name), short.report(name)
        assert new.quantities == old.quantities
        assert new.checks == old.checks
    # an axis' own field overrides the default; the others are inherited
    assert short.axes["Z"].axis.orientation == "vertical-up"
    assert short.axes["X"].axis.orientation == "horizontal"
    assert short.axes["Z"].motor == short.axes["X"].motor
    # dump_case writes a loaded case as its own file ([defaults] kept), a case built in
    # Python in the expanded form; both load back equal
    from dataclasses import replace
    assert "[defaults" in dumps_case(short)
    built = replace(short, text=None)
    assert "[defaults" not in dumps_case(built)
    assert loads_case(dumps_case(short)).axes == loads_case(dumps_case(built)).axes == short.axes


def test_machine_defaults_errors_name_where_the_value_is_written():
    text = (CASES / "machine_xyz.toml").read_text()
    bad = text.replace('rated_torque = "1.27 N*m"', 'rated_torque = "1.27 N"')
    with pytest.raises(CaseError, match=r"machine.toml: defaults\.motor\.rated_torque: got "
                                        r"'1.27 N', is a force, but must be a torque"):
        loads_case(bad, "machine.toml")
    # an axis that sets the field itself is not affected by a bad default it overrides
    bad = text.replace('friction = 0.005', 'friction = -1')
    with pytest.raises(CaseError, match=r"defaults\.axis\.friction: got -1"):
        loads_case(bad, "machine.toml")
    bad = text.replace('[defaults.motor]', '[defaults.motors]')
    with pytest.raises(CaseError, match=r"defaults: got 'motors', is not a known field; did you "
                                        r"mean 'motor'\?"):
        loads_case(bad, "machine.toml")
    bad = text.replace('counts_per_rev = 131072', 'counts_per_revs = 131072')
    with pytest.raises(CaseError, match=r"defaults\.motor: got 'counts_per_revs', is not a known "
                                        r"field; did you mean 'counts_per_rev'\?"):
        loads_case(bad, "machine.toml")
    # an axis' own value keeps the axis' path
    bad = text.replace('mass = "10 kg"', 'mass = "10 mm"')
    with pytest.raises(CaseError, match=r"axes\.Z\.axis\.mass: got '10 mm'"):
        loads_case(bad, "machine.toml")
    # a cross-field error of an inherited value names the defaults
    bad = text.replace('speed = "0.4 m/s"', 'speed = "-0.4 m/s"')
    with pytest.raises(CaseError, match=r"defaults\.profile\.speed: got"):
        loads_case(bad, "machine.toml")
    with pytest.raises(CaseError, match=r"defaults: got \[defaults\], is for a machine case"):
        loads_case('name = "one"\n[defaults.axis]\nmass = "1 kg"\n', "one.toml")


def test_a_thread_turns_on_its_pitch_diameter():
    """The mean diameter of a catalogue thread is its pitch diameter from the tables (ASME
    B1.5 2G: d2 max = (D − P/2) − 0.008·√D; ISO 2904: d2 = d − P/2), not (major + root)/2."""
    import math
    from leadscrew.units import inch, mm
    acme = catalogue_screw("1-5 ACME", 1.0)
    assert acme.mean_diameter == pytest.approx(((1 - 0.2 / 2) - 0.008 * math.sqrt(1)) * inch,
                                               abs=0.00005 * inch)       # tables: 4 places
    tr = catalogue_screw("Tr24x5", 1.0)
    assert tr.mean_diameter == pytest.approx((24 - 5 / 2) * mm, rel=1e-12)


def test_a_case_path_that_is_no_case_file_is_refused_without_reading_it(tmp_path):
    """A folder, a FIFO (reading would hang), /dev/zero (reading never ends), a huge file."""
    import os
    from leadscrew.cases import MAX_CASE_BYTES, CaseError
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    big = tmp_path / "big.toml"
    big.write_bytes(b"#" * (MAX_CASE_BYTES + 1))
    for path, why in ((tmp_path, "not a regular file"), (fifo, "not a regular file"),
                      ("/dev/zero", "not a regular file"), (tmp_path / "none.toml",
                                                            "a missing file"),
                      (big, "bytes")):
        with pytest.raises(CaseError, match=why):
            load_case(path)


def test_selection_settings_are_checked():
    """[selection] top = 0 said 'no candidate passes' while 22 did: it is refused."""
    text = (CASES / "thk_transfer.toml").read_text().replace("[selection]",
                                                             "[selection]\ntop = 0")
    with pytest.raises(InputError, match=r"selection.top: got 0, must be a whole number >= 1"):
        loads_case(text, source="thk.toml")


# --- writing a loaded case keeps its file ------------------------------------------------------

def case(name):
    return load_case(CASES / f"{name}.toml")


def test_a_loaded_case_is_written_as_its_own_file():
    """Every example case, unchanged, is written back as exactly the text it was loaded from."""
    for path in example_cases():
        c = load_case(path)
        assert dumps_case(c) == path.read_text(encoding="utf-8"), path.name


def test_a_changed_field_is_rewritten_on_its_line_with_its_comment():
    from dataclasses import replace
    c = case("thk_transfer")
    ax = c.axis()
    text = dumps_case(replace(c, axes={"main": replace(ax, axis=replace(ax.axis, mass=120.0))}))
    old, new = c.text.splitlines(), text.splitlines()
    changed = [(a, b) for a, b in zip(old, new) if a != b]
    assert len(old) == len(new) and len(changed) == 1
    assert changed[0][1].startswith('mass = "120 kg"') and changed[0][1].endswith(
        "# 60 kg table + 20 kg work")
    assert loads_case(text).axis().axis.mass == 120.0


def test_a_machine_keeps_its_defaults_and_an_axis_overrides_one():
    """machine_xyz.toml: [defaults] stay; X's own motor torque goes into [axes.X.motor]."""
    from dataclasses import replace
    c = case("machine_xyz")
    x = c.axes["X"]
    axes = dict(c.axes, X=replace(x, motor=replace(x.motor, rated_torque=2.5)))
    text = dumps_case(replace(c, axes=axes))
    assert text.startswith(c.text.rstrip("\n"))           # the file as it was, then the override
    assert "[axes.X.motor]" in text[len(c.text.rstrip()):]
    back = loads_case(text)
    assert back.axes["X"].motor.rated_torque == 2.5
    assert back.axes["Y"].motor.rated_torque == c.axes["Y"].motor.rated_torque
    assert "[defaults" in text


def test_a_change_the_file_cannot_take_is_written_afresh():
    """Clearing a value the axis inherits from [defaults] cannot be written into the file's
    text: the case is written afresh, and loads back as the case."""
    from dataclasses import replace
    c = case("machine_xyz")
    x = c.axes["X"]
    inherited = [k for k in ("life_hours", "accuracy", "resolution")
                 if getattr(x.requirements, k) is not None]
    assert inherited
    axes = dict(c.axes, X=replace(x, requirements=replace(x.requirements,
                                                           **{inherited[0]: None})))
    changed = replace(c, axes=axes)
    text = dumps_case(changed)
    assert text != c.text and "[defaults" not in text
    assert getattr(loads_case(text).axes["X"].requirements, inherited[0]) is None


def test_a_case_file_nested_thousands_deep_is_one_input_error():
    """5,000 nested arrays (tomllib recurses once per level) are refused by name, not with
    a RecursionError, wherever a case is read."""
    text = 'name = "x"\nunits = "metric"\nbad = ' + "[" * 5000 + "]" * 5000 + "\n"
    with pytest.raises(InputError, match="deep.toml: TOML: got arrays or tables nested"):
        loads_case(text, source="deep.toml")


@pytest.mark.parametrize("preload", ["1e-300 N", "0.5 N"])
def test_a_preload_between_0_and_1_N_is_refused_naming_the_field(preload):
    """A nut preload is none (0) or at least 1 N; 1e-300 N overflowed the export's lift-off
    ratio (an OverflowError traceback)."""
    text = (CASES / "vertical_axis.toml").read_text().replace('preload = "300 N"',
                                                             f'preload = "{preload}"')
    with pytest.raises(InputError, match=r"screw\.preload: got .*0, or at least 1"):
        loads_case(text, source="v.toml").axis()
