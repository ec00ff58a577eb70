"""Issue 20 §1: the group table, leave-one-group-out and discrepancy fits against closed forms on a
linear-Gaussian problem, the training-only choice of the default model, the held-out firewall, bad input."""

import dataclasses
import inspect
import re

import numpy as np
import pytest
import yaml

from wahwah.analysis import inference_loo as loo
from wahwah.analysis.inference import HELD_OUT_PREFIXES, Problem
from wahwah.analysis.predictions import HELD_OUT
from wahwah.experiments.observables import OBSERVABLES

from conftest import DEVICE_FILE, ROOT, config_error

BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE["device"] = str(DEVICE_FILE)
SETTINGS = {"sobol_points": 8, "box": 2.5, "starts": 1, "max_nfev": 60, "seed": 3, "importance_draws": 16}


@dataclasses.dataclass(frozen=True)
class Linear(Problem):
    """A Problem whose model is linear in the parameters: model = rows[name] . theta + offset[name]."""

    rows: dict = None
    offset: dict = None

    def model(self, z):
        th = self.centre + self.width * np.asarray(z, float)
        return np.array([np.dot(self.rows[n], th) + self.offset[n] for n in self.observations])

    def predict(self, theta):
        th = np.array([theta[n] for n in self.names])
        return {n: float(np.dot(self.rows[n], th) + self.offset[n]) for n in self.rows}


NAMES = ("lambda2_b", "delta_offset_MHz")
ROWS = {  # the Q_b phases and Fig. 2 see lambda2_b only, Table S3's beta sees the delta offset only
    "phase_qb_wahwah_pi_deg": [30.0, 0.0], "phase_qb_wahwah_pi2_deg": [6.0, 0.0],
    "fig2_drag_pi_leaked_fraction": [0.4, 0.0], "beta_qa_drag_tg16_ns": [0.0, 0.05], "beta_qb_drag_tg16_ns": [0.0, 0.02],
}
SIGMA = {"phase_qb_wahwah_pi_deg": 1.0, "phase_qb_wahwah_pi2_deg": 0.5, "fig2_drag_pi_leaked_fraction": 0.05,
         "beta_qa_drag_tg16_ns": 0.1, "beta_qb_drag_tg16_ns": 0.1}
TRUE = np.array([1.3, 2.0])


def linear(shift: dict | None = None) -> Linear:
    obs = tuple(ROWS)
    rng = np.random.default_rng(7)
    value = np.array([np.dot(ROWS[n], TRUE) + SIGMA[n] * (0.3 * rng.standard_normal() + (shift or {}).get(n, 0.0))
                      for n in obs])
    return Linear(NAMES, np.array([1.2, 0.0]), np.array([0.36, 10.0]), obs, value, np.array([SIGMA[n] for n in obs]),
                  None, None, None, None, (), ROWS, dict.fromkeys(ROWS, 0.0))


def closed_form(problem: Linear) -> tuple[np.ndarray, np.ndarray]:
    """Exact Gaussian posterior (mean, covariance) in parameter units."""
    a = np.array([problem.rows[n] for n in problem.observations]) * problem.width  # d model / d z
    prec = np.eye(len(problem.names)) + a.T @ (a / problem.sigma[:, None] ** 2)
    y = problem.value - np.array([np.dot(problem.rows[n], problem.centre) for n in problem.observations])
    mz = np.linalg.solve(prec, a.T @ (y / problem.sigma ** 2))
    return problem.centre + problem.width * mz, np.linalg.inv(prec) * np.outer(problem.width, problem.width)


def test_every_observable_belongs_to_exactly_one_group(monkeypatch):
    from wahwah.config.runconfig import validate_run_config

    monkeypatch.chdir(ROOT)  # the default run's training observations, as the workflow reads them
    observations = validate_run_config(yaml.safe_load(open("config/config.yaml")),
                                       ["config/config.yaml"])[0]["inference"]["observations"]
    groups = {n: loo.group_of(n) for n in OBSERVABLES}
    assert set(groups.values()) == set(loo.GROUPS)  # no group is empty
    assert len(observations) == 17
    for o in observations:
        assert loo.group_of(o["name"]) in loo.GROUPS
    with pytest.raises(ValueError, match="exactly one"):
        loo.group_of("rb_qb_alt_drag_eps")
    schema = yaml.safe_load((ROOT / "src/wahwah/config/schemas/config.schema.yaml").read_text())
    enum = schema["properties"]["inference"]["properties"]["loo"]["properties"]["groups"]["items"]["enum"]
    assert enum == list(loo.GROUPS)


def test_leave_one_group_out_is_the_exact_gaussian_posterior_and_a_blind_parameter_keeps_its_prior():
    full = linear()
    for group in ("fig2", "beta"):
        problem = loo.drop_group(full, group)
        res = loo.refit(problem, SETTINGS, None, log=lambda *_: None)
        mean, cov = closed_form(problem)
        assert res["mean"] == pytest.approx(mean, rel=1e-4, abs=1e-4)
        assert np.sqrt(np.diag(res["cov"])) == pytest.approx(np.sqrt(np.diag(cov)), rel=1e-3)
    # without Table S3's beta nothing sees the delta offset: its posterior is its prior
    assert res["mean"][1] == pytest.approx(0.0, abs=1e-3) and np.sqrt(res["cov"][1, 1]) == pytest.approx(10.0, rel=1e-3)
    # with it, the offset is pinned
    assert np.sqrt(closed_form(full)[1][1, 1]) < 3.0


def test_inflation_is_one_for_a_consistent_group_and_what_its_chi2_asks_for_a_shifted_one():
    tau = 1.0
    consistent = loo.Inflated(linear(), tau)
    res = loo.refit(consistent, SETTINGS, np.zeros(len(consistent.names)), log=lambda *_: None, global_stage=False)
    assert np.exp(res["mean"][2:]) == pytest.approx(1.0, abs=0.02)  # every group fits: no inflation
    _, cov = loo.laplace(consistent, {**res["best"], "jac": loo.forward_jacobian(consistent, res["best"]["z"])})
    assert np.all(np.sqrt(np.diag(cov))[2:] <= tau * 1.001)  # on the bound the data add curvature, never remove it
    assert np.all(np.sqrt(np.diag(cov))[2:] > 0.5 * tau)  # and the prior's own curvature is kept
    shifted = loo.Inflated(linear({"phase_qb_wahwah_pi_deg": 8.0, "phase_qb_wahwah_pi2_deg": -8.0}), tau)
    res = loo.refit(shifted, SETTINGS, np.zeros(len(shifted.names)), log=lambda *_: None, global_stage=False)
    k = shifted.groups.index("phase_qb")
    u = res["mean"][2 + k]
    assert np.exp(u) > 2.0  # the two phases disagree by 16 sd: the group needs inflating
    r = (shifted.base.model(res["best"]["z"][:2]) - shifted.base.value) / shifted.base.sigma
    chi2_g = float(np.sum(r[shifted.index == k] ** 2))
    n_g = int(np.sum(shifted.index == k))
    assert -np.exp(-2 * u) * chi2_g + n_g + u / tau**2 == pytest.approx(0.0, abs=1e-2)  # the MAP's stationarity
    others = [j for j, g in enumerate(shifted.groups) if g != "phase_qb"]
    assert np.all(np.exp(res["mean"][2:][others]) < 1.3)


def test_the_default_model_is_chosen_from_training_numbers_only():
    import pandas as pd

    t = pd.DataFrame({"variant": ["all", "drop_beta", "discrepancy"], "training_cost": [6.2, 7.0, 6.5]})
    assert loo.choose_default(t) == "all"
    assert loo.choose_default(t.assign(training_cost=[6.2, 5.0, 6.5])) == "drop_beta"  # a missed optimum
    with pytest.raises(ValueError, match="training-side"):
        loo.choose_default(t.assign(rb_qb_alt_drag_eps=[0.1, 0.05, 0.1]))
    source = inspect.getsource(loo.choose_default) + inspect.getsource(loo.training_cost) + inspect.getsource(loo.chi2)
    assert not [n for n in HELD_OUT if n in source] and not any(p in source for p in HELD_OUT_PREFIXES)
    # loo_table decides before it reads a held-out column: the choice sees a frame built of training columns
    body = inspect.getsource(loo.loo_table)
    assert body.index("choose_default(training)") < body.index("for q in QUANTITIES")


def test_the_loo_fits_see_no_held_out_number():
    """No fit rule of the study reads an RB or QPT artifact, and a held-out name cannot enter a variant's fit."""
    text = (ROOT / "workflow" / "rules" / "inference_loo.smk").read_text()
    for rule in ("inference_loo_fit", "inference_loo_profile"):
        block = re.search(rf"rule {rule}:\n(.*?)\n\n\n", text, re.S).group(1)
        inputs = block.split("output:")[0]
        assert not re.search(r"results/(rb|qpt|tables/rb|tables/qpt)", inputs) and "NOISE_FIT" not in inputs, rule
    bad = dataclasses.replace(linear(), observations=tuple(ROWS)[:-1] + ("rb_qb_alt_drag_eps",))
    with pytest.raises(ValueError):
        loo.drop_group(bad, "fig2")


def test_profile_valleys():
    assert loo.profile_valleys([0.3, 1.2, 1.3, 1.8, 2.1, 2.3], [700, 10, 6, 250, 200, 260]) == [2.1]
    assert loo.profile_valleys([0.3, 1.3, 2.1], [700, 6, 200]) == []


@pytest.mark.parametrize("change,key,allowed", [
    ({"inference": {"loo": {"groups": ["fig9"]}}}, "inference.loo.groups[0]", "fig2"),
    ({"inference": {"loo": {"groups": []}}}, "inference.loo.groups", ""),
    ({"inference": {"loo": {"profile": {"parameter": "lambda1_a"}}}}, "inference.loo.profile.parameter", "not fitted"),
    ({"inference": {"loo": {"predictive": {"rb_sequences": 10000}}}}, "inference.loo.predictive.rb_sequences", "exceeds"),
    ({"inference": {"loo": {"discrepancy": {"prior_sd_log": 0}}}}, "inference.loo.discrepancy.prior_sd_log", ""),
])
def test_bad_loo_config_names_file_and_key(tmp_path, change, key, allowed):
    msg = config_error(tmp_path, BASE, change, loo.check_config)
    assert "user.yaml" in msg and key in msg and allowed in msg and "\n" not in msg
