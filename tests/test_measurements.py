"""Measurement files (config.measurements): the paper's file is the default run's training data, and bad
files stop with one line naming file, row and column."""

import shutil
from pathlib import Path

import pytest
import yaml

from wahwah.config.configtools import ConfigError, load_yaml
from wahwah.config.devicefile import load_device_file
from wahwah.config.measurements import KINDS, check_against_run, read_measurements
from wahwah.config.runconfig import validate_run_config
from wahwah.experiments.observables import OBSERVABLES

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "config" / "measurements" / "vesterinen2014.csv"
DEVICE = load_device_file(ROOT / "config" / "devices" / "vesterinen2014.yaml")
HEADER = "kind,target,transmon,envelope,theta,bias_point,tg_ns,quantity,Am,fm_MHz,beta_ns,n_pulses,phase_step_deg,value,uncertainty,source,role"
GOOD = "phase,qa,qb,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,1.0,main text,"


def test_the_paper_file_is_the_default_runs_training_data(monkeypatch):
    monkeypatch.chdir(ROOT)
    run, _ = validate_run_config(load_yaml("config/config.yaml"), ["config/config.yaml"])
    m = read_measurements([PAPER], DEVICE, strobe=run["stroboscopic"])
    obs = run["inference"]["observations"]
    assert obs == m.observations() and len(obs) == 17
    assert {o["name"] for o in obs} <= set(OBSERVABLES)
    byname = {o["name"]: o for o in obs}  # the paper's numbers, as the main text and Table S3 quote them
    assert byname["phase_qb_wahwah_pi_deg"]["value"] == 38.0 and byname["phase_qa_drag_pi2_deg"]["value"] == 2.5
    assert byname["fig2_drag_pi_leaked_fraction"] == {"name": "fig2_drag_pi_leaked_fraction", "value": 0.5,
                                                      "sigma": 0.1, "source": "main text: ~50 % of P1b leaks "
                                                      "(SPAM few %, read-off)"}
    assert not m.held_out()
    # the files' pulses are the ones the workflow plays: Table S3 at bias point 1 (Wah-Wah pi: 0.9, 12.5 MHz, 0.9 ns)
    assert m.pulses[(1, 16.0, "qa", "wahwah", "pi")][0] == {"bias_point": 1, "tg_ns": 16.0, "target": "qa",
                                                            "envelope": "wahwah", "theta": "pi", "Am": 0.9,
                                                            "fm_MHz": 12.5, "beta_ns": 0.9}
    assert m.strobe["n_pulses"] == 4 and m.strobe["phase_step_deg"] == {"pi": 237.0, "pi/2": 319.0}


def _file(tmp_path, rows, header=HEADER, name="chip.csv"):
    path = tmp_path / name
    path.write_text("# a comment line\n" + header + "\n" + "\n".join(rows) + "\n")
    path.with_suffix(".yaml").write_text("description: test chip\npopulations: corrected\n")
    return path


@pytest.mark.parametrize("row,header,column,allowed", [
    ("echo,qa,qb,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,1.0,x,", HEADER, "kind", "unknown kind 'echo'"),
    ("phase,qa,qb,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,1.0,x", HEADER.replace(",uncertainty", "").replace(",role", ""),
     "uncertainty", "missing column"),
    ("phase,qa,qb,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,-1.0,x,", HEADER, "uncertainty", "allowed: > 0"),
    ("phase,qa,qb,wahwah,pi,7,16,,0.9,12.5,0.9,,,38.0,1.0,x,", HEADER, "bias_point", "no bias point 7"),
    ("phase,qa,qb,wahwah,pi,1,16,,1.5,12.5,0.9,,,38.0,1.0,x,", HEADER, "Am", "-1 <= Am <= 1"),
    ("phase,qb,qa,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,1.0,x,", HEADER, "target", "Wah-Wah pulses are defined"),
    ("rb,qb,qb,drag,pi,1,16,alt_drag_eps,,,0.7,,,0.05,0.01,Fig. 3,fit", HEADER, "role", "held out"),
    ("phase,qa,qc,wahwah,pi,1,16,,0.9,12.5,0.9,,,38.0,1.0,x,", HEADER, "transmon", "no transmon 'qc'"),
    ("strobe,qa,qb,wahwah,pi,1,16,P2,0.9,12.5,0.9,,237,0.0,0.03,x,", HEADER, "n_pulses", "required for a strobe row"),
])
def test_a_bad_row_names_file_row_and_column(tmp_path, row, header, column, allowed):
    path = _file(tmp_path, [GOOD, row], header=header if header != HEADER else HEADER)
    if header != HEADER:
        path.write_text(header + "\n" + row + "\n")
    before = sorted(p.name for p in tmp_path.iterdir())
    with pytest.raises(ConfigError) as err:
        read_measurements([path], DEVICE)
    msg = str(err.value)
    assert "\n" not in msg and "chip.csv" in msg and f"column '{column}'" in msg and allowed in msg, msg
    assert ("row 1" in msg) if header != HEADER else ("row 4" in msg)  # the CSV line, comment and header counted
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written


def test_rows_playing_one_pulse_must_agree_and_the_workflow_must_play_it(tmp_path):
    other = "strobe,qa,qb,wahwah,pi,1,16,P2,0.9,12.0,0.9,4,237,0.0,0.03,x,"
    with pytest.raises(ConfigError, match=r"row 4, column 'fm_MHz'.*row 3 plays the same pulse"):
        read_measurements([_file(tmp_path, [GOOD, other])], DEVICE)
    run = load_yaml(ROOT / "config" / "config.yaml")
    run["pulses"]["table"][0]["beta_ns"] = 0.8  # the workflow would play another Wah-Wah pi pulse
    m = read_measurements([_file(tmp_path, [GOOD])], DEVICE)
    with pytest.raises(ConfigError, match=r"chip.csv: row 3, column 'beta_ns'.*plays 0.8"):
        check_against_run(m, run)


def test_held_out_rows_and_kinds_never_become_observations(tmp_path):
    rb = "rb,qb,qb,drag,pi,1,16,alt_drag_eps,,,0.7,,,0.05,0.01,Fig. 3,"
    beta = "beta,qa,qa,drag,pi,1,16,,,,,,,0.6,0.1,Table S3,"
    path = _file(tmp_path, [GOOD, rb, beta])
    m = read_measurements([path], DEVICE)
    assert [o["name"] for o in m.observations()] == ["phase_qb_wahwah_pi_deg", "beta_qa_drag_tg16_ns"]
    assert [r["name"] for r in m.held_out()] == ["rb_qb_alt_drag_eps"]
    m = read_measurements([path], DEVICE, hold_out=("beta",))
    assert [o["name"] for o in m.observations()] == ["phase_qb_wahwah_pi_deg"]
    assert {r["name"] for r in m.held_out()} == {"rb_qb_alt_drag_eps", "beta_qa_drag_tg16_ns"}
    with pytest.raises(ConfigError, match="--hold-out.*'echo' is not a kind"):
        read_measurements([path], DEVICE, hold_out=("echo",))
    assert set(KINDS) == {"strobe", "phase", "beta", "leakage", "rb"}


def test_the_sidecar_is_required_and_checked(tmp_path):
    path = _file(tmp_path, [GOOD])
    path.with_suffix(".yaml").unlink()
    with pytest.raises(ConfigError, match="no sidecar"):
        read_measurements([path], DEVICE)
    path.with_suffix(".yaml").write_text("description: x\npopulations: raw\n")
    with pytest.raises(ConfigError, match=r"chip.yaml: key 'populations'.*allowed: \['measured', 'corrected'\]"):
        read_measurements([path], DEVICE)


def test_the_inference_plays_the_trains_as_measured_whatever_fig2_plays(monkeypatch, tmp_path):
    """Fig. 2 at another phase step (a user's exploration) is allowed; the inference stage still simulates the
    paper's trains at the measured 237 and 319 deg (config key inference_stroboscopic), never the figure's."""
    monkeypatch.chdir(ROOT)
    base = load_yaml("config/config.yaml")
    run, _ = validate_run_config(base, ["config/config.yaml"])
    assert run["inference_stroboscopic"] == run["stroboscopic"]
    change = yaml.safe_load(yaml.safe_dump(base))
    change["stroboscopic"]["phase_step_deg"]["pi"] = 200.0
    run, _ = validate_run_config(change, ["config/config.yaml"])
    assert run["stroboscopic"]["phase_step_deg"] == {"pi": 200.0, "pi/2": 319.0}
    assert run["inference_stroboscopic"]["phase_step_deg"] == {"pi": 237.0, "pi/2": 319.0}
    assert {k: v for k, v in run["inference_stroboscopic"].items() if k != "phase_step_deg"} == \
        {k: v for k, v in run["stroboscopic"].items() if k != "phase_step_deg"}
