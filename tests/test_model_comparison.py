"""Issue 20 §2: the bus-coupled training observables, the extended problem, the Laplace evidence (closed form on
a linear-Gaussian problem), the comparison table, the held-out firewall and bad config."""

import dataclasses
import inspect
import re

import numpy as np
import pandas as pd
import pytest
import yaml

from wahwah.analysis import model_comparison as mc
from wahwah.analysis.inference import HELD_OUT_PREFIXES, check_config as check_inference_config
from wahwah.analysis.inference_loo import QUANTITIES, fit_variant
from wahwah.analysis.predictions import HELD_OUT
from wahwah.config.configtools import deep_merge
from wahwah.experiments import bus
from wahwah.experiments.observables import Setup, procedure_ends, simulate
from wahwah.physics.device import resolve

from conftest import DEVICE_FILE, ROOT, config_error
from test_inference_loo import NAMES, SETTINGS, linear

BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE["device"] = str(DEVICE_FILE)


@pytest.fixture(scope="module")
def setup_raw(run_raw):
    run, raw = run_raw
    setup = Setup(run["pulses"], run["numerics"], run["stroboscopic"], run["landscape"])
    return setup, raw, procedure_ends(setup, resolve(raw, 1))


def with_bus(raw, j):
    return deep_merge(raw, {"extensions": {"bus_coupling_MHz": j}})


def test_pair_observables_reduce_to_the_product_model(setup_raw):
    setup, raw, ends = setup_raw
    product = simulate(setup, raw, ends)
    assert bus.simulate(setup, raw, ends).keys() == product.keys()  # J = 0: the product model itself
    paired = {**bus.strobe_observables(setup, resolve(raw, 1)), **bus.qa_phase_observables(setup, resolve(raw, 1)),
              **bus.leakage_observables(setup, raw, resolve(raw, 1), ends)}
    for k, v in paired.items():  # the pair simulation at J = 0 is the product model's
        assert np.allclose(v, product[k], atol=1e-9), k
    weak = bus.simulate(setup, with_bus(raw, 0.01), ends)  # 10 kHz: continuous in J (no ill-defined phase)
    assert weak.keys() == product.keys()
    for k, v in weak.items():
        assert np.allclose(v, product[k], atol=0.01 if k.startswith("phase_") else 1e-3), k


def test_bus_coupling_moves_the_spectator_phases_and_leakage(setup_raw):
    setup, raw, ends = setup_raw
    product, coupled = simulate(setup, raw, ends), bus.simulate(setup, with_bus(raw, 4.0), ends)
    # |1a1b> is dressed by |0a2b> (sqrt2 J / delta ~ 0.1): Q_b's phase per Q_a pulse and its leakage change
    assert abs(coupled["phase_qb_wahwah_pi_deg"] - product["phase_qb_wahwah_pi_deg"]) > 0.3
    assert abs(coupled["figS2_drag_pi2_populations_qb"][1] - product["figS2_drag_pi2_populations_qb"][1]) > 0.01
    # the calibrations' partner sits in |0>: the DRAG beta observables are the product model's
    assert coupled["beta_qa_drag_tg16_ns"] == product["beta_qa_drag_tg16_ns"]


def test_laplace_evidence_is_the_closed_form_on_a_linear_gaussian_problem():
    p = linear()
    fit = fit_variant(p, "all", {**SETTINGS, "max_nfev": 200}, 1.0, None, log=lambda *a: None)
    z = (np.array(fit["mean"]) - p.centre) / p.width
    got = mc.log_evidence(p, 0.5 * (fit["chi2_fitted"] + z @ z), fit["covariance"])
    a = np.array([p.rows[n] for n in p.observations])
    mean = a @ p.centre + np.array([p.offset[n] for n in p.observations])
    cov = a @ np.diag(p.width**2) @ a.T + np.diag(p.sigma**2)
    r = p.value - mean
    exact = -0.5 * (r @ np.linalg.solve(cov, r) + np.linalg.slogdet(2 * np.pi * cov)[1])
    assert got == pytest.approx(exact, abs=1e-4)
    # nothing fitted: the likelihood at the centre
    chi2 = float(np.sum(((mean - p.value) / p.sigma) ** 2))
    assert mc.log_evidence(p, 0.5 * chi2, None) == pytest.approx(
        -0.5 * chi2 - np.sum(np.log(np.sqrt(2 * np.pi) * p.sigma)))


def test_extended_problem_adds_the_switch_parameter_with_its_prior():
    p = mc.extended_problem(linear(), "bus", 0.0, 4.0)
    assert p.names == NAMES + ("bus_coupling_MHz",) and p.width[-1] == 4.0 and p.centre[-1] == 0.0
    assert p.simulator is bus.simulate and p.bounds()[0][-1] == -np.inf  # J of either sign


def test_comparison_table_has_one_row_per_model():
    fits, rows = [], []
    for k, name in enumerate(["supplement", "calibrated", "bus"]):
        fits.append({"variant": name, "switch": "bus" if name == "bus" else "", "n_fitted": 20, "n_parameters": k + 5,
                     "chi2_fitted": 30.0 - k, "log_evidence": -40.0 + k, "importance_ess": 10.0,
                     "parameters": list(NAMES), "mean": [1.3, 0.5], "sd": [0.02, 0.7], "chi2_by_group": {"fig2": 3.0}})
        for member in ["posterior_mean"] + ([] if name == "supplement" else ["draw_1", "draw_2"]):
            rows += [{"variant": name, "member": member, "quantity": q, "value": 0.1 + 0.01 * (member != "posterior_mean")}
                     for q in QUANTITIES]
    t = mc.comparison_table(fits, pd.DataFrame(rows))
    assert list(t.model) == ["supplement", "calibrated", "bus"] and (t.n_obs == 20).all()
    assert np.isclose(t.bic.iloc[2], 28.0 + 7 * np.log(20))
    for q in QUANTITIES:
        assert {q, f"{q}_ci68_low", f"{q}_ci68_high", f"{q}_paper", f"{q}_paper_sd"} <= set(t.columns)
    assert t.rb_qb_alt_drag_eps_ci68_low.iloc[0] == t.rb_qb_alt_drag_eps.iloc[0]  # no posterior: no interval


def test_the_comparison_fits_see_no_held_out_number():
    """No fit rule reads an RB or QPT artifact; the fit code names no held-out quantity; a held-out observation
    cannot enter an extended problem."""
    text = (ROOT / "workflow" / "rules" / "model_comparison.smk").read_text()
    block = re.search(r"rule model_comparison_fit:\n(.*?)\n\n\n", text, re.S).group(1)
    inputs = block.split("output:")[0]
    assert not re.search(r"results/(rb|qpt|tables/rb|tables/qpt)", inputs) and "NOISE_FIT" not in inputs
    source = "".join(inspect.getsource(f) for f in (mc.extended_problem, mc.fit_model, mc.supplement_fit,
                                                    mc.log_evidence, mc.Extended, bus))
    source += (ROOT / "workflow" / "scripts" / "model_comparison_fit.py").read_text()
    assert not [n for n in HELD_OUT if n in source] and not any(f'"{p}' in source for p in HELD_OUT_PREFIXES)
    bad = dataclasses.replace(linear(), observations=linear().observations[:-1] + ("rb_qb_alt_drag_eps",))
    with pytest.raises(ValueError):
        mc.extended_problem(bad, "bus", 0.0, 4.0)


@pytest.mark.parametrize("change,key,allowed", [
    ({"inference": {"model_comparison": {"variants": [{"name": "calibrated", "switch": "bus", "width": 4.0}]}}},
     "inference.model_comparison.variants[0].name", "other than"),
    ({"inference": {"model_comparison": {"variants": [{"name": "slopes", "switch": "slopes", "width": 1.0}]}}},
     "inference.model_comparison.variants[0].switch", "line"),
    ({"inference": {"model_comparison": {"variants": [{"name": "bus", "switch": "bus", "width": -1.0}]}}},
     "inference.model_comparison.variants[0].width", "> 0"),
])
def test_bad_model_comparison_config_names_file_and_key(tmp_path, change, key, allowed):
    msg = config_error(tmp_path, BASE, change, mc.check_config)
    assert "user.yaml" in msg and key in msg and allowed in msg and "\n" not in msg


def test_extension_parameters_are_refused_by_the_inference_stage(tmp_path):
    change = {"inference": {"parameters": [{"name": "bus_coupling_MHz", "width": 4.0}]}}
    msg = config_error(tmp_path, BASE, change, check_inference_config)
    assert "inference.parameters[0].name" in msg and "model comparison" in msg


def test_leakage_check_pair_equals_product_without_the_bus(setup_raw):
    setup, raw, _ = setup_raw
    out = bus.qb_leakage_per_qa_pulse(setup, resolve(raw, 1))
    for tag in ("pi", "pi2"):
        assert out[f"qb_leak_per_qa_drag_{tag}_pair"] == pytest.approx(out[f"qb_leak_per_qa_drag_{tag}_product"], rel=1e-9)
    assert out["qb_leak_per_qa_drag_pi_product"] > 0.05  # Fig. 2: four DRAG pi pulses leak ~50 %
    coupled = bus.qb_leakage_per_qa_pulse(setup, resolve(with_bus(raw, 4.0), 1))
    assert coupled["qb_leak_per_qa_drag_pi_pair"] != pytest.approx(coupled["qb_leak_per_qa_drag_pi_product"], rel=1e-3)
