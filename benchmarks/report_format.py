# SPDX-License-Identifier: AGPL-3.0-or-later
"""What the benchmarks' report scripts share: numbers in their Markdown tables."""


def number(value, digits=3):
    """A table cell: '-' for a value not measured, floats to `digits` significant digits."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)
