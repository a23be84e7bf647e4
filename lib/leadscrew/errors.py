"""The package's errors.

Every error the package raises on purpose derives from :class:`LeadScrewError`. Errors about
the caller's input also derive from the builtin :class:`ValueError`, so code that already catches
``ValueError`` keeps working, and their message always names the parameter, the value received
and what is allowed::

    lead: got 0.0 m, must be a finite number > 0
"""

__all__ = ["LeadScrewError", "InputError", "UnknownNameError", "Shown", "show_value"]


class LeadScrewError(Exception):
    """Base of every error the package raises on purpose."""


class InputError(ValueError, LeadScrewError):
    """An input is out of its allowed range, not finite, or of the wrong kind.

    Attributes
    ----------
    parameter : str
        Name of the offending parameter, as the caller spelled it.
    value : object
        The value received.
    allowed : str
        What would have been accepted.
    """

    def __init__(self, parameter, value, allowed, unit=""):
        self.parameter = parameter
        self.value = value
        self.allowed = allowed
        shown = show_value(value)
        if unit:
            shown = f"{shown} {unit}"
        super().__init__(f"{parameter}: got {shown}, {allowed}")


class UnknownNameError(InputError):
    """A name (end support, convention, class, method ...) that is not in its registry."""

    def __init__(self, parameter, value, choices):
        self.choices = tuple(choices)
        listed = ", ".join(repr(c) for c in self.choices)
        super().__init__(parameter, value, f"must be one of {listed}")


class Shown(str):
    """Text already formatted for an error message (shown as is, without quotes)."""


def show_value(value):
    """Short, readable text for a bad value (arrays show their first offender)."""
    if isinstance(value, Shown):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    text = repr(value) if isinstance(value, str) else str(value)
    if len(text) > _LONGEST:          # a 2 MB value is not echoed in full
        text = f"{text[:_LONGEST - 20]}… ({len(text):,} characters)"
    return text


#: the longest bad value an error message repeats
_LONGEST = 120
