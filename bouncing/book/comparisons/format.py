"""How the book writes a comparison's numbers and symbols: values at the
thesis's printed digits, rounded as the thesis rounds (half up), counts as
integers, and the thesis's symbols as math."""

from __future__ import annotations

import math
import re
from decimal import ROUND_HALF_UP, Decimal

__all__ = [
    "printed_decimals",
    "printed_unit",
    "round_to",
    "as_printed",
    "display_value",
    "math_text",
    "md_cell",
]


def printed_decimals(value, printed=None) -> int:
    """Decimals the thesis prints a value with.

    Parameters
    ----------
    value : float or int
        The value as transcribed (its shortest repr keeps the printed digits,
        but for trailing zeros).
    printed : str, optional
        The value exactly as printed, where the transcription records it.

    Returns
    -------
    int
        Number of digits after the decimal point (0 for integers).
    """
    text = printed if printed else repr(value)
    if not printed and float(value).is_integer():
        return 0  # the transcription stores printed integers as floats too
    return max(0, -Decimal(text.strip().split()[0].rstrip(")")).as_tuple().exponent)


def printed_unit(value, decimals: int) -> float:
    """One unit of the last significant printed digit.

    With decimals that is ``10**-decimals``. A printed integer's trailing
    zeros are not significant (420 has two significant figures, unit 10), but
    every value is taken to carry at least two (20 has unit 1).

    Parameters
    ----------
    value : float or int
        The value as printed.
    decimals : int
        Its printed decimals.

    Returns
    -------
    float
    """
    if decimals > 0 or not float(value).is_integer() or value == 0:
        return 10.0**-decimals
    digits = str(abs(int(value)))
    zeros = len(digits) - len(digits.rstrip("0"))
    return 10.0 ** max(0, min(zeros, len(digits) - 2))


def round_to(value, unit: float) -> Decimal:
    """``value`` rounded half up to a multiple of ``unit`` (a power of ten).

    Parameters
    ----------
    value : float or int
        The number.
    unit : float
        A power of ten, e.g. ``1e-4`` or ``10``.

    Returns
    -------
    Decimal
        Exact, so two values compare equal only when they print alike.
    """
    q = Decimal(1).scaleb(round(math.log10(unit)))
    return Decimal(repr(float(value))).quantize(q, rounding=ROUND_HALF_UP)


def as_printed(value, decimals: int) -> str:
    """A number written with ``decimals`` digits, rounded half up as the thesis does.

    Parameters
    ----------
    value : float or int
        The number.
    decimals : int
        Digits after the decimal point.

    Returns
    -------
    str
        E.g. ``as_printed(0.78125, 4) == "0.7813"`` (round-half-even would give 0.7812).
    """
    if isinstance(value, float) and not math.isfinite(value):
        return "—"
    q = Decimal(1).scaleb(-decimals)
    return str(Decimal(repr(value)).quantize(q, rounding=ROUND_HALF_UP))


_SYMBOLS = [
    (re.compile(r"\bOmega_(df|dg|st|sf|sg|g)(\d*)\b"), lambda m: rf"$\Omega_{{{m[1]}{m[2]}}}$"),
    (re.compile(r"\bomega_(a1|a2|b|c|n)\b"), lambda m: rf"$\omega_{{{m[1]}}}$"),
    (re.compile(r"\bdelta_st\b"), lambda m: r"$\delta_{st}$"),
    (re.compile(r"\bt_st\b"), lambda m: r"$t_{st}$"),
    (re.compile(r"\bC_cr\b"), lambda m: r"$C_{cr}$"),
    (re.compile(r"\b([KMC])([12])\b"), lambda m: rf"${m[1]}_{m[2]}$"),
]


def math_text(text: str) -> str:
    """The thesis's symbols in ``text`` written as MyST math.

    Parameters
    ----------
    text : str
        Plain text, e.g. ``"Omega_dg2 ~= omega_c (K2 = 570 N/m)"``.

    Returns
    -------
    str
        E.g. ``"$\\Omega_{dg2}$ ≈ $\\omega_{c}$ ($K_2$ = 570 N/m)"``.
    """
    for pattern, repl in _SYMBOLS:
        text = pattern.sub(repl, text)
    return text.replace("~=", "≈")


def display_value(c, value) -> str:
    """A thesis or book value of a comparison, written as the thesis prints it.

    Parameters
    ----------
    c : Comparison
        The comparison (its thesis value sets the digits).
    value : float, int, str or None
        The value to write.

    Returns
    -------
    str
        Labels as they are, numbers at the thesis's printed decimals (rounded
        half up), integers without decimals, None as an em dash.
    """
    if value is None:
        return "\u2014"
    if isinstance(value, str) or isinstance(c.thesis, str):
        return str(value)
    decimals = (
        c.decimals if c.decimals is not None else printed_decimals(c.thesis, c.thesis_printed)
    )
    return as_printed(value, decimals)


def md_cell(text: str) -> str:
    """A text made safe for one cell of a MyST list-table.

    Parameters
    ----------
    text : str
        The cell's text.

    Returns
    -------
    str
        The text with pipes escaped, newlines replaced by spaces and a leading
        list marker escaped ("2. Phase planes" is a page's title, not a list
        that starts at 2).
    """
    text = text.replace("|", "\\|").replace("\n", " ")
    return re.sub(r"^(\d+)([.)])(?=\s)", r"\1\\\2", re.sub(r"^([-+*])(?=\s)", r"\\\1", text))
