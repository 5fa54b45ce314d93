"""Argument types shared by the command lines (argparse ``type=``): a bad number names the flag.

Python's ``float`` reads "nan" and "inf"; no option of mjxbite means either, and a NaN slips past
every ``<= 0`` check (``head build --young nan`` built a head without elasticity).
"""

from __future__ import annotations

import argparse
import math

__all__ = ["finite_float"]


def finite_float(text: str) -> float:
    """A finite float (argparse says which option got what)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value
