"""Robust design (optimal.robust_MHz, `wahwah design --robust-MHz`): the worst case over delta +- D of the
Wah-Wah and optimal pulses, its exact gradient, its D = 0 limit, and its bad input."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.cli import main
from wahwah.config.devicefile import load_device_file
from wahwah.control import optimal
from wahwah.control.landscape import (delta_offsets, envelopes, grid_axes, landscape, leakage, make_panel,
                                      shifted_panel, worst_leakage)
from wahwah.control.optimiser import optimise
from wahwah.control.optima import optimum_row, robust_optimum
from wahwah.physics.device import load_device, resolve
from wahwah.physics.parameters import with_parameters
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples

from test_optimal import CONFIG, RATE, SETTINGS, drag, panel

ROOT = Path(__file__).resolve().parents[1]
PAPER = "config/devices/vesterinen2014.yaml"
ROBUST = {**SETTINGS, "robust_MHz": 2.0, "robust_points": 3}


def test_offset_panel_is_the_delta_offset_parameter():
    """Q_b's f12 moved by o (f01 kept) is the device with delta_offset_MHz = o: the same leakage; Q_a untouched."""
    pan = panel(n_phases=24)
    raw = load_device_file(ROOT / PAPER)
    moved = make_panel(resolve(with_parameters(raw, {"delta_offset_MHz": 3.0}), 1), 16.0, "pi", CONFIG["pulses"],
                       CONFIG["numerics"], {**CONFIG["landscape"], "n_phases": 24})
    assert np.array_equal(shifted_panel(pan, 3.0).op_a.h0, pan.op_a.h0)
    env = envelopes(pan, [0.9], [12.5])
    ours = worst_leakage(pan, env, [0.2], [0.9], [3.0])
    assert ours == pytest.approx(leakage(moved, env, [0.2], [0.9])[0], rel=1e-9)
    assert list(delta_offsets(0.0, 5)) == [0.0] and list(delta_offsets(2.0, 5)) == [-2.0, -1.0, 0.0, 1.0, 2.0]


def test_robust_gradient_matches_central_differences():
    """With D > 0 (three offsets) the GRAPE gradient is still exact, and the objective's worst case is the max of
    the engine's numbers at the offsets."""
    pan = panel()
    obj = optimal.Objective(pan, 4, 60.0 / MHZ_PER_RAD_NS, 1.0, 16.0, RATE, (-2.0, 0.0, 2.0))
    x = obj.project(*drag(pan)) + 0.05 * np.random.default_rng(1).standard_normal(8)
    t = obj.terms(x)
    eps = 1e-6
    fd = np.array([(obj.terms(x + eps * e)["value"] - obj.terms(x - eps * e)["value"]) / (2 * eps)
                   for e in np.eye(len(x))])
    assert np.max(np.abs(fd - t["grad"])) <= 1e-6 * np.max(np.abs(t["grad"]))
    at = [optimal.quality(shifted_panel(pan, o), obj.pulse(x), 1.0, RATE)["max_P2b"] for o in (-2.0, 0.0, 2.0)]
    assert t["max_P2b"] == pytest.approx(max(at), rel=1e-10)
    assert t["surrogate"] <= t["max_P2b"] <= t["surrogate"] * (3 * pan.n_phases) ** (1 / 16)


def test_zero_width_is_the_nominal_objective():
    """D = 0: the offsets collapse to delta itself, and a smooth max over repeated offsets is the nominal one."""
    pan = panel()
    nominal = optimal.Objective(pan, 4, 100.0 / MHZ_PER_RAD_NS, 1.0, 16.0, RATE)
    repeated = optimal.Objective(pan, 4, 100.0 / MHZ_PER_RAD_NS, 1.0, 16.0, RATE, (0.0, 0.0, 0.0))
    x = nominal.project(*drag(pan))
    a, b = nominal.terms(x), repeated.terms(x)
    assert a["value"] == pytest.approx(b["value"], rel=1e-12)
    assert np.allclose(a["grad"], b["grad"], rtol=1e-10, atol=0)
    q = optimal.quality(pan, nominal.pulse(x), 1.0, RATE)
    assert q["worst_P2b"] == q["max_P2b"] and q["worst_offset_MHz"] == 0.0


def test_robust_optimal_pulse_lowers_the_worst_case():
    """From the nominal optimum, the robust one (D = 2 MHz) has a worst case over +-2 MHz no larger (its
    objective) and in fact smaller (a quarter, quoted on 21 offsets), at a price in nominal leakage; the nominal
    optimum is a notch in delta."""
    pan = panel()
    nominal = optimal.optimise(pan, {**SETTINGS, "robust_MHz": 0.0, "robust_points": 3}, {"DRAG": drag(pan)}, RATE)
    robust = optimal.optimise(pan, ROBUST, {"optimal": (nominal.pulse, 1.0)}, RATE)
    objective = optimal.Objective(pan, ROBUST["basis"], ROBUST["max_amplitude_MHz"] / MHZ_PER_RAD_NS,
                                  ROBUST["leakage_weight"], ROBUST["smooth_max_power"], RATE, (-2.0, 0.0, 2.0))
    assert robust.objective <= objective(objective.project(nominal.pulse))[0] + 1e-12
    before = optimal.quality(pan, nominal.pulse, 1.0, RATE, 2.0)
    assert before["worst_P2b"] > 10 * before["max_P2b"]  # the nominal optimum leaks off its delta
    assert robust.worst_P2b < 0.5 * before["worst_P2b"]
    assert nominal.max_P2b < robust.max_P2b <= robust.worst_P2b


@pytest.fixture(scope="module")
def small_grid():
    """A 9 x 9 landscape at 16 ns, bias point 1, pi, 40 phases, and its nominal optimum (one valley start)."""
    land = {**CONFIG["landscape"], "n_Am": 9, "n_fm": 9, "n_phases": 40}
    pan = make_panel(load_device(str(ROOT / PAPER), 1), 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"], land)
    Am, fm = grid_axes(land)
    grid = landscape(pan, Am, fm)
    row = optimum_row(pan, {}, Am, fm, grid, None, 1, 40)
    return pan, Am, fm, grid, row


def test_robust_wahwah_no_worse_than_the_nominal_optimum(small_grid):
    pan, Am, fm, grid, row = small_grid
    offsets = delta_offsets(2.0, 3)
    robust = robust_optimum(pan, Am, fm, grid, row, 1, 40, offsets)
    nominal = worst_leakage(pan, envelopes(pan, [row["Am_opt"]], [row["fm_MHz_opt"]]),
                            [row["A_theta_MHz_opt"] / MHZ_PER_RAD_NS], [row["beta_ns_opt"]], offsets)[0]
    assert robust["feasible"] and robust["gate_error"] <= row["gate_error_cap"]
    assert robust["worst_P2b"] <= nominal * (1 + 1e-9)
    assert robust["worst_P2b"] >= robust["max_P2b"] * (1 - 1e-9)  # the worst case includes delta itself


def test_robust_wahwah_with_zero_width_is_the_nominal_optimiser(small_grid):
    pan, Am, fm, grid, _ = small_grid
    plain = optimise(pan, Am, fm, grid, 1, 40)
    zero = optimise(pan, Am, fm, grid, 1, 40, offsets_MHz=delta_offsets(0.0, 3))
    for a, b in zip(plain, zero):
        assert (a["Am"], a["fm_MHz"]) == pytest.approx((b["Am"], b["fm_MHz"]), abs=1e-12)
        assert b["worst_P2b"] == pytest.approx(a["max_P2b"], rel=1e-9)


@pytest.mark.parametrize("setting, named", [
    (["--robust-MHz", "-1"], "--robust-MHz"), (["--robust-MHz", "57.5"], "--robust-MHz"),
    ({"robust_MHz": 80.0}, "optimal.robust_MHz"), ({"robust_points": 2}, "optimal.robust_points")])
def test_bad_robust_width_is_refused_writing_nothing(tmp_path, capsys, monkeypatch, setting, named):
    """A negative width, one reaching |delta| (57.1 MHz at bias point 1) on the command line or in a config file,
    fewer than three offsets: one line naming the option or key and what is allowed, exit 1, nothing written."""
    monkeypatch.chdir(ROOT)
    argv = ["design", PAPER, "--bias-point", "1", "--tg", "16", "--theta", "pi", "--family", "optimal",
            "--waveform", str(tmp_path / "w.csv"), "--csv", str(tmp_path / "o.csv")]
    if isinstance(setting, dict):
        cfg = tmp_path / "cfg" / "robust.yaml"
        cfg.parent.mkdir()
        cfg.write_text(yaml.safe_dump({"optimal": setting}))
        argv += ["--config", str(cfg)]
    else:
        argv += setting
    assert main(argv) == 1
    err = capsys.readouterr().err.strip()
    assert named in err and "\n" not in err and ("allowed" in err or "must be" in err)
    assert sorted(p.name for p in tmp_path.iterdir()) == (["cfg"] if isinstance(setting, dict) else [])


def test_design_robust_prints_nominal_and_worst_case_and_writes_the_robust_pulse(tmp_path, capsys, monkeypatch):
    """A reduced `design --family optimal --robust-MHz 2`: both optima quoted nominal and worst case; the written
    pulse is the robust one, its worst case recomputed from its samples, held as played."""
    monkeypatch.chdir(ROOT)
    fast = tmp_path / "fast.yaml"
    fast.write_text(yaml.safe_dump({"landscape": {"optimiser_starts": 1, "optimiser_max_evals": 40, "n_phases": 24},
                                    "optimal": {"random_starts": 0, "max_iterations": 40, "basis": 6}}))
    out = tmp_path / "robust.csv"
    assert main(["design", PAPER, "--bias-point", "1", "--tg", "16", "--theta", "pi", "--grid", "9", "--config",
                 str(fast), "--family", "optimal", "--robust-MHz", "2", "--waveform", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "robust Wah-Wah" in printed and "worst +-2 MHz" in printed and "optimal robust" in printed
    meta = json.loads((tmp_path / "robust.csv.json").read_text())["parameters"]
    pan = make_panel(load_device(PAPER, 1), 16.0, "pi", CONFIG["pulses"], CONFIG["numerics"],
                     {**CONFIG["landscape"], "n_phases": 24})
    q = optimal.quality(pan, HeldSamples.from_waveform(pd.read_csv(out), RATE), 1.0, RATE, 2.0)
    assert q["worst_P2b"] == pytest.approx(meta["worst_P2b"], rel=1e-6) and meta["optimal"]["robust_MHz"] == 2.0
    assert meta["max_P2b"] <= meta["worst_P2b"] < 0.02  # the nominal optimum: 0.02 at -2 MHz (the test above)
