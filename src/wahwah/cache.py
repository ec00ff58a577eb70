"""Hash-keyed artifact cache: arrays stored once per distinct set of inputs.

The key is the SHA-256 of the inputs as canonical JSON (sorted keys, floats written with
full precision) together with the package version, so a changed input recomputes and an
unchanged one loads. Callers add ``source_digest`` of the modules that compute the
arrays to their inputs, so that a code change recomputes too. Files: ``<cache_dir>/<key>.npz`` with the inputs as metadata.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Callable

import numpy as np

from wahwah import __version__
from wahwah.io import _jsonable, read_arrays, write_arrays


def source_digest(*modules) -> str:
    """SHA-256 (16 hex digits) of the source files of ``modules``."""
    h = hashlib.sha256()
    for m in modules:
        h.update(Path(m.__file__).read_bytes())
    return h.hexdigest()[:16]


def input_key(inputs: dict) -> str:
    """24 hex digits of the SHA-256 of ``inputs`` and the wahwah version."""
    text = json.dumps({"inputs": inputs, "wahwah": __version__}, sort_keys=True, default=_jsonable)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def cached_arrays(cache_dir: str | Path | None, inputs: dict,
                  compute: Callable[[], dict[str, np.ndarray]]) -> tuple[dict[str, np.ndarray], str, bool]:
    """(arrays, key, hit): load ``<key>.npz`` if present, else compute and store it.

    ``cache_dir`` None computes without storing (hit False).
    """
    key = input_key(inputs)
    if cache_dir is None:
        return compute(), key, False
    path = Path(cache_dir) / f"{key}.npz"
    if path.exists():
        return read_arrays(path)[0], key, True
    arrays = compute()
    write_arrays(path, inputs, **arrays)
    return arrays, key, False
