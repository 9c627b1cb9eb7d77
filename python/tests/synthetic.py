"""Files written as sfrdem's C++ writes them, for the tests to read back.

Each writer follows the C++ writer named in its docstring field by field, and none of them uses the
package, so a reader that mirrored a mistake of its own would not pass.
"""

from __future__ import annotations

import gzip
import json
import math
import struct
import zlib
from pathlib import Path

import numpy as np


def g17(value: float) -> str:
    """A double as std::ostream writes it with precision(17): C's %.17g, exact on reading back."""
    return "%.17g" % value


def random_doubles(rng: np.random.Generator, shape) -> np.ndarray:
    """Finite doubles from random bit patterns: every exponent, subnormals, signed zeros."""
    bits = rng.integers(0, 2**64, size=int(np.prod(shape)), dtype=np.uint64, endpoint=False)
    values = bits.view(np.float64)
    values = np.where(np.isfinite(values), values, -0.0)
    return values.reshape(shape)


def write_csv(path: Path, columns: dict[str, list[float]]) -> None:
    """io/csv_table.cpp: a header line, then comma-separated %.17g numbers, 'nan' when not finite."""
    names = list(columns)
    lines = [",".join(names)]
    for row in zip(*columns.values()):
        lines.append(",".join(g17(v) if math.isfinite(v) else "nan" for v in row))
    path.write_text("\n".join(lines) + "\n")


def write_json(path: Path, content) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(content, indent=2) + "\n")


def snapshot_bytes(*, step, time, periodic, box_lo, box_hi, wedge_angle, wedge_centre, ids, x, v=None, group,
                   radius=None, version=2) -> bytes:
    """io/snapshot_file.cpp write_snapshot: the documented layout, one field at a time, then the CRC-32.
    Version 2 records hold a radius (0.5 d where none is given); version 1 records none."""
    out = bytearray(b"SFRDEMSN")
    out += struct.pack("<I", version)
    out += struct.pack("<I", 1 if v is not None else 0)
    out += struct.pack("<Q", step)
    out += struct.pack("<d", time)
    out += struct.pack("<I", sum(1 << a for a in range(3) if periodic[a]))
    out += struct.pack("<3d", *box_lo)
    out += struct.pack("<3d", *box_hi)
    out += struct.pack("<d", wedge_angle)
    out += struct.pack("<3d", *wedge_centre)
    out += struct.pack("<Q", len(ids))
    for k in range(len(ids)):
        out += struct.pack("<Q", int(ids[k]))
        out += struct.pack("<3d", *x[k])
        if version >= 2:
            out += struct.pack("<d", 0.5 if radius is None else float(radius[k]))
        if v is not None:
            out += struct.pack("<3d", *v[k])
        out += struct.pack("<B", int(group[k]))
    out += struct.pack("<I", zlib.crc32(out))
    return bytes(out)


def sfrdem_dump_text(*, timestep, box_lo, box_hi, periodic, ids, group, x, v, omega, f, radius) -> str:
    """io/lammps_files.cpp write_lammps_dump: sfrdem's header and 15 columns at 17 digits."""
    lines = ["ITEM: TIMESTEP", str(timestep), "ITEM: NUMBER OF ATOMS", str(len(ids)),
             "ITEM: BOX BOUNDS" + "".join(" pp" if p else " ff" for p in periodic)]
    lines += [f"{g17(box_lo[a])} {g17(box_hi[a])}" for a in range(3)]
    lines.append("ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz fx fy fz radius")
    for k in range(len(ids)):
        numbers = [*x[k], *v[k], *omega[k], *f[k], radius[k]]
        lines.append(f"{int(ids[k])} {1 + int(group[k])} " + " ".join(g17(n) for n in numbers))
    return "\n".join(lines) + "\n"


def write_text(path: Path, text: str) -> None:
    """The text at `path`, gzipped when the name ends in .gz (as output.compress writes dumps)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    data = text.encode()
    path.write_bytes(gzip.compress(data) if path.name.endswith(".gz") else data)
