# SPDX-License-Identifier: AGPL-3.0-or-later
"""What the benchmarks' report scripts share: numbers in their Markdown tables, Richardson extrapolation."""


def number(value, digits=3):
    """A table cell: '-' for a value not measured, floats to `digits` significant digits."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def richardson(h1, h2, h3, f1, f2, f3):
    """Richardson extrapolation from three grids h1 < h2 < h3 (values f1, f2, f3): the order p solving
    (f3 - f2) / (f2 - f1) = (h3^p - h2^p) / (h2^p - h1^p) by bisection on [0.5, 4], and the limit
    f1 - (f2 - f1) h1^p / (h2^p - h1^p), as (limit, order). None unless the differences have the same sign
    (monotone) and the order lies in [0.5, 4]: outside it the grids are not in the asymptotic range, and
    an extrapolation with a tiny order would run far off (the finest grid is the reference then)."""
    d21, d32 = f2 - f1, f3 - f2
    if not d21 * d32 > 0.0:
        return None
    ratio = d32 / d21

    def g(p):
        return (h3**p - h2**p) / (h2**p - h1**p) - ratio

    lo, hi = 0.5, 4.0
    if g(lo) * g(hi) > 0.0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0.0:
            hi = mid
        else:
            lo = mid
    order = 0.5 * (lo + hi)
    return f1 - d21 * h1**order / (h2**order - h1**order), order
