"""The CSV tables sfrdem writes, as columns of numbers.

Every measurement table (thermo.csv, profiles.csv, width.csv, flow_rate.csv,
comparison_profiles.csv, half_width_history.csv) is a header line of column names and then one
line of comma-separated numbers per row, written with 17 significant digits so that each number
reads back as the very double written, and `nan` where a number could not be measured
(io/csv_table.cpp). Reading a column as float64 gives those doubles exactly.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Iterable

import numpy as np

from .errors import MalformedFileError, missing_as_error


def read_csv(path: str | Path, text_columns: Iterable[str] = ()) -> dict[str, np.ndarray]:
    """The table at `path` as {column name: array}, in the file's column order.

    Every column is float64, counts such as `particles` or `samples` included (sfrdem keeps them
    as doubles). `nan` reads as NaN, and so does an empty cell (the study's speed_accuracy.csv
    leaves undefined numbers empty). Columns named in `text_columns` are kept as arrays of str:
    speed_accuracy.csv needs `text_columns=("variant", "knob")`. Blank lines are skipped, as
    sfrdem's own reader skips them.

    Raises MissingFileError when the file is not there, and MalformedFileError naming the file
    (and the line and column) when it has no header, repeats a column name, or has a row with
    the wrong number of cells or a cell that is not a number.
    """
    with missing_as_error(path):
        with open(path, newline="", encoding="utf-8") as file:
            lines = list(csv.reader(file))
    if not lines or not lines[0]:
        raise MalformedFileError(path, "is empty: no header line of column names")
    header = lines[0]
    repeated = sorted({name for name in header if header.count(name) > 1})
    if repeated:
        raise MalformedFileError(path, f"names the column(s) {', '.join(repeated)} more than once")

    rows: list[tuple[int, list[str]]] = []
    for line_number, cells in enumerate(lines[1:], start=2):
        if not cells:
            continue
        if len(cells) != len(header):
            raise MalformedFileError(path, f"line {line_number} has {len(cells)} cells, not {len(header)}")
        rows.append((line_number, cells))

    text = set(text_columns)
    table: dict[str, np.ndarray] = {}
    for column, name in enumerate(header):
        if name in text:
            table[name] = np.array([cells[column] for _, cells in rows], dtype=str)
        else:
            values = [_number(cells[column], path, line_number, name) for line_number, cells in rows]
            table[name] = np.array(values, dtype=np.float64)
    return table


def _number(cell: str, path: str | Path, line_number: int, column: str) -> float:
    """The number in one cell; an empty cell is NaN, anything else that is not a number an error."""
    if cell == "":
        return math.nan
    try:
        return float(cell)
    except ValueError:
        raise MalformedFileError(path, f"line {line_number}, column '{column}': '{cell}' is not a number") from None
