"""LAMMPS text dumps: sfrdem's dump/dump.<step>.lammpstrj[.gz] and packing.dump, and LAMMPS's own.

A dump file holds one or more frames, each:

    ITEM: TIMESTEP            the step
    ITEM: NUMBER OF ATOMS     n
    ITEM: BOX BOUNDS pp ff pp one flag per axis ('pp' periodic), then one line "lo hi" per axis
    ITEM: ATOMS id type x ... the column names, then n lines of values

sfrdem writes the columns `id type x y z vx vy vz omegax omegay omegaz fx fy fz radius` (type =
1 + the group: 1 mobile, 2 frozen, 3 driven) with 17 significant digits, so every number reads
back as the very double written (io/lammps_files.cpp), and gzips each frame when
`output.compress` is set. LAMMPS's own dumps may have any columns, several frames per file,
`ITEM: TIME` and `ITEM: UNITS` lines (dump_modify time/units yes) and triclinic boxes
(`BOX BOUNDS xy xz yz ...`, three numbers per line); all of these are read.
"""

from __future__ import annotations

import gzip
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import MalformedFileError, missing_as_error

# Columns LAMMPS writes as integers (per-atom ids, types, molecule, processor, image flags) and as
# text (element names); every other column is read as float64.
INTEGER_COLUMNS = frozenset({"id", "type", "mol", "proc", "procp1", "ix", "iy", "iz"})
TEXT_COLUMNS = frozenset({"element"})


@dataclass(frozen=True, eq=False)
class DumpFrame:
    """One frame of a dump: its step, box and per-atom columns, in the file's atom order."""

    timestep: int
    box_lo: tuple[float, float, float]
    box_hi: tuple[float, float, float]
    boundary: tuple[str, str, str]  # LAMMPS's flag per axis: 'pp' periodic, 'ff', 'ss', 'fm', ...
    columns: dict[str, np.ndarray]  # in the ATOMS header's order; int64 for INTEGER_COLUMNS
    tilt: tuple[float, float, float] | None = None  # xy, xz, yz of a triclinic box (then lo, hi bound it)
    time: float | None = None  # from ITEM: TIME, when the file has it

    @property
    def periodic(self) -> tuple[bool, bool, bool]:
        """Which axes are periodic: those whose boundary flag is 'pp'."""
        return tuple(flag == "pp" for flag in self.boundary)

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def __getitem__(self, column: str) -> np.ndarray:
        return self.columns[column]

    def positions(self) -> np.ndarray:
        """The (n, 3) positions: columns x, y, z, or the unwrapped xu, yu, zu when there is no x."""
        for names in (("x", "y", "z"), ("xu", "yu", "zu")):
            if all(name in self.columns for name in names):
                return np.column_stack([self.columns[name] for name in names])
        raise KeyError(f"the frame at step {self.timestep} has neither x, y, z nor xu, yu, zu columns")


def read_dump(path: str | Path) -> list[DumpFrame]:
    """Every frame of the dump at `path`, read through gzip when the name ends in .gz.

    Raises MissingFileError when it is not there, and MalformedFileError naming the file and line
    when it is not a readable dump: a damaged gzip stream, an ITEM out of place or unknown, a
    section that ends early, a line with the wrong number of values, a value that is not a number.
    """
    opener = gzip.open if str(path).endswith(".gz") else open
    try:
        with missing_as_error(path):
            with opener(path, "rt", encoding="utf-8") as file:
                text = file.read()
    except (gzip.BadGzipFile, EOFError, zlib.error, UnicodeDecodeError) as error:
        raise MalformedFileError(path, f"cannot be read as a dump ({error})") from None
    return _Parser(path, text.splitlines()).frames()


class _Parser:
    """Reads the frames of a dump's lines, keeping the line number for its errors."""

    def __init__(self, path: str | Path, lines: list[str]) -> None:
        self.path = path
        self.lines = lines
        self.next = 0  # index of the next line to read; its line number is next + 1

    def fail(self, reason: str, line_number: int | None = None) -> MalformedFileError:
        return MalformedFileError(self.path, f"line {line_number or self.next}: {reason}")

    def take(self, what: str) -> str:
        if self.next >= len(self.lines):
            raise self.fail(f"the file ends where {what} should be")
        self.next += 1
        return self.lines[self.next - 1].strip()

    def number(self, convert, what: str):
        text = self.take(what)
        try:
            return convert(text)
        except ValueError:
            raise self.fail(f"'{text}' is not {what}") from None

    def frames(self) -> list[DumpFrame]:
        frames: list[DumpFrame] = []
        frame: dict = {}
        while self.next < len(self.lines):
            line = self.take("an ITEM line")
            if not line:
                continue
            if not line.startswith("ITEM:"):
                raise self.fail(f"expected an 'ITEM:' line, found '{line[:60]}'")
            item = line[len("ITEM:"):].strip()
            if item == "TIMESTEP":
                frame["timestep"] = self.number(int, "a timestep")
            elif item == "TIME":
                frame["time"] = self.number(float, "a time")
            elif item == "UNITS":
                self.take("the units")
            elif item == "NUMBER OF ATOMS":
                frame["atoms"] = self.number(int, "a number of atoms")
            elif item.startswith("BOX BOUNDS"):
                frame.update(self.box(item.split()[2:]))
            elif item.startswith("ATOMS"):
                frames.append(self.atoms(frame, item.split()[1:]))
                frame = {}
            else:
                raise self.fail(f"unknown item '{line}'")
        if not frames:
            raise MalformedFileError(self.path, "has no ITEM: ATOMS section: not a dump")
        return frames

    def box(self, words: list[str]) -> dict:
        triclinic = words[:3] == ["xy", "xz", "yz"]
        flags = words[3:] if triclinic else words
        if len(flags) not in (0, 3):
            raise self.fail(f"unsupported BOX BOUNDS flags '{' '.join(words)}'")
        lo, hi, tilt = [], [], []
        for axis in "xyz":
            values = self.take(f"the {axis} bounds").split()
            try:
                numbers = [float(v) for v in values]
            except ValueError:
                numbers = []
            if len(numbers) != (3 if triclinic else 2):
                raise self.fail(f"expected the {axis} bounds{' and tilt' if triclinic else ''}, found '{' '.join(values)}'")
            lo.append(numbers[0])
            hi.append(numbers[1])
            tilt.extend(numbers[2:])
        return {
            "box_lo": tuple(lo),
            "box_hi": tuple(hi),
            "boundary": tuple(flags) if flags else ("", "", ""),
            "tilt": tuple(tilt) if triclinic else None,
        }

    def atoms(self, frame: dict, names: list[str]) -> DumpFrame:
        header_line = self.next
        for needed, item in (("timestep", "TIMESTEP"), ("atoms", "NUMBER OF ATOMS"), ("box_lo", "BOX BOUNDS")):
            if needed not in frame:
                raise self.fail(f"ITEM: ATOMS without an ITEM: {item} before it")
        if not names or len(set(names)) != len(names):
            raise self.fail("the ATOMS header must name each column once")
        count = frame.pop("atoms")
        if count < 0:
            raise self.fail(f"a negative number of atoms ({count})")
        rows = self.lines[self.next : self.next + count]
        if len(rows) < count:
            raise MalformedFileError(
                self.path, f"the ATOMS section from line {header_line + 1} ends early: {len(rows)} of {count} atoms"
            )
        for k, row in enumerate(rows):
            if len(row.split()) != len(names):
                raise self.fail(f"{len(row.split())} values, but the ATOMS header names {len(names)} columns",
                                header_line + 1 + k)
        self.next += count
        return DumpFrame(columns=self.columns(names, rows, header_line + 1), **frame)

    def columns(self, names: list[str], rows: list[str], first_line: int) -> dict[str, np.ndarray]:
        kinds = [np.int64 if n in INTEGER_COLUMNS else object if n in TEXT_COLUMNS else np.float64 for n in names]
        if not rows:
            return {n: np.empty(0, dtype=str if kind is object else kind) for n, kind in zip(names, kinds)}
        layout = np.dtype([(f"c{k}", kind) for k, kind in enumerate(kinds)])
        try:
            table = np.loadtxt(rows, dtype=layout, ndmin=1, comments=None)
        except ValueError as error:
            raise MalformedFileError(self.path, f"the atoms from line {first_line} ({error})") from None
        return {
            n: table[f"c{k}"].astype(str) if kind is object else np.ascontiguousarray(table[f"c{k}"])
            for k, (n, kind) in enumerate(zip(names, kinds))
        }
