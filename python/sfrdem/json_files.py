"""The JSON files of a results folder (manifest.json, comparison.json, packing.json, campaign.json).

sfrdem writes a number it could not measure as `null`, which reads as None; every other number
reads back as the very double written (nlohmann::json writes the shortest exact form).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .errors import MalformedFileError, missing_as_error


def read_json(path: str | Path) -> Any:
    """The content of the JSON file at `path`; MissingFileError or MalformedFileError naming it."""
    with missing_as_error(path):
        text = Path(path).read_text(encoding="utf-8")
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise MalformedFileError(
            path, f"is not valid JSON ({error.msg} at line {error.lineno}, column {error.colno})"
        ) from None


def required(mapping: dict, key: str, path: str | Path) -> Any:
    """`mapping[key]`, or a MalformedFileError saying that the file at `path` lacks the key."""
    if not isinstance(mapping, dict) or key not in mapping:
        raise MalformedFileError(path, f"has no '{key}'")
    return mapping[key]
