"""Artifacts: atomic, readable by the user's group as the umask allows, and the same bytes for the same data."""

import os
import stat
import zipfile

import numpy as np
import pandas as pd
import pytest

from wahwah.io import atomic_path, read_arrays, write_arrays, write_table


def test_failed_write_leaves_nothing(tmp_path):
    target = tmp_path / "t.csv"
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("killed")
    assert list(tmp_path.iterdir()) == []


def test_outputs_follow_the_umask_not_mkstemps_0600(tmp_path):
    write_table(tmp_path / "t.csv", pd.DataFrame({"a": [1]}), {"k": 1})
    umask = os.umask(0)
    os.umask(umask)
    for name in ("t.csv", "t.csv.json"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o666 & ~umask


def test_npz_has_no_timestamp_and_reads_back(tmp_path):
    arrays = {"x": np.arange(4.0), "m": np.eye(2, dtype=complex)}
    write_arrays(tmp_path / "a.npz", {"seed": 1}, **arrays)
    write_arrays(tmp_path / "b.npz", {"seed": 1}, **arrays)
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    with zipfile.ZipFile(tmp_path / "a.npz") as z:
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
    back, meta = read_arrays(tmp_path / "a.npz")
    assert meta["parameters"] == {"seed": 1} and all(np.array_equal(back[k], v) for k, v in arrays.items())
