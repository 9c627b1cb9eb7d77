"""sfrdem snapshot files (snapshots/snapshot.<step>.bin): one frame of the particles, in binary.

The frames of the displacement measurement, written during the silo's drain or the Couette's shear
every `measure.snapshot_every` tau, for `sfrdem remeasure` and for analysis like this. Format
version 2 (io/snapshot_file.hpp; docs/results-folder.md, "snapshots/"), all little-endian:

    char[8] "SFRDEMSN", u32 version (2), u32 flags (bit 0: velocities stored),
    u64 step, f64 time (tau), u32 periodic axes (bit a: axis a periodic),
    f64[3] box lo, f64[3] box hi, f64 wedge angle (radians), f64[3] wedge centre,
    u64 particle count n                                                    -- a 124-byte header
    n records: u64 id, f64[3] position, f64 radius, [f64[3] velocity], u8 group  -- 41 or 65 bytes each
    u32 CRC-32 (zlib's) of every byte before it

Version 1, which builds before 18 December 2026 wrote, is the same without the radius; it is read
too, with `radius` None.

The records are read in one step through a numpy structured dtype, so a frame of 100,000
particles reads in milliseconds. A file is refused, as sfrdem refuses it, when its magic, version,
flags, length, checksum or a group code is wrong.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import MalformedFileError, missing_as_error

MAGIC = b"SFRDEMSN"
FORMAT_VERSION = 2
READABLE_VERSIONS = (1, 2)
VELOCITIES_FLAG = 1
HEADER = struct.Struct("<8sII Q d I 3d 3d d 3d Q")
CHECKSUM = struct.Struct("<I")
GROUP_NAMES = ("mobile", "frozen", "driven")  # the group codes 0, 1, 2


def record_dtype(with_velocities: bool, version: int = FORMAT_VERSION) -> np.dtype:
    """The packed little-endian layout of one particle record of that format version."""
    fields = [("id", "<u8"), ("x", "<f8", (3,))]
    if version >= 2:
        fields.append(("radius", "<f8"))
    if with_velocities:
        fields.append(("v", "<f8", (3,)))
    fields.append(("group", "u1"))
    return np.dtype(fields)


@dataclass(frozen=True, eq=False)
class Snapshot:
    """One frame: the clock, the periodic box, and the particles in the engine's storage order.

    The order changes between frames, so match particles by `id`. Positions are the engine's, not
    unwrapped: a periodic particle is brought back into the box (or the wedge) at neighbour
    rebuilds. On a periodic axis a the period is box_hi[a] - box_lo[a]; on the other axes the
    box is the engine's domain, which need not be the scene's box.
    """

    step: int
    time: float  # tau, the simulation clock
    periodic: tuple[bool, bool, bool]
    box_lo: tuple[float, float, float]
    box_hi: tuple[float, float, float]
    wedge_angle: float  # radians; 0 when there is no wedge
    wedge_centre: tuple[float, float, float]
    id: np.ndarray  # (n,) uint64
    x: np.ndarray  # (n, 3) float64, in d
    radius: np.ndarray | None  # (n,) float64 in d, or None for a version-1 file (which holds none)
    v: np.ndarray | None  # (n, 3) float64 in d/tau, or None when the file holds no velocities
    group: np.ndarray  # (n,) uint8: 0 mobile, 1 frozen, 2 driven (GROUP_NAMES)

    def __len__(self) -> int:
        return len(self.id)


def read_snapshot(path: str | Path) -> Snapshot:
    """The frame in the snapshot file at `path`.

    Raises MissingFileError when it is not there, and MalformedFileError naming the file and the
    reason when it is not an sfrdem snapshot (wrong magic), has another format version, is
    truncated or too long, fails its CRC-32, or holds an unknown flag, axis mask or group code.
    """
    with missing_as_error(path):
        data = Path(path).read_bytes()

    def refuse(reason: str) -> MalformedFileError:
        return MalformedFileError(path, reason)

    if len(data) >= len(MAGIC) and data[: len(MAGIC)] != MAGIC:
        raise refuse(f"is not an sfrdem snapshot (wrong magic {data[:len(MAGIC)]!r}, expected {MAGIC!r})")
    if len(data) < HEADER.size:
        raise refuse(f"is truncated ({len(data)} bytes, shorter than the {HEADER.size}-byte header)")
    (_, version, flags, step, time, axes, *box, count) = HEADER.unpack_from(data)
    if version not in READABLE_VERSIONS:
        raise refuse(f"has snapshot format version {version}; this reader reads versions 1 to {FORMAT_VERSION}")
    if flags & ~VELOCITIES_FLAG:
        raise refuse(f"is corrupt (unknown flags {flags})")
    if axes > 7:
        raise refuse(f"is corrupt (periodic-axis mask {axes})")

    records = record_dtype(bool(flags & VELOCITIES_FLAG), version)
    expected = HEADER.size + count * records.itemsize + CHECKSUM.size
    if len(data) < expected:
        raise refuse(f"is truncated: {count} particles need {expected} bytes, the file has {len(data)}")
    if len(data) > expected:
        raise refuse(f"has {len(data) - expected} unexpected bytes after the particles")
    (stored,) = CHECKSUM.unpack_from(data, len(data) - CHECKSUM.size)
    computed = zlib.crc32(memoryview(data)[: len(data) - CHECKSUM.size])
    if stored != computed:
        raise refuse(f"is corrupt: CRC-32 mismatch (stored {stored:#010x}, computed {computed:#010x})")

    particles = np.frombuffer(data, dtype=records, count=count, offset=HEADER.size)
    group = np.ascontiguousarray(particles["group"], dtype=np.uint8)
    if count and group.max() >= len(GROUP_NAMES):
        bad = int(np.argmax(group >= len(GROUP_NAMES)))
        raise refuse(f"is corrupt (particle {bad} has group code {group[bad]})")
    lo, hi, wedge_angle, centre = box[0:3], box[3:6], box[6], box[7:10]
    return Snapshot(
        step=step,
        time=time,
        periodic=tuple(bool(axes >> a & 1) for a in range(3)),
        box_lo=tuple(lo),
        box_hi=tuple(hi),
        wedge_angle=wedge_angle,
        wedge_centre=tuple(centre),
        id=np.ascontiguousarray(particles["id"], dtype=np.uint64),
        x=np.ascontiguousarray(particles["x"], dtype=np.float64),
        radius=np.ascontiguousarray(particles["radius"], dtype=np.float64) if "radius" in records.names else None,
        v=np.ascontiguousarray(particles["v"], dtype=np.float64) if "v" in records.names else None,
        group=group,
    )
