"""The two errors of reading sfrdem's files, each naming the file and what is wrong with it.

A file that is not there raises `MissingFileError` (a `FileNotFoundError`); a file that is there but
is not what sfrdem writes (truncated, damaged, of another format) raises `MalformedFileError` (a
`ValueError`). Both carry the file as `.path`, so that a script going through many runs can name
the one bad file, or skip it, and go on.
"""

from __future__ import annotations

import errno
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


class MissingFileError(FileNotFoundError):
    """A file the reader needs is not there; `str()` gives the path and why it was wanted."""

    def __init__(self, path: str | Path, reason: str = "no such file") -> None:
        super().__init__(errno.ENOENT, reason, str(path))
        self.path = Path(path)

    def __str__(self) -> str:
        return f"{self.filename}: {self.strerror}"


class MalformedFileError(ValueError):
    """A file is there but cannot be what sfrdem writes; `str()` gives the path and the reason."""

    def __init__(self, path: str | Path, reason: str) -> None:
        super().__init__(f"{path}: {reason}")
        self.path = Path(path)
        self.reason = reason


@contextmanager
def missing_as_error(path: str | Path) -> Iterator[None]:
    """Turn the FileNotFoundError of opening `path` into a MissingFileError naming it."""
    try:
        yield
    except FileNotFoundError:
        raise MissingFileError(path) from None
