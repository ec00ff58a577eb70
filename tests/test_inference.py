"""The inference stage: parameters as device edits, the training observables' physics, the measurement
chain, the fit (it recovers parameters it generated data with), the held-out firewall and bad input."""


import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.analysis.inference import (HELD_OUT_PREFIXES, MeasurementChain, Problem, check_config, check_held_out,
                                       fit, importance_check, measured_values)
from wahwah.analysis.predictions import HELD_OUT, eps_rows, held_out_models, held_out_values, members, partition
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.observables import (OBSERVABLES, Setup, induced_phase_rad, procedure_ends, simulate,
                                            strobe_observables)
from wahwah.experiments.virtualz import echo_phases, phase_per_pulse
from wahwah.physics.device import resolve
from wahwah.physics.engine import gate_superops, noiseless, open_system
from wahwah.physics.model import driven_transmon
from wahwah.physics.parameters import PARAMETERS, supplement_values, with_parameters
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import Shape

from conftest import DEVICE_FILE, ROOT, config_error

BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE["device"] = str(DEVICE_FILE)


@pytest.fixture(scope="module")
def setup(run_raw):
    run, _ = run_raw
    return Setup(run["pulses"], run["numerics"], run["stroboscopic"], run["landscape"])


def test_parameters_read_the_supplement_and_write_a_valid_device(tmp_path):
    raw = load_device_file(DEVICE_FILE)
    centre = supplement_values(raw, PARAMETERS)
    assert centre == {"lambda1_b": 0.5, "lambda2_b": 1.2, "lambda2_a": 2.4, "lambda1_qb_drive_on_qa": 1.0,
                      "lambda2_qb_drive_on_qb": 1.25, "delta_offset_MHz": 0.0, "bus_coupling_MHz": 0.0,
                      "log10_line_bandwidth_MHz": float("inf")}  # the supplement's pulses reach the transmons as drawn
    new = with_parameters(raw, {"lambda2_b": 1.3, "lambda1_qb_drive_on_qa": 1.4, "lambda2_qb_drive_on_qb": 2.0,
                                "delta_offset_MHz": 3.0})
    assert raw["drives"]["qa"]["couplings"]["qb"] == [0.5, 1.2]  # the input is not modified
    for bias in (1, 2, 3):
        old, dev = resolve(raw, bias), resolve(new, bias)
        assert dev.delta_MHz() == pytest.approx(old.delta_MHz() + 3.0, abs=1e-9)  # f12 moves, f01 stays
        assert dev.transmons["qb"].f01_GHz == old.transmons["qb"].f01_GHz
        assert dev.couplings["qa"]["qb"] == [0.5, 1.3]
        assert dev.couplings["qb"]["qa"] == pytest.approx([1.4, 1.4 * 1.42])  # lambda_2 / lambda_1 kept
        assert dev.couplings["qb"]["qb"] == [0.9, 2.0]
    # the edited mapping is a device file the workflow accepts (model: calibrated loads it)
    path = tmp_path / "device.yaml"
    path.write_text(yaml.safe_dump(new))
    assert load_device_file(path)["name"] == raw["name"]


def test_no_coupling_to_qb_leaves_it_untouched(setup):
    """No-drive limit: without the omega_01^a drive's couplings to Q_b its populations and phase do not move."""
    raw = with_parameters(load_device_file(DEVICE_FILE), {"lambda1_b": 0.0, "lambda2_b": 0.0})
    out = strobe_observables(setup, resolve(raw, 1))
    for key in ("fig2_drag_pi_populations_qb", "fig2_wahwah_pi_populations_qb", "figS2_drag_pi2_populations_qb"):
        assert out[key][:3] == pytest.approx([0.5, 0.5, 0.0], abs=1e-12)
    assert out["phase_qb_wahwah_pi_deg"] == pytest.approx(0.0, abs=1e-9)
    # and Q_a's own pulses are unchanged by Q_b's couplings
    ref = strobe_observables(setup, resolve(load_device_file(DEVICE_FILE), 1))
    assert out["fig2_drag_pi_populations_qa"] == pytest.approx(ref["fig2_drag_pi_populations_qa"], abs=1e-12)


def test_closed_system_phase_is_what_the_echo_measures(device):
    """The induced Q_b phase of a non-leaking Wah-Wah pulse: closed-system formula = the echo method (noiseless)."""
    shape, levels = Shape(16.0, 0.9, 25.0, 1.85), 3
    amp = 2 * np.pi * 0.1136  # about Table S3's pi/2 amplitude (rad/ns)
    system = noiseless(open_system(device, levels, 0.2, 1.0, 1e-4))
    spectator = driven_transmon(device, "qb", "qa", levels)
    closed = induced_phase_rad(spectator, pulse_propagator(spectator, shape, amp, 0.2), 16.0)
    # the echo's own pi/2 and pi pulses on Q_b: ideal-enough DRAG pulses of its carrier
    half = gate_superops(system, Shape(16.0, beta_ns=0.27), 2 * np.pi * 0.0290, "qb")
    full = gate_superops(system, Shape(16.0, beta_ns=0.26), 2 * np.pi * 0.0581, "qb")
    driven = gate_superops(system, shape, amp, "qa")
    slope, _ = phase_per_pulse(echo_phases(system, "qb", half, full, driven, 3, 2.0, 0.0))
    assert abs(closed) > np.deg2rad(3)  # a real effect, not two zeros
    assert slope == pytest.approx(closed, abs=np.deg2rad(0.3))


def test_measurement_chain_is_exact_with_ideal_readout_and_linear():
    beta = {"qa": np.array([[0.75, 0.0, 0.3], [-0.4, 0.0, 0.5]]), "qb": np.array([[0.78, 0.0, 0.37], [-0.41, 0.0, 0.48]])}
    ideal = MeasurementChain(beta, beta, (np.eye(3), np.eye(3)[[1, 0, 2]], np.eye(3)[[0, 2, 1]]))
    p = np.array([0.3, 0.25, 0.4, 0.05])  # level 3 is read as 2
    assert ideal.measured("qb", p) == pytest.approx([0.3, 0.25, 0.45], abs=1e-12)
    assert ideal.measured("qa", p) == pytest.approx([0.3, 0.25, 0.45], abs=1e-12)
    # a miscalibrated beta biases the extraction: the chain is not the identity then
    off = MeasurementChain(beta, {k: v * 1.05 for k, v in beta.items()}, ideal.prerotations)
    assert not np.allclose(off.measured("qb", p), [0.3, 0.25, 0.45], atol=1e-3)
    # leaked fraction uses the measured initial P1b
    raw = {"fig2_drag_pi_populations_qb": np.array([0.5, 0.2, 0.3]), "fig2_drag_pi_populations_qa": np.eye(3)[0]}
    out = measured_values(raw, ideal)
    assert out["fig2_drag_pi_leaked_fraction"] == pytest.approx(0.6) and out["fig2_drag_pi_P2a"] == pytest.approx(0)


def _identity_chain():
    b = np.array([[0.78, 0.0, 0.37], [-0.41, 0.0, 0.48]])
    return MeasurementChain({"qa": b, "qb": b}, {"qa": b, "qb": b}, (np.eye(3), np.eye(3)[[1, 0, 2]], np.eye(3)[[0, 2, 1]]))


def test_fit_recovers_the_parameters_that_made_the_data(setup):
    """Synthetic data from known couplings: the fit lands on them, the Laplace sd covers the error, and the
    importance check agrees with the Laplace mean."""
    raw = load_device_file(DEVICE_FILE)
    names = ("lambda2_b", "delta_offset_MHz")
    truth = {"lambda2_b": 1.27, "delta_offset_MHz": 2.0}
    ends = procedure_ends(setup, resolve(raw, 1))
    chain = _identity_chain()
    obs = ("fig2_drag_pi_leaked_fraction", "fig2_wahwah_pi_P2b", "phase_qb_wahwah_pi_deg", "phase_qb_wahwah_pi2_deg")
    data = measured_values(simulate(setup, with_parameters(raw, truth), ends), chain)
    sigma = np.array([0.02, 0.01, 0.3, 0.2])
    problem = Problem(names, np.array([1.2, 0.0]), np.array([0.3, 10.0]), obs, np.array([data[o] for o in obs]),
                      sigma, setup, raw, ends, chain)
    result = fit(problem, {"sobol_points": 8, "box": 1.0, "seed": 1, "starts": 2, "max_nfev": 15,
                           "importance_draws": 16}, log=lambda *a: None)
    sd = np.sqrt(np.diag(result["cov"]))
    for j, n in enumerate(names):
        assert abs(result["mean"][j] - truth[n]) < 3 * sd[j] + 1e-3
    assert result["best"]["cost"] < 0.5  # noise-free data: only the (weak) priors pull
    assert np.allclose(result["importance"]["mean"], result["mean"], atol=3 * sd)


def test_importance_check_is_exact_for_a_gaussian_posterior():
    class Quadratic:
        names, centre, width = ("a", "b"), np.zeros(2), np.ones(2)

        def bounds(self):
            return np.full(2, -np.inf), np.full(2, np.inf)

        def cost(self, z):
            return 0.5 * float(((z - [0.3, -0.2]) ** 2 / [0.04, 0.09]).sum())

    mean, cov = np.array([0.3, -0.2]), np.diag([0.04, 0.09])
    check = importance_check(Quadratic(), mean, cov, 200, 0)
    assert check["ess"] == pytest.approx(200, rel=1e-9)  # weights all equal
    wrong = importance_check(Quadratic(), mean + [0.4, 0.0], cov, 200, 0)
    assert wrong["ess"] < 100  # a misplaced Gaussian shows in the ESS


def test_held_out_quantities_never_enter_the_fit(run_raw):
    """Every RB and QPT number is held out: none is an observable, none is in the default observations,
    and listing one stops the run (the fit's inputs are the training observables only)."""
    run, _ = run_raw
    assert all(n.startswith(HELD_OUT_PREFIXES) for n in HELD_OUT)
    assert not [n for n in OBSERVABLES if n.startswith(HELD_OUT_PREFIXES)]
    observed = [o["name"] for o in run["inference"]["observations"]]
    assert set(observed) <= set(OBSERVABLES) and not set(observed) & set(HELD_OUT)
    with pytest.raises(ValueError, match="held-out"):
        check_held_out(["rb_qb_alt_drag_eps"])


@pytest.mark.parametrize("change,key,allowed", [
    ({"inference": {"parameters": [{"name": "lambda2_b", "width": -0.1}]}}, "inference.parameters[0].width", "> 0"),
    ({"inference": {"observations": [{"name": "phase_qa_drag_pi_deg", "value": 9.3, "sigma": -1.0, "source": "x"}]}},
     "inference.observations[0].sigma", "> 0"),
    ({"inference": {"parameters": [{"name": "lambda9_b", "width": 0.1}]}}, "inference.parameters[0].name",
     "allowed: ['delta_offset_MHz'"),
    ({"inference": {"observations": [{"name": "rb_qb_alt_drag_eps", "value": 0.05, "sigma": 0.01, "source": "x"}]}},
     "inference.observations[0].name", "held-out"),
    ({"inference": {"profile": {"parameter": "lambda1_b"}, "parameters": [{"name": "lambda2_b", "width": 0.3}]}},
     "inference.profile.parameter", "is not fitted"),
    ({"inference": {"predictive": {"rb_sequences": 400}}}, "inference.predictive.rb_sequences", "exceeds"),
])
def test_bad_inference_config_names_file_and_key(tmp_path, change, key, allowed):
    msg = config_error(tmp_path, BASE, change, check_config)
    assert "user.yaml" in msg and key in msg and allowed in msg


def test_held_out_values_and_members():
    """The held-out numbers from tidy rows, and an ensemble whose chunks balance."""
    keys = {"target": "qb", "mode": "standard", "target_envelope": "drag", "target_parameters": "calibrated",
            "other_envelope": "none", "other_parameters": "none", "pauli_set": "experiment", "tg_ns": 16.0}
    eps = pd.DataFrame([{**keys, "tb_ns": tb, "ts_ns": 2 * (16 + tb), "model": "standard", "selected": True,
                         "eps": 1e-4 * (2 * (16 + tb)), "A": 0.5} for tb in (2.0, 6.0, 10.0)])
    qpt = pd.DataFrame([{"scenario": s, "t_idle_ns": t, "F_gate": f, "F1": f, "F2": f, "P_leak": 0.0}
                        for s, f in (("true_idle", 0.9), ("drag_rb", 0.7), ("wahwah_rb", 0.89)) for t in (100.0, 200.0)])
    v = held_out_values(eps, qpt, 10)
    assert v["rb_qb_baseline_eps"] == pytest.approx(36e-4) and v["rb_qb_intercept"] == pytest.approx(0.0, abs=1e-12)
    assert v["qpt_drag_shortfall"] == pytest.approx(0.2) and v["qpt_wahwah_max_diff"] == pytest.approx(0.01)
    post = {"parameters": ["a", "b"], "posterior_mean": [1.0, 0.0], "prior_centre": [1.2, 0.0], "prior_width": [0.3, 10.0],
            "covariance": [[0.01, 0.0], [0.0, 1.0]], "unit": ["1", "MHz"]}
    ms = members(post, {"seed": 1, "draws": 4})
    assert len(ms) == 3 + 1 + 4 + 4 and sum(m["full"] for m in ms) == 2
    assert all(m["theta"]["a"] > 0 for m in ms)  # couplings stay positive
    chunks = partition(ms, 2)
    load = [sum(8 if m["full"] else 1 for m in c) for c in chunks]
    assert sorted(sum(chunks, []), key=lambda m: m["name"]) == sorted(ms, key=lambda m: m["name"])
    assert abs(load[0] - load[1]) <= 1


def test_held_out_fits_only_give_the_same_held_out_values():
    """Fitting only the models the held-out numbers read (the predictive rule's fast path) gives the same
    numbers as fitting every model of every case, on leaky and clean synthetic decays."""
    rng = np.random.default_rng(5)
    n = np.arange(0, 60, 4)
    rows = []
    cases = [("qb", "standard", "drag", "calibrated", "none", "none", (2.0, 6.0), 0.004, 0.5),
             ("qa", "standard", "drag", "calibrated", "none", "none", (2.0, 6.0), 0.005, 0.5),
             ("qb", "alternating", "drag", "calibrated", "drag", "calibrated", (20.0,), 0.05, 0.34),
             ("qa", "alternating", "drag", "calibrated", "drag", "calibrated", (20.0,), 0.01, 0.5),
             ("qb", "alternating", "drag", "calibrated", "wahwah", "paper", (20.0,), 0.009, 0.5),
             ("qa", "alternating", "wahwah", "paper", "drag", "calibrated", (20.0,), 0.009, 0.5)]
    for target, mode, te, tp, oe, op, tbs, eps, a in cases:
        for tb in tbs:
            f = (1 - a) * np.exp(-2 * eps * (1 + tb / 10) * n) + a + rng.normal(0, 2e-3, n.size)
            rows += [{"target": target, "mode": mode, "target_envelope": te, "target_parameters": tp,
                      "other_envelope": oe, "other_parameters": op, "pauli_set": "experiment", "tg_ns": 16.0,
                      "tb_ns": tb, "ts_ns": 2 * (16 + tb), "n_pi2": k, "fidelity_mean": x, "fidelity_sem": 2e-3}
                     for k, x in zip(n, f)]
    decays = pd.DataFrame(rows)
    qpt = pd.DataFrame([{"scenario": s, "t_idle_ns": 100.0, "F_gate": f, "F1": f, "F2": f, "P_leak": 0.0}
                        for s, f in (("true_idle", 0.9), ("drag_rb", 0.7), ("wahwah_rb", 0.89))])
    full, fast = eps_rows(decays), eps_rows(decays, held_out_models)
    assert len(fast) < 0.6 * len(full)
    assert held_out_values(fast, qpt, 10) == held_out_values(full, qpt, 10)


def test_calibrated_model_without_the_inference_output_stops_naming_the_key(tmp_path):
    """`model: calibrated` needs results/inference/calibrated_device.yaml: without it the run stops at parse time."""
    import subprocess
    import sys

    from smoke import copy_workflow

    fresh = copy_workflow(tmp_path)
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--config", "model=calibrated"],
                         cwd=fresh, capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert "key 'model'" in text and "calibrated_device.yaml" in text
    assert not (fresh / "results").exists()


def test_the_fit_rules_read_no_rb_or_qpt_result():
    """The held-out firewall in the workflow: the rules that fit (inference_fit, inference_profile) take
    no RB or QPT artifact as input, so no held-out number can reach the likelihood."""
    import re

    text = (ROOT / "workflow" / "rules" / "inference.smk").read_text()
    for rule in ("inference_fit", "inference_profile"):
        block = re.search(rf"rule {rule}:\n(.*?)\n\n\n", text, re.S).group(1)
        inputs = block.split("output:")[0]
        assert not re.search(r"results/(rb|qpt|tables/rb|tables/qpt)", inputs), rule
        assert "NOISE_FIT" not in inputs and "RB[" not in inputs and "QPT" not in inputs, rule
