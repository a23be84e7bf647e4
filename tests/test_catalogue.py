"""The screw catalogues (leadscrew.catalogue): which rows become entries, what is estimated, and
finding a screw by its designation."""

import csv

import pytest

from leadscrew import InputError
from leadscrew.catalogue import THREAD_FRICTION, catalogue, catalogue_screw, catalogue_screws
from leadscrew.data import data_dir
from leadscrew.units import inch, lbf, mm


@pytest.fixture(scope="module")
def entries():
    return {e.designation: e for e in catalogue()}


def ball_rows():
    with open(data_dir() / "ball_screws.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_thks_wtf2040_is_the_selection_examples_screw():
    """THK General Catalog, selection example "High-speed Transfer Equipment": WTF2040-2,
    lead 40 mm, root 17.5 mm, ball centre 20.75 mm, Ca = 5.4 kN, C0a = 13.6 kN."""
    s = catalogue_screw("THK WTF2040-2", 1.2)
    assert (s.kind, s.length, s.lead, s.root_diameter, s.ball_center_diameter) == \
        pytest.approx(("ball", 1.2, 40 * mm, 17.5 * mm, 20.75 * mm))
    assert (s.dynamic_rating, s.static_rating, s.rating_basis) == (5400.0, 13600.0, "1e6 rev")
    assert catalogue_screw("wtf2040-2", 1.2) == s          # maker's name, case: ignored


def test_ball_rows_without_a_root_diameter_or_static_rating_are_skipped(entries):
    """The article's two unnamed 1-in ball screws give neither; every other row is an entry."""
    rows = ball_rows()
    skipped = [r["designation"] for r in rows if not r["root_mm"] or not r["static_N"]]
    assert skipped == ["1.000 x 0.200 ball screw (article)",
                       "1.000 x 0.500 ball screw, 2 starts (article)"]
    balls = {d for d, e in entries.items() if e.kind == "ball"}
    assert balls == {r["designation"] for r in rows} - set(skipped)


def test_what_a_hiwin_row_does_not_list_is_taken_and_said(entries):
    """No ball-centre diameter: HIWIN's DN uses the nominal size d0 of the code (R16 -> 16 mm);
    no starts: 1. Each estimate is in the entry's notes."""
    e = entries["HIWIN R16-20K2-FSCDIN"]
    assert e.spec["ball_center_diameter"] == pytest.approx(16 * mm)
    assert e.spec["starts"] == 1
    assert e.notes == ("ball-centre diameter taken as the nominal size 16 mm",
                       "starts not listed, taken as 1")
    assert entries["THK WTF2040-2"].spec["ball_center_diameter"] == pytest.approx(20.75 * mm)
    assert entries["HIWIN R20-20K4-DFSCDIN"].spec["starts"] == 2


def test_accuracy_classes_are_iso_3408_grades(entries):
    """HIWIN 'T7' is ISO 3408 class 7; 'T5/T7' offers both and the better T5 is taken; THK's
    example gives none."""
    def grade(designation):
        spec = entries[designation].spec
        return spec["accuracy_grade"], spec["accuracy_standard"]

    assert grade("HIWIN R16-20K2-FSCDIN") == ("7", "ISO 3408")
    assert grade("HIWIN R16-05T3-DEB") == ("T5", "ISO 3408")
    assert grade("THK WTF2040-2") == (None, None)


def test_a_thread_gives_one_entry_per_nut_material_with_an_estimated_rating(entries):
    """The article rates a bronze nut 1,250 lb and a resin nut 625 lb on its 1-in, 0.125-in-lead
    Acme (mean diameter 1 − 0.125/2 = 0.9375 in); a 1-5 Acme's mean diameter as the catalogue
    takes it, (1 + 0.78)/2 = 0.89 in, scales them by (0.89/0.9375)²."""
    bronze, resin = entries["1-5 ACME-2G (bronze nut)"], entries["1-5 ACME-2G (resin nut)"]
    scale = (0.89 / 0.9375) ** 2
    assert bronze.spec["nut_rating"] == pytest.approx(1250 * lbf * scale, rel=1e-12)
    assert resin.spec["nut_rating"] == pytest.approx(625 * lbf * scale, rel=1e-12)
    assert bronze.spec["friction"] == THREAD_FRICTION == 0.15
    assert bronze.spec["root_diameter"] == pytest.approx(0.78 * inch)
    assert bronze.spec["pitch_diameter"] == pytest.approx(0.8920 * inch)      # 2G pitch max
    assert "estimated" in bronze.notes[0] and bronze.maker == "ASME B1.5 2G"
    tr = entries["Tr20x4 (bronze nut)"]
    assert tr.maker == "ISO 2904" and tr.spec["lead"] == pytest.approx(4 * mm)
    only_resin = catalogue(["resin"])
    assert not any("(bronze nut)" in e.designation for e in only_resin)


def test_catalogue_screws_filters_kinds_and_gives_the_length():
    screws = catalogue_screws(0.8, kinds=("trapezoidal",), nut_materials=("bronze",),
                              friction=0.1)
    assert screws and {s.kind for s in screws} == {"trapezoidal"}
    assert {s.length for s in screws} == {0.8} and {s.friction for s in screws} == {0.1}


def test_a_thread_is_found_without_its_class_of_fit_and_nut():
    s = catalogue_screw("1-5 ACME", 1.0)
    assert s.designation == "1-5 ACME-2G (bronze nut)" and s.nut_material == "bronze"
    assert catalogue_screw("1-5 ACME-2G", 1.0, nut_material="resin").nut_material == "resin"
    assert catalogue_screw("Tr 20x4", 1.0).designation == "Tr20x4 (bronze nut)"


def test_a_designation_that_is_not_there_names_the_nearest():
    with pytest.raises(InputError) as e:
        catalogue_screw("THK WTF2041-2", 1.0)
    assert e.value.parameter == "designation"
    assert "is not in the catalogues; did you mean 'THK WTF2040-2'" in str(e.value)
    with pytest.raises(InputError, match="^designation: got '  ', must be a catalogue"):
        catalogue_screw("  ", 1.0)
    with pytest.raises(InputError, match="^nut_material: got 'steel', must be one of"):
        catalogue(["steel"])
