"""The data tables (leadscrew.data): where they are found, and that the material constants are
the sources' own numbers, converted here by hand."""

import pytest

from leadscrew import UnknownNameError
from leadscrew.data import data_dir, material, materials, table, table_names

PSI = 6894.757293168                    # Pa: 1 lbf / (0.0254 m)², lbf = 4.4482216152605 N
LB_PER_IN3 = 0.45359237 / 0.0254 ** 3   # kg/m³ per lb/in³


def test_the_data_folder_is_beside_the_package_and_lists_its_tables():
    assert (data_dir() / "materials.csv").is_file() and (data_dir() / "cases").is_dir()
    assert {"materials", "end_fixity", "acme_threads", "trapezoidal_threads",
            "ball_screws", "lead_accuracy"} <= set(table_names())
    assert list(table_names()) == sorted(table_names())


def test_leadscrew_data_overrides_the_folder(tmp_path, monkeypatch):
    (tmp_path / "materials.csv").write_text(
        "material,modulus_Pa,shear_modulus_Pa,density_kg_m3,expansion_per_K,source\n"
        "unobtainium,1e12,4e11,1000,1e-6,made up\n", encoding="utf-8")
    monkeypatch.setenv("LEADSCREW_DATA", str(tmp_path))
    assert data_dir() == tmp_path and table_names() == ("materials",)
    assert material("unobtainium")["modulus"] == 1e12


def test_the_articles_steel_is_30e6_psi_and_0_283_lb_per_cubic_inch():
    """Machine Design (2009) / Machinery's Handbook: E = 30·10⁶ psi, w = 0.283 lb/in³."""
    steel = material("steel")
    assert steel["modulus"] == pytest.approx(30e6 * PSI, rel=1e-4)
    assert steel["density"] == pytest.approx(0.283 * LB_PER_IN3, rel=1e-4)
    assert steel["shear_modulus"] == 79.3e9 and steel["expansion"] == 11.7e-6  # Shigley A-5


def test_the_catalogues_steels_are_their_printed_constants():
    """THK: E = 2.06·10⁵ N/mm², γ = 7.85·10⁻⁶ kg/mm³; HIWIN: E = 2.1·10⁵ N/mm² (1 N/mm² = 1 MPa,
    1 kg/mm³ = 10⁹ kg/m³)."""
    assert material("steel-thk")["modulus"] == pytest.approx(2.06e5 * 1e6)
    assert material("steel-thk")["density"] == pytest.approx(7.85e-6 * 1e9)
    assert material("steel-hiwin")["modulus"] == pytest.approx(2.1e5 * 1e6)


def test_every_material_is_physical():
    """E > G > E/3 (Poisson's ratio ν = E/(2G) − 1 between 0 and 0.5) for each metal."""
    for name, m in materials().items():
        nu = m["modulus"] / (2 * m["shear_modulus"]) - 1
        assert 0.2 < nu < 0.4, name
        assert 1000 < m["density"] < 10000 and 0 < m["expansion"] < 30e-6 and m["source"]


def test_unknown_tables_and_materials_are_refused_with_the_list():
    with pytest.raises(UnknownNameError) as e:
        table("no_such_table")
    assert e.value.parameter == "table" and "materials" in e.value.choices
    with pytest.raises(UnknownNameError, match="^material: got 'bronze', must be one of 'steel'"):
        material("bronze")


def test_a_table_is_its_rows_as_written():
    rows = table("materials")
    assert isinstance(rows, tuple) and rows[0]["material"] == "steel"
    assert rows[0]["modulus_Pa"] == "2.0684e11"            # strings, as written
