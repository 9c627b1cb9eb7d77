"""read_csv against tables written as io/csv_table.cpp writes them."""

import math
import tempfile
import unittest
from pathlib import Path

import numpy as np

from sfrdem import MalformedFileError, MissingFileError, read_csv

from .synthetic import random_doubles, write_csv


class CsvTableTest(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-csv-")
        self.addCleanup(folder.cleanup)
        self.folder = Path(folder.name)

    def write(self, text: str, name: str = "table.csv") -> Path:
        path = self.folder / name
        path.write_text(text)
        return path

    def assert_refused(self, text: str, *words: str) -> None:
        path = self.write(text)
        with self.assertRaises(MalformedFileError) as caught:
            read_csv(path)
        self.assertIn(str(path), str(caught.exception))
        for word in words:
            self.assertIn(word, str(caught.exception))

    def test_numbers_read_back_as_the_very_doubles_written(self):
        # 17 digits are written so that a run measured again from its files (flow_rate.csv) gives
        # the run's own numbers: the reader must not lose the last bit.
        values = random_doubles(np.random.default_rng(11), 2000)
        path = self.folder / "thermo.csv"
        write_csv(path, {"time": list(values), "particles": [400.0] * 1999 + [math.nan]})
        table = read_csv(path)
        self.assertEqual(list(table), ["time", "particles"])
        self.assertEqual(table["time"].dtype, np.float64)
        np.testing.assert_array_equal(table["time"].view(np.uint64), values.view(np.uint64))
        self.assertEqual(table["particles"][0], 400.0)
        self.assertTrue(math.isnan(table["particles"][-1]), "'nan' marks a number that could not be measured")

    def test_a_table_without_rows_keeps_its_columns(self):
        # A profile with no bins, or a thermo.csv just started, is a header alone.
        table = read_csv(self.write("z,x,v_down\n"))
        self.assertEqual(list(table), ["z", "x", "v_down"])
        self.assertTrue(all(column.shape == (0,) for column in table.values()))

    def test_text_columns_and_empty_cells_of_the_study_table(self):
        # speed_accuracy.csv quotes its knob (which may hold commas) and leaves undefined cells empty.
        text = 'variant,knob,finished,speedup\nreference,"",1,\nsoft,"contact.kn=2e4, dt=1e-3",1,3.5\n'
        table = read_csv(self.write(text, "speed_accuracy.csv"), text_columns=("variant", "knob"))
        self.assertEqual(table["variant"].tolist(), ["reference", "soft"])
        self.assertEqual(table["knob"].tolist(), ["", "contact.kn=2e4, dt=1e-3"])
        self.assertTrue(math.isnan(table["speedup"][0]))
        self.assertEqual(table["speedup"][1], 3.5)

    def test_blank_lines_are_skipped_as_sfrdem_skips_them(self):
        table = read_csv(self.write("z,width2\n2,3.5\n\n3,4.5\n"))
        np.testing.assert_array_equal(table["z"], [2.0, 3.0])

    def test_a_row_with_the_wrong_number_of_cells_is_refused_naming_its_line(self):
        self.assert_refused("z,x,v_down\n1,2,3\n1,2\n", "line 3", "2 cells, not 3")

    def test_a_cell_that_is_not_a_number_is_refused_naming_line_and_column(self):
        self.assert_refused("z,x\n1,2\n1,two\n", "line 3", "'x'", "'two'")

    def test_an_empty_file_is_refused(self):
        self.assert_refused("", "empty")

    def test_a_repeated_column_name_is_refused(self):
        # Columns are returned by name: a repeated one would silently hide the other.
        self.assert_refused("z,z\n1,2\n", "z")

    def test_a_missing_file_raises_file_not_found_naming_it(self):
        path = self.folder / "width.csv"
        with self.assertRaises(MissingFileError) as caught:
            read_csv(path)
        self.assertIsInstance(caught.exception, FileNotFoundError)
        self.assertIn(str(path), str(caught.exception))


if __name__ == "__main__":
    unittest.main()
