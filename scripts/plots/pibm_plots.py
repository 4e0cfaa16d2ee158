# SPDX-License-Identifier: AGPL-3.0-or-later
"""What the plot scripts share: reading a run's CSV series and summary.json with clear errors, and saving
a figure atomically (a temporary file renamed into place, so a failed plot leaves no partial PNG).

Every error is an InputError naming the file and what is wrong; main() turns it into one line on stderr
and exit status 1.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display: the scripts run after batch jobs
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402


class InputError(Exception):
    """A missing or malformed input file; the message names the file and the problem."""


def read_series(path, columns):
    """The named columns of a CSV series (header line, then one row of numbers per line) as numpy
    arrays, in the order asked for."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (the run writes it; did it start?)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise InputError(f"{path}: is empty (no header line)")
    header = [name.strip() for name in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError(f"{path}: no column {', '.join(missing)} (columns: {', '.join(header)})")
    index = [header.index(c) for c in columns]
    values = []
    for number, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise InputError(f"{path}: line {number} has {len(row)} values, the header {len(header)}")
        try:
            values.append([float(row[i]) for i in index])
        except ValueError:
            raise InputError(f"{path}: line {number}: not a number in {row}") from None
    if not values:
        raise InputError(f"{path}: has a header but no samples")
    data = np.array(values, dtype=float)
    return [data[:, k] for k in range(len(columns))]


def read_summary(path):
    """summary.json as a dict."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (the run writes it; did it start?)")
    try:
        with open(path) as f:
            summary = json.load(f)
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(summary, dict):
        raise InputError(f"{path}: not a JSON object")
    return summary


def number(summary, key, path):
    """A finite number from summary.json; InputError when it is absent, null or not a number."""
    value = summary.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{path}: key '{key}' is {json.dumps(value)}, a finite number is needed")
    return float(value)


def optional_number(summary, key):
    """A finite number from summary.json, or None (absent, null: not measured)."""
    value = summary.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def save(figure, path):
    """Writes the figure as PNG: to a temporary file first, then renamed into place."""
    temporary = path + ".tmp.png"
    try:
        figure.savefig(temporary, format="png")
        os.replace(temporary, path)
    finally:
        plt.close(figure)
        if os.path.exists(temporary):
            os.remove(temporary)


def main(run, usage):
    """Runs run(argv) and maps errors to exit statuses: 2 for usage, 1 for bad input."""
    args = sys.argv[1:]
    if len(args) != 1 or args[0] in ("-h", "--help"):
        print(usage, file=sys.stderr)
        sys.exit(2)
    try:
        written = run(args[0])
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
    if written is not None:
        print(f"wrote {written}")
