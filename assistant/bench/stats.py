"""Order statistics for the benchmarks (one home: the text and the voice benchmarks use it)."""

from __future__ import annotations

from collections.abc import Sequence


def percentile(values: Sequence[float], q: float) -> float:
    """The ``q`` quantile (0..1) of ``values``, linearly interpolated between the nearest ranks
    (numpy's default); NaN for no values.

    >>> percentile([1, 2, 3, 4, 5], 0.5), percentile([1, 2, 3, 4], 0.5)
    (3.0, 2.5)
    """
    xs = sorted(values)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(xs) - 1)
    return float(xs[lo] + (xs[hi] - xs[lo]) * (k - lo))


__all__ = ["percentile"]
