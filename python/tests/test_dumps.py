"""read_dump against sfrdem's own dumps (io/lammps_files.cpp) and dumps as LAMMPS writes them."""

import gzip
import tempfile
import unittest
from pathlib import Path

import numpy as np

from sfrdem import MalformedFileError, MissingFileError, read_dump

from .synthetic import random_doubles, sfrdem_dump_text, write_text

SFRDEM_COLUMNS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "fx", "fy", "fz", "radius"]

# A LAMMPS dump of two frames with dump_modify units/time yes, a triclinic box, a text column and
# unwrapped positions: what `dump custom` writes, not what sfrdem writes.
LAMMPS_DUMP = """\
ITEM: UNITS
lj
ITEM: TIME
0.5
ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS xy xz yz pp pp fm
-1.0 11.0 0.5
0.0 10.0 0.0
0.0 20.0 0.0
ITEM: ATOMS id element xu yu zu c_stress[1]
7 C 1.25 2.5 3.75 -0.125
3 Si 4.0 5.0 6.0 1e-300
ITEM: TIME
0.75
ITEM: TIMESTEP
150
ITEM: NUMBER OF ATOMS
1
ITEM: BOX BOUNDS xy xz yz pp pp fm
-1.0 11.0 0.5
0.0 10.0 0.0
0.0 20.0 0.0
ITEM: ATOMS id element xu yu zu c_stress[1]
7 C 1.5 2.5 3.0 0.25
"""


def sfrdem_frame(n: int, seed: int = 3) -> dict:
    rng = np.random.default_rng(seed)
    return dict(
        timestep=123456789,
        box_lo=(-6.0, 0.0, -2.0),
        box_hi=(6.0, 3.0, 131.0),
        periodic=(False, True, False),
        ids=rng.permutation(n) + 1,
        group=rng.integers(0, 3, size=n),
        x=random_doubles(rng, (n, 3)),
        v=random_doubles(rng, (n, 3)),
        omega=random_doubles(rng, (n, 3)),
        f=random_doubles(rng, (n, 3)),
        radius=np.full(n, 0.5),
    )


class DumpTest(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-dumps-")
        self.addCleanup(folder.cleanup)
        self.folder = Path(folder.name)

    def write(self, text: str, name: str = "dump.lammpstrj") -> Path:
        path = self.folder / name
        write_text(path, text)
        return path

    def assert_refused(self, text: str, *words: str) -> None:
        path = self.write(text)
        with self.assertRaises(MalformedFileError) as caught:
            read_dump(path)
        self.assertIn(str(path), str(caught.exception))
        for word in words:
            self.assertIn(word, str(caught.exception))

    def test_sfrdem_dumps_read_back_exactly_plain_and_gzipped(self):
        # sfrdem writes 17 significant digits so that a packing.dump restarts a run from the very
        # same state; the reader must give back the very doubles, through gzip too.
        fields = sfrdem_frame(300)
        for name in ("dump.000000001.lammpstrj", "dump.000000001.lammpstrj.gz"):
            with self.subTest(name=name):
                (frame,) = read_dump(self.write(sfrdem_dump_text(**fields), name))
                self.assertEqual(frame.timestep, 123456789)
                self.assertEqual(frame.boundary, ("ff", "pp", "ff"))
                self.assertEqual(frame.periodic, (False, True, False))
                self.assertEqual((frame.box_lo, frame.box_hi), ((-6.0, 0.0, -2.0), (6.0, 3.0, 131.0)))
                self.assertIsNone(frame.tilt)
                self.assertEqual(list(frame.columns), SFRDEM_COLUMNS)
                self.assertEqual(len(frame), 300)
                self.assertEqual(frame["id"].dtype, np.int64)
                np.testing.assert_array_equal(frame["id"], fields["ids"])
                np.testing.assert_array_equal(frame["type"], fields["group"] + 1)
                for columns, expected in (("x y z", "x"), ("vx vy vz", "v"), ("omegax omegay omegaz", "omega"),
                                          ("fx fy fz", "f")):
                    read = np.column_stack([frame[c] for c in columns.split()])
                    np.testing.assert_array_equal(read.view(np.uint64), fields[expected].view(np.uint64))
                np.testing.assert_array_equal(frame.positions(), fields["x"])

    def test_lammps_dumps_with_several_frames_and_any_columns(self):
        first, second = read_dump(self.write(LAMMPS_DUMP))
        self.assertEqual((first.timestep, first.time, second.timestep, second.time), (100, 0.5, 150, 0.75))
        self.assertEqual(first.tilt, (0.5, 0.0, 0.0))
        self.assertEqual(first.boundary, ("pp", "pp", "fm"))
        self.assertEqual(first.periodic, (True, True, False))
        self.assertEqual(list(first.columns), ["id", "element", "xu", "yu", "zu", "c_stress[1]"])
        self.assertEqual(first["element"].tolist(), ["C", "Si"])
        self.assertEqual(first["c_stress[1]"].tolist(), [-0.125, 1e-300])
        # Without x, y, z the unwrapped xu, yu, zu are the positions (as `sfrdem measure` takes them).
        np.testing.assert_array_equal(first.positions(), [[1.25, 2.5, 3.75], [4.0, 5.0, 6.0]])
        np.testing.assert_array_equal(second.positions(), [[1.5, 2.5, 3.0]])

    def test_a_box_without_flags_is_not_periodic(self):
        # Old LAMMPS wrote "ITEM: BOX BOUNDS" alone; sfrdem's reader then takes no axis as periodic.
        text = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS\n0 1\n0 1\n0 1\nITEM: ATOMS id x y z\n1 0.5 0.5 0.5\n"
        (frame,) = read_dump(self.write(text))
        self.assertEqual(frame.periodic, (False, False, False))

    def test_a_frame_without_atoms_has_its_columns_empty(self):
        text = sfrdem_dump_text(**sfrdem_frame(0))
        (frame,) = read_dump(self.write(text))
        self.assertEqual(len(frame), 0)
        self.assertEqual(list(frame.columns), SFRDEM_COLUMNS)
        self.assertEqual(frame.positions().shape, (0, 3))

    def test_an_atoms_section_that_ends_early_is_refused(self):
        text = sfrdem_dump_text(**sfrdem_frame(5))
        self.assert_refused(text.rsplit("\n", 3)[0] + "\n", "ends early", "3 of 5 atoms")

    def test_a_row_with_too_few_values_is_refused_naming_its_line(self):
        lines = sfrdem_dump_text(**sfrdem_frame(5)).splitlines()
        lines[11] = lines[11].rsplit(" ", 1)[0]  # the third atom (line 12) loses its radius
        self.assert_refused("\n".join(lines) + "\n", "line 12", "14 values", "15 columns")

    def test_a_value_that_is_not_a_number_is_refused(self):
        lines = sfrdem_dump_text(**sfrdem_frame(5)).splitlines()
        lines[9] = lines[9].replace(" 0.5", " 0.5x")
        self.assert_refused("\n".join(lines) + "\n", "0.5x")

    def test_atoms_before_the_header_items_are_refused(self):
        self.assert_refused("ITEM: TIMESTEP\n1\nITEM: ATOMS id x y z\n", "without an ITEM: NUMBER OF ATOMS")

    def test_a_file_without_frames_is_refused(self):
        self.assert_refused("", "no ITEM: ATOMS")
        self.assert_refused("id,x,y,z\n1,2,3,4\n", "ITEM")

    def test_a_damaged_gzip_file_is_refused(self):
        path = self.folder / "dump.000000001.lammpstrj.gz"
        path.write_bytes(gzip.compress(sfrdem_dump_text(**sfrdem_frame(50)).encode())[:-20])
        with self.assertRaises(MalformedFileError) as caught:
            read_dump(path)
        self.assertIn(str(path), str(caught.exception))

    def test_a_missing_file_raises_file_not_found_naming_it(self):
        path = self.folder / "dump.000000009.lammpstrj.gz"
        with self.assertRaises(MissingFileError) as caught:
            read_dump(path)
        self.assertIsInstance(caught.exception, FileNotFoundError)
        self.assertIn(str(path), str(caught.exception))


if __name__ == "__main__":
    unittest.main()
