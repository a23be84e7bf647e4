"""The end-support schematic of 01 and 02 (leadscrew.views.schematic) follows the supports
chosen."""

from leadscrew import views


def test_schematic_follows_the_chosen_supports():
    v = views.SpeedView()
    png = v.schematic_image.value
    v.controls["supports"].value = "fixed-free"
    assert v.schematic_image.value != png
    assert v._sax.get_title() == "fixed – free"

