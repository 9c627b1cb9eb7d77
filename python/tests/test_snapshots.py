"""read_snapshot against files laid out as io/snapshot_file.cpp writes them."""

import tempfile
import unittest
from pathlib import Path

import numpy as np

from sfrdem import MalformedFileError, MissingFileError, read_snapshot

from .synthetic import random_doubles, snapshot_bytes

HEADER_BYTES = 124  # docs/results-folder.md: "The header is 124 bytes"


def frame_fields(n: int, with_velocities: bool, seed: int = 7) -> dict:
    """A frame whose every double is a random bit pattern and whose ids span the whole u64 range."""
    rng = np.random.default_rng(seed)
    ids = rng.integers(0, 2**64, size=n, dtype=np.uint64, endpoint=False)
    if n:
        ids[0] = 2**64 - 1  # past int64 and past float64's exact integers: must stay exact
    return dict(
        step=2**40 + 3,
        time=float(random_doubles(rng, 1)[0]),
        periodic=(True, False, True),
        box_lo=tuple(random_doubles(rng, 3)),
        box_hi=tuple(random_doubles(rng, 3)),
        wedge_angle=float(random_doubles(rng, 1)[0]),
        wedge_centre=tuple(random_doubles(rng, 3)),
        ids=ids,
        x=random_doubles(rng, (n, 3)),
        v=random_doubles(rng, (n, 3)) if with_velocities else None,
        radius=random_doubles(rng, n),
        group=rng.integers(0, 3, size=n),
    )


def same_bits(a, b) -> bool:
    """Equal as bit patterns: -0.0 differs from 0.0, and NaN would equal itself."""
    return np.array_equal(np.asarray(a, dtype=np.float64).view(np.uint64), np.asarray(b, dtype=np.float64).view(np.uint64))


class SnapshotTest(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-snapshots-")
        self.addCleanup(folder.cleanup)
        self.folder = Path(folder.name)

    def write(self, data: bytes, name: str = "snapshot.000000001.bin") -> Path:
        path = self.folder / name
        path.write_bytes(data)
        return path

    def assert_refused(self, data: bytes, *words: str) -> None:
        """The file is refused with an error naming it and saying why (each of `words`)."""
        path = self.write(data)
        with self.assertRaises(MalformedFileError) as caught:
            read_snapshot(path)
        message = str(caught.exception)
        self.assertIn(str(path), message)
        for word in words:
            self.assertIn(word, message)

    def test_every_field_reads_back_bit_for_bit(self):
        # The displacement method differences positions of frames: a reader that rounded anything
        # (or read ids as doubles) would change the measured profiles.
        for with_velocities in (False, True):
            with self.subTest(with_velocities=with_velocities):
                fields = frame_fields(500, with_velocities)
                frame = read_snapshot(self.write(snapshot_bytes(**fields)))
                self.assertEqual(frame.step, fields["step"])
                self.assertTrue(same_bits(frame.time, fields["time"]))
                self.assertEqual(frame.periodic, (True, False, True))
                self.assertTrue(same_bits(frame.box_lo, fields["box_lo"]))
                self.assertTrue(same_bits(frame.box_hi, fields["box_hi"]))
                self.assertTrue(same_bits(frame.wedge_angle, fields["wedge_angle"]))
                self.assertTrue(same_bits(frame.wedge_centre, fields["wedge_centre"]))
                self.assertEqual(frame.id.dtype, np.uint64)
                np.testing.assert_array_equal(frame.id, fields["ids"])
                self.assertEqual(frame.x.shape, (500, 3))
                self.assertTrue(same_bits(frame.x, fields["x"]))
                self.assertTrue(same_bits(frame.radius, fields["radius"]))
                if with_velocities:
                    self.assertTrue(same_bits(frame.v, fields["v"]))
                else:
                    self.assertIsNone(frame.v, "a file without velocities must not invent them")
                self.assertEqual(frame.group.dtype, np.uint8)
                np.testing.assert_array_equal(frame.group, fields["group"])
                self.assertEqual(len(frame), 500)

    def test_a_version_1_file_is_read_without_radii(self):
        # Runs begun before 18 December 2026 wrote version 1: the same frame, no radius per record.
        fields = frame_fields(50, True)
        old = read_snapshot(self.write(snapshot_bytes(**fields, version=1), "old.bin"))
        new = read_snapshot(self.write(snapshot_bytes(**fields), "new.bin"))
        self.assertIsNone(old.radius)
        self.assertTrue(same_bits(old.x, new.x))
        self.assertTrue(same_bits(old.v, new.v))
        np.testing.assert_array_equal(old.id, new.id)

    def test_a_frame_without_particles_is_read(self):
        # A silo drained empty still writes its frames; they hold no records.
        frame = read_snapshot(self.write(snapshot_bytes(**frame_fields(0, False))))
        self.assertEqual(len(frame), 0)
        self.assertEqual(frame.x.shape, (0, 3))

    def test_a_changed_byte_in_a_record_fails_the_crc(self):
        data = bytearray(snapshot_bytes(**frame_fields(20, False)))
        data[HEADER_BYTES + 41 * 5 + 12] ^= 0x01  # one bit of particle 5's x: still a valid double
        self.assert_refused(bytes(data), "CRC-32")

    def test_a_changed_byte_in_the_header_fails_the_crc(self):
        data = bytearray(snapshot_bytes(**frame_fields(20, False)))
        data[8 + 4 + 4 + 8 + 3] ^= 0x10  # inside the time
        self.assert_refused(bytes(data), "CRC-32")

    def test_a_foreign_file_is_refused_by_its_magic(self):
        data = b"SFRDEMCK" + snapshot_bytes(**frame_fields(3, False))[8:]  # a checkpoint's tag
        self.assert_refused(data, "magic")

    def test_another_format_version_is_refused_naming_it(self):
        # A version-3 file has a valid checksum of its own: the version, not the CRC, must say why.
        self.assert_refused(snapshot_bytes(**frame_fields(3, False), version=3), "version 3")

    def test_a_truncated_file_is_refused(self):
        data = snapshot_bytes(**frame_fields(10, True))
        self.assert_refused(data[:-7], "truncated")
        self.assert_refused(data[:HEADER_BYTES - 1], "truncated")

    def test_bytes_after_the_particles_are_refused(self):
        self.assert_refused(snapshot_bytes(**frame_fields(10, False)) + b"\0", "unexpected bytes")

    def test_an_unknown_group_code_is_refused(self):
        fields = frame_fields(4, False)
        fields["group"] = np.array([0, 1, 3, 2])
        self.assert_refused(snapshot_bytes(**fields), "particle 2", "group code 3")

    def test_a_missing_file_raises_file_not_found_naming_it(self):
        path = self.folder / "snapshot.000000002.bin"
        with self.assertRaises(MissingFileError) as caught:
            read_snapshot(path)
        self.assertIsInstance(caught.exception, FileNotFoundError)
        self.assertIn(str(path), str(caught.exception))


if __name__ == "__main__":
    unittest.main()
