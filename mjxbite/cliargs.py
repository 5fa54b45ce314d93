"""Argument types shared by the command lines (argparse ``type=``): a bad number names the flag.

Python's ``float`` reads "nan" and "inf"; no option of mjxbite means either, and a NaN slips past
every ``<= 0`` check (``head build --young nan`` built a head without elasticity).
"""

from __future__ import annotations

import argparse
import math

__all__ = ["finite_float", "nonnegative_int", "positive_int"]


def finite_float(text: str) -> float:
    """A finite float (argparse says which option got what)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def _int_at_least(text: str, lowest: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < lowest:
        raise argparse.ArgumentTypeError(f"expected a whole number >= {lowest}, got {text!r}")
    return value


def nonnegative_int(text: str) -> int:
    """A whole number >= 0 (0 often means "all" or "as many as there are")."""
    return _int_at_least(text, 0)


def positive_int(text: str) -> int:
    """A whole number >= 1."""
    return _int_at_least(text, 1)
