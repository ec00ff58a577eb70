"""Speed-limit map (beyond the paper): shortest t_g of DRAG and optimised Wah-Wah against delta."""

from pathlib import Path

import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.config.configtools import ConfigError
from wahwah.config.runconfig import validate_run_config
from wahwah.control.landscape import drag_seed, make_panel, point
from wahwah.control.speed_map import detuned, evaluate_point, shortest, speed_map, table
from wahwah.control.speed_settings import (bias_point_deltas, check_settings, chunk, delta_grid, probe_settings,
                                           pulse_settings, tg_grid)
from wahwah.figures.speed_limit_map import map_frame
from wahwah.physics.device import load_device

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
RUN, DEVICE_RAW = validate_run_config(CONFIG, [str(ROOT / "config" / "config.yaml")])
DEVICE = load_device(ROOT / RUN["device"], 1)
SETTINGS = RUN["speed_map"]
PULSES, NUMERICS, PROBE = pulse_settings(RUN["pulses"]), RUN["numerics"], probe_settings(RUN["landscape"])
DELTA_1 = DEVICE.delta_MHz()  # +57 MHz, bias point 1


def cell(delta, tg, theta="pi"):
    return evaluate_point(DEVICE, delta, tg, theta, SETTINGS, PULSES, NUMERICS, PROBE)


def test_detuning_moves_only_qb_f01():
    for delta in (-150.0, -60.0, 0.0, 57.0, 123.4):
        dev = detuned(DEVICE, delta)
        assert dev.delta_MHz() == pytest.approx(delta, abs=1e-9)
        assert dev.transmons["qa"] == DEVICE.transmons["qa"] and dev.couplings == DEVICE.couplings
        assert dev.transmons["qb"].anharmonicity_MHz == DEVICE.transmons["qb"].anharmonicity_MHz
    assert detuned(DEVICE, DELTA_1).transmons["qb"].f01_GHz == pytest.approx(6.750, abs=1e-12)


def test_grids_chunks_and_bias_point_deltas():
    deltas = bias_point_deltas(DEVICE_RAW)
    assert deltas == pytest.approx({1: 57.0, 2: -60.0, 3: -81.0}, abs=1e-9)
    grid = delta_grid(SETTINGS, deltas.values())
    assert grid[0] == -150 and grid[-1] == 150 and {57.0, -60.0, -81.0} <= set(grid)
    assert len(grid) == 31 + 2  # -60 is on the 10 MHz grid already
    tgs = tg_grid(SETTINGS)
    assert tgs[0] == 8.0 and tgs[-1] == 32.0 and np.all(np.diff(tgs) == 0.5)
    parts = [chunk(grid, k, 3) for k in range(3)]
    assert sorted(np.concatenate(parts)) == sorted(grid)


def test_cross_checks_name_the_key():
    check_settings(SETTINGS, DEVICE_RAW)
    with pytest.raises(ConfigError, match="speed_map.bias_point"):
        check_settings({**SETTINGS, "bias_point": 7}, DEVICE_RAW)
    with pytest.raises(ConfigError, match="speed_map.tg_ns.max"):
        check_settings({**SETTINGS, "tg_ns": {"min": 20.0, "max": 10.0, "step": 1.0}}, DEVICE_RAW)
    with pytest.raises(ConfigError, match="speed_map.chunks"):
        check_settings({**SETTINGS, "chunks": 1000}, DEVICE_RAW)


def test_schema_rejects_a_bad_threshold(tmp_path):
    bad = {**CONFIG, "speed_map": {"max_P2b": -1.0}}
    with pytest.raises(ConfigError, match="speed_map.max_P2b"):
        validate_run_config(bad, [str(ROOT / "config" / "config.yaml")])


def test_drag_fails_at_8ns_and_meets_only_in_windows_at_57MHz():
    """|delta| = 57 MHz: DRAG fails at 8 ns (leakage and gate error), meets at 22.5 ns and 23 ns
    (a zero of its leakage, which oscillates with t_g at period ~ 2 pi/|delta|), but not at 32 ns:
    its leakage is not monotone in t_g."""
    thr = {"max_P2b": SETTINGS["max_P2b"], "max_gate_error": SETTINGS["max_gate_error"]}
    rows = speed_map(DEVICE, [DELTA_1, -DELTA_1], {**SETTINGS, "thetas": ["pi"]}, PULSES, NUMERICS, PROBE,
                     wahwah=False)
    for delta in (DELTA_1, -DELTA_1):
        by_tg = {r["tg_ns"]: r for r in rows if r["delta_MHz"] == delta}
        assert by_tg[8.0]["max_P2b"] > 0.1 and by_tg[8.0]["gate_error"] > thr["max_gate_error"]
        assert not by_tg[8.0]["meets"]
        met = [tg for tg, r in sorted(by_tg.items()) if r["meets"]]
        assert met and met[0] > 1e3 / abs(delta), "DRAG meets beyond the speed limit 2 pi/|delta| only"
        assert by_tg[32.0]["gate_error"] < thr["max_gate_error"]
    meets = {r["tg_ns"]: r["meets"] for r in rows if r["delta_MHz"] == DELTA_1}
    assert [tg for tg, m in sorted(meets.items()) if m and tg <= 32.0] == [22.5, 23.0]
    assert not meets[24.0] and not meets[32.0]


@pytest.mark.parametrize("theta", ["pi", "pi/2"])
def test_bias_point_1_matches_the_landscape_at_16ns(theta):
    """The map's cell (57 MHz, 16 ns) is the landscape's: DRAG does not meet, Wah-Wah does."""
    c = cell(DELTA_1, 16.0, theta)
    pan = make_panel(DEVICE, 16.0, theta, PULSES, NUMERICS, PROBE)  # the Fig. S3 panel of bias point 1
    ref = point(pan, 0.0, 0.0, *drag_seed(pan))
    assert c["drag"]["max_P2b"] == pytest.approx(ref["max_P2b"], rel=1e-9)
    assert c["drag"]["max_P2b"] > 0.3 and not c["drag"]["meets"]
    assert c["wahwah"]["meets"] and c["wahwah"]["Am"] != 0.0
    assert c["wahwah"]["max_P2b"] <= 1e-3 and c["wahwah"]["gate_error"] <= 1e-3


@pytest.mark.parametrize("search", ["bisect", "scan"])
def test_wahwah_never_needs_longer_than_drag(search):
    settings = {**SETTINGS, "search": search, "tg_ns": {"min": 13.0, "max": 16.0, "step": 1.0},
                "landscape": {**SETTINGS["landscape"], "n_Am": 5, "n_fm": 5, "optimiser_max_evals": 20}}
    rows = table(speed_map(DEVICE, [150.0, -81.0], settings, PULSES, NUMERICS, PROBE))
    best = {(r["theta"], r["delta_MHz"], r["envelope"]): r["shortest_tg_ns"] for r in shortest(rows)}
    assert best["pi", 150.0, "drag"] == 15.0  # a DRAG window: 14 and 16 ns miss it
    for theta in ("pi", "pi/2"):
        for delta in (150.0, -81.0):
            drag, ww = best[theta, delta, "drag"], best[theta, delta, "wahwah"]
            assert np.isnan(drag) or ww <= drag
            wahwah_rows = [r for r in rows if (r["theta"], r["delta_MHz"], r["envelope"]) == (theta, delta, "wahwah")]
            assert wahwah_rows and all(r["is_shortest"] == (r["tg_ns"] == ww) for r in wahwah_rows)
            if search == "scan":  # every visited t_g below the shortest fails
                assert all(not r["meets"] for r in wahwah_rows if r["tg_ns"] < ww)


def test_map_frame_holds_what_is_plotted():
    rows = []
    for delta, drag_tg, ww_tg in ((-60.0, 12.0, 10.0), (57.0, np.nan, 11.0)):
        for tg in (10.0, 11.0, 12.0):
            for env, first in (("drag", drag_tg), ("wahwah", ww_tg)):
                rows.append({"delta_MHz": delta, "theta": "pi", "tg_ns": tg, "envelope": env, "max_P2b": 1e-2,
                             "gate_error": 1e-4, "meets": tg >= first, "speed_limit_ns": 1e3 / abs(delta),
                             "shortest_tg_ns": first, "is_shortest": tg == first})
    frame = map_frame(pd.DataFrame(rows), {1: 57.0, 2: -60.0}, 16.0)
    short = frame[frame.layer == "shortest"].set_index(["delta_MHz", "envelope"]).tg_ns
    assert short[-60.0, "drag"] == 12.0 and short[-60.0, "wahwah"] == 10.0 and np.isnan(short[57.0, "drag"])
    assert (frame.layer == "drag_map").sum() == 6
    assert set(frame[frame.layer == "bias_point"].bias_point) == {1, 2}


def _dry_run(workdir: Path, *targets: str) -> str:
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", *targets], cwd=workdir,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout + out.stderr


def test_map_is_a_separate_target_unless_enabled(tmp_path):
    for item in ("Snakefile", "workflow", "config", "src", "profiles"):
        src = ROOT / item
        (shutil.copytree(src, tmp_path / item, symlinks=True, ignore=shutil.ignore_patterns("__pycache__"))
         if src.is_dir() else shutil.copy(src, tmp_path / item))
    assert "speed_map_chunk" not in _dry_run(tmp_path)
    named = _dry_run(tmp_path, "speed_limit_map")
    assert "speed_map_chunk" in named and "chunk2of2" in named and "fig_speed_limit_map" in named
    enable = tmp_path / "enable.yaml"
    enable.write_text(yaml.safe_dump({"speed_map": {"enabled": True, "chunks": 3}}))
    assert "chunk3of3" in _dry_run(tmp_path, "--configfile", str(enable))
