"""Artifact writing: atomic files with a JSON metadata sidecar (parameters, versions, seed)."""

from __future__ import annotations

import json
import os
import platform
import tempfile
import zipfile
from contextlib import contextmanager
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from wahwah import __version__


_UMASK = os.umask(0)
os.umask(_UMASK)


@contextmanager
def atomic_path(path: str | Path):
    """Yield a temporary path beside ``path``; move it into place only on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp's 0600 would hide results from the user's group on a cluster
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def versions() -> dict[str, str]:
    """Versions of wahwah, Python and the numerical packages (read from their metadata: importing QuTiP
    costs seconds, and every job that writes a table calls this; read once per process, ~30 ms each time)."""
    return dict(_versions())


@lru_cache(maxsize=1)
def _versions() -> tuple[tuple[str, str], ...]:
    packages = ("numpy", "scipy", "qutip", "pandas", "matplotlib")
    return (("wahwah", __version__), ("python", platform.python_version()),
            *((name, metadata.version(name)) for name in packages))


def _jsonable(obj: Any):
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.floating,)):
        return float(obj)
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def write_json(path: str | Path, data: dict) -> None:
    """Write ``data`` as indented JSON, atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=_jsonable) + "\n")


def metadata_path(path: str | Path) -> Path:
    """Sidecar of an artifact: ``name.ext`` -> ``name.ext.json``."""
    return Path(f"{path}.json")


def write_table(path: str | Path, frame: pd.DataFrame, meta: dict | None = None) -> None:
    """Write a tidy CSV atomically, with a metadata sidecar if ``meta`` is given."""
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.10g")
    if meta is not None:
        write_json(metadata_path(path), {"parameters": meta, "versions": versions()})


def write_arrays(path: str | Path, meta: dict | None = None, **arrays: np.ndarray) -> None:
    """Write arrays to ``.npz`` atomically, metadata embedded as JSON under ``_meta``."""
    payload = dict(arrays)
    payload["_meta"] = np.array(json.dumps({"parameters": meta or {}, "versions": versions()},
                                           default=_jsonable))
    with atomic_path(path) as tmp:
        _savez_reproducible(tmp, payload)


# numpy.savez stamps every member with the wall-clock time; a fixed stamp makes the bytes a function of the data
_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)


def _savez_reproducible(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """``numpy.savez_compressed`` with fixed member timestamps (same arrays, same bytes)."""
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, value in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(value), allow_pickle=False)


def read_arrays(path: str | Path) -> tuple[dict[str, np.ndarray], dict]:
    """Arrays and metadata of an ``.npz`` written by :func:`write_arrays`."""
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files if k != "_meta"}
        meta = json.loads(str(data["_meta"])) if "_meta" in data.files else {}
    return arrays, meta


SCORECARD_COLUMNS = ["quantity", "paper_value", "simulated_value", "unit", "source"]


def scorecard_rows(rows: list[dict]) -> pd.DataFrame:
    """Scorecard rows with the contract columns (extra columns kept after them)."""
    frame = pd.DataFrame(rows)
    missing = [c for c in SCORECARD_COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(f"scorecard rows lack columns {missing}")
    extra = [c for c in frame.columns if c not in SCORECARD_COLUMNS]
    return frame[SCORECARD_COLUMNS + extra]
