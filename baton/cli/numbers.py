"""Argparse types for numbers with a range, so a bad value is a usage error naming the option
(exit 2) before anything is sent or loaded."""

from __future__ import annotations

import argparse
import math


def seconds(text: str) -> float:
    """A duration in seconds, > 0; ``inf`` waits as long as it takes."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if math.isnan(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: seconds must be > 0 (inf: no limit)")
    return value
