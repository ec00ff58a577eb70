"""The bound (beyond the paper): shortest t_g of DRAG, Wah-Wah and optimal control; exported optimal pulses."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah import cli
from wahwah.config.configtools import ConfigError
from wahwah.config.runconfig import validate_run_config
from wahwah.control.landscape import drag_seed, make_panel
from wahwah.control.optimal import quality
from wahwah.control.bound import bound
from wahwah.control.speed_settings import bound_settings, check_bound, check_threshold, probe_settings
from wahwah.experiments.robustness import FAMILIES, gate_error, max_P2b, optimal_pulses, slot_envelopes
from wahwah.figures.quantum_speed_limit import limit_frame, plot_quantum_speed_limit
from wahwah.physics.device import load_device
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, HeldSamples, Shape, area_amplitude

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
RUN, _ = validate_run_config(CONFIG, [str(ROOT / "config" / "config.yaml")])
DEVICE = load_device(ROOT / RUN["device"], 1)
PULSES = {k: v for k, v in RUN["pulses"].items() if k != "table"}
NUMERICS, PROBE, RATE = RUN["numerics"], probe_settings(RUN["landscape"]), RUN["pulses"]["sample_rate_GSps"]
SETTINGS, OPTIMAL = bound_settings(RUN)
TINY = {**SETTINGS, "thetas": ["pi"], "tg_ns": {"min": 8.0, "max": 16.0, "step": 2.0},
        "landscape": {**SETTINGS["landscape"], "n_Am": 5, "n_fm": 5, "optimiser_max_evals": 20}}
TINY_OPTIMAL = {**OPTIMAL, "basis": 6, "max_iterations": 25}


@pytest.mark.parametrize("value", [0.0, 1.0, -1e-3, 2.0])
def test_thresholds_outside_0_1_are_refused(value, capsys):
    with pytest.raises(ConfigError, match="--threshold"):
        check_threshold(value, "--threshold")
    bad = {**CONFIG, "beyond": {"bound": {"thresholds": [1e-3, value]}}}
    with pytest.raises(ConfigError, match="beyond.bound.thresholds"):
        validate_run_config(bad, [str(ROOT / "config" / "config.yaml")])
    argv = ["speed-limit", str(ROOT / RUN["device"]), "--bias-point", "1", "--threshold", str(value)]
    assert cli.main(argv) == 1
    err = capsys.readouterr().err
    assert "--threshold" in err and "0 < threshold < 1" in err and len(err.strip().splitlines()) == 1


def test_bound_grid_is_whole_samples_and_chunks_fit():
    check_bound(SETTINGS, RATE, 20)
    with pytest.raises(ConfigError, match="beyond.bound.tg_ns"):
        check_bound({**SETTINGS, "tg_ns": {"min": 4.5, "max": 8.0, "step": 1.0}}, RATE, 20)
    with pytest.raises(ConfigError, match="beyond.bound.chunks"):
        check_bound(SETTINGS, RATE, 1)


@pytest.fixture(scope="module")
def tiny_bound():
    return pd.DataFrame(bound(DEVICE, [57.0, -81.0], {**TINY, "thresholds": [1e-3, 1e-4]}, PULSES, NUMERICS, PROBE,
                              TINY_OPTIMAL, RATE))


def test_optimal_never_longer_than_wahwah_never_longer_than_drag(tiny_bound):
    tg = tiny_bound.set_index(["delta_MHz", "threshold", "family"]).tg_min_ns
    top = np.inf
    for delta in (57.0, -81.0):
        for thr in (1e-3, 1e-4):
            d, w, o = (tg.get((delta, thr, f), np.nan) for f in ("drag", "wahwah", "optimal"))
            d, w, o = (top if np.isnan(x) else x for x in (d, w, o))
            assert o <= w <= d
    assert tg[57.0, 1e-3, "drag"] != tg[57.0, 1e-3, "drag"]  # DRAG's first window (22.5 ns) is off this grid
    assert tg[57.0, 1e-3, "optimal"] < 1e3 / 57.0  # faster than the speed limit 2 pi / 57 MHz = 17.5 ns


def test_stricter_threshold_never_shorter_and_met_numbers_meet(tiny_bound):
    tg = tiny_bound.set_index(["delta_MHz", "family", "threshold"]).tg_min_ns
    for (delta, family, thr), value in tg.items():
        if thr == 1e-4 and np.isfinite(value):
            assert value >= tg[delta, family, 1e-3]
    met = tiny_bound[np.isfinite(tiny_bound.tg_min_ns)]
    assert (met.max_P2b <= met.threshold).all() and (met.gate_error <= met.threshold).all()
    opt = met[met.family == "optimal"]
    assert (opt.peak_MHz <= 1.02 * TINY_OPTIMAL["max_amplitude_MHz"]).all()


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """optimal_pulses at 16 ns (pi) from a DRAG and the Table S3 Wah-Wah operating point; waveforms read back."""
    panel = make_panel(DEVICE, 16.0, "pi", PULSES, NUMERICS, PROBE)
    x, beta = drag_seed(panel)
    drag = panel.shape(0.0, 0.0, beta)
    wah = Shape(16.0, 0.9, 12.5, 0.9, sigma_ns=PULSES["sigma_over_tg"] * 16.0, edge_offset=PULSES["edge_offset"])
    keys = {"bias_point": 1, "tg_ns": 16.0, "theta": "pi"}
    gates = pd.DataFrame([{**keys, "target": "qa", "envelope": "drag", "parameters": "calibrated", "beta_ns": beta,
                           "sigma_ns": drag.sigma_ns, "edge_offset": drag.edge_offset,
                           "A_theta_MHz": x * area_amplitude(drag, panel.theta, panel.lambda1) * MHZ_PER_RAD_NS}])
    optima = pd.DataFrame([{**keys, "Am_opt": 0.9, "fm_MHz_opt": 12.5, "beta_ns_opt": 0.9,
                            "A_theta_MHz_opt": area_amplitude(wah, THETAS["pi"], panel.lambda1) * MHZ_PER_RAD_NS}])
    rows, waves = optimal_pulses(DEVICE, {"gates": gates, "optima": optima}, 1, [16.0], ["pi"], TINY_OPTIMAL,
                                 PULSES, NUMERICS, PROBE)
    path = tmp_path_factory.mktemp("waves") / "optimal_bias1.csv"
    waves.to_csv(path, index=False)
    return panel, rows, pd.read_csv(path)


def test_exported_samples_reproduce_the_table(exported):
    panel, rows, waves = exported
    assert list(waves.columns) == ["bias_point", "tg_ns", "target", "envelope", "theta", "parameters", "t_ns",
                                   "I_MHz", "Q_MHz"]
    assert (waves.envelope == "optimal").all() and len(waves) == round(16.0 * RATE)
    held = HeldSamples.from_waveform(waves, RATE)
    again = quality(panel, held, 1.0, RATE)
    r = rows.iloc[0]
    assert again["max_P2b"] == pytest.approx(r.max_P2b, rel=1e-6, abs=1e-12)
    assert again["gate_error"] == pytest.approx(r.gate_error, rel=1e-6, abs=1e-12)
    assert np.max(np.hypot(waves.I_MHz, waves.Q_MHz)) == pytest.approx(r.peak_MHz, rel=1e-9)
    assert r.max_P2b < 1e-3 and r.gate_error < 1e-3  # it beats DRAG's 0.47 at this point


def test_robustness_reads_the_exported_samples_as_the_nominal_pulse(exported):
    """The registry's optimal family plays the samples; the slot machinery's numbers equal the table's."""
    panel, rows, waves = exported
    shape, amp = FAMILIES["optimal"].pulse(waves, 1, 16.0, "pi", PULSES)
    env = slot_envelopes(panel, shape, amp, None)
    r = rows.iloc[0]
    assert gate_error(panel, env) == pytest.approx(r.gate_error, rel=1e-3, abs=1e-9)
    assert max_P2b(panel, env) == pytest.approx(r.max_P2b, rel=5e-2, abs=1e-9)


def test_figure_frame_keeps_every_row():
    rows = [{"delta_MHz": d, "theta": th, "family": f, "threshold": thr, "tg_min_ns": np.nan if f == "drag" else 10.0,
             "speed_limit_ns": 1e3 / abs(d)} for d in (-60.0, 57.0) for th in ("pi", "pi/2")
            for f in ("drag", "wahwah", "optimal") for thr in (1e-3, 1e-4)]
    frame = limit_frame(pd.DataFrame(rows))
    assert len(frame) == len(rows) and frame.tg_min_ns.isna().sum() == 8
    fig = plot_quantum_speed_limit(frame, 32.0)
    assert len(fig.axes) == 2


def test_beyond_target_builds_the_bound_and_refuses_a_bad_threshold(tmp_path):
    import subprocess
    import sys

    from smoke import copy_workflow

    work = copy_workflow(tmp_path)

    def dry(*args):
        return subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", *args], cwd=work,
                              capture_output=True, text=True, timeout=300)

    out = dry("beyond")
    assert out.returncode == 0, out.stderr[-2000:]
    for rule in ("bound_chunk", "bound_table", "fig_quantum_speed_limit", "optimal_pulses", "robustness"):
        assert f"rule {rule}:" in out.stdout, rule
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"beyond": {"bound": {"thresholds": [1e-3, 1.5]}}}))
    out = dry("beyond", "--configfile", str(bad))
    assert out.returncode != 0 and "beyond.bound.thresholds" in out.stdout + out.stderr
