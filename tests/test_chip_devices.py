"""Devices of N transmons on one feedline: the schema, its cross-references, and bad input.

Every bad device gives one ConfigError line naming the file and the key; the two-transmon
paper device resolves exactly as before.
"""

import copy
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from wahwah.config.configtools import ConfigError
from wahwah.config.devicefile import load_device_file
from wahwah.config.runconfig import validate_run_config
from wahwah.physics.device import load_device
from wahwah.physics.model import driven_transmon

from conftest import DEVICE_FILE, ROOT

EXAMPLE = ROOT / "config/devices/four_transmon_example.yaml"
EXAMPLE_RAW = yaml.safe_load(EXAMPLE.read_text())


def write(tmp_path: Path, raw: dict, name: str = "dev.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def test_four_transmon_example_resolves_with_every_drive_reaching_every_transmon():
    dev = load_device(EXAMPLE, 1)
    assert dev.names == ("qa", "qb", "qc", "qd")
    for drive in dev.names:
        assert dev.carrier_GHz(drive) == dev.transmons[drive].f01_GHz
        for k in dev.names:
            assert dev.lambdas(drive, k, 3).shape == (2,)
    # qc's drive puts Q_a's 1-2 transition 100 MHz below and Q_d's 70 MHz above its carrier (the example's design)
    for spectator, delta in (("qa", -100.0), ("qd", 70.0)):
        e = driven_transmon(dev, spectator, "qc", 3).energies / (2 * np.pi) * 1e3
        assert e[2] - e[1] == pytest.approx(delta, abs=1e-9)


def test_example_pair_is_the_paper_pair_at_bias_point_1():
    """Q_a and Q_b of the example are the paper's: same frequencies, coherence and Q_a-drive couplings."""
    chip, paper = load_device(EXAMPLE, 1), load_device(DEVICE_FILE, 1)
    for k in ("qa", "qb"):
        assert chip.transmons[k] == paper.transmons[k]
        assert np.array_equal(chip.lambdas("qa", k, 4), paper.lambdas("qa", k, 4))
        assert np.array_equal(chip.lambdas("qb", k, 4), paper.lambdas("qb", k, 4))


def test_paper_device_unchanged():
    """The two-transmon file resolves to the pair alone, drives named after each, in file order."""
    dev = load_device(DEVICE_FILE, 1)
    assert dev.names == ("qa", "qb") and tuple(dev.couplings) == ("qa", "qb")
    assert dev.delta_MHz() == pytest.approx(57.0)


def _bad(mutate):
    raw = copy.deepcopy(EXAMPLE_RAW)
    mutate(raw)
    return raw


BAD = {
    "one transmon": (lambda r: (r["transmons"].pop("qb"), r["transmons"].pop("qc"), r["transmons"].pop("qd")),
                     "transmons", "at least 2"),
    "drive of no transmon": (lambda r: r["drives"].update(qz={}), "drives.qz", "no transmon 'qz'"),
    "drive missing a coupling": (lambda r: r["drives"]["qc"]["couplings"].pop("qd"), "drives.qc.couplings.qd",
                                 "lists every transmon"),
    "coupling of no transmon": (lambda r: r["drives"]["qc"]["couplings"].update(qz=[1.0, 1.4]),
                                "drives.qc.couplings.qz", "no transmon"),
    "coupling list too short": (lambda r: r["drives"]["qa"]["couplings"].update(qd=[0.2]),
                                "drives.qa.couplings.qd", "at least 2"),
    "transmon without a drive": (lambda r: r["drives"].pop("qd"), "drives.qd", "every transmon has a drive"),
    "bias point of no transmon": (lambda r: r["bias_points"].update({1: {"qz": {"f01_GHz": 6.0}}}),
                                  "bias_points.1.qz", "no transmon"),
    "name of a 1-2 carrier": (lambda r: r["transmons"].update(q12=copy.deepcopy(r["transmons"]["qd"])),
                              "transmons.q12", "1-2 carriers"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_device_names_file_and_key(tmp_path, case):
    mutate, key, allowed = BAD[case]
    path = write(tmp_path, _bad(mutate))
    with pytest.raises(ConfigError) as err:
        load_device_file(path)
    message = str(err.value)
    assert "\n" not in message
    assert message.startswith(str(path)) and f"'{key}'" in message and allowed in message


def test_duplicate_transmon_name_is_refused(tmp_path):
    """YAML keeps the last of two equal keys silently; the loader refuses them, naming the line."""
    text = EXAMPLE.read_text().replace("  qc:                   # hypothetical", "  qb:                   # twice")
    path = tmp_path / "dup.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"dup\.yaml: not valid YAML: .*'qb' appears twice"):
        load_device_file(path)


def test_run_config_is_not_a_device(tmp_path):
    with pytest.raises(ConfigError, match=r"config\.yaml: key 'device': this is a run config, not a device file"):
        load_device_file(ROOT / "config/config.yaml")


def test_paper_stages_need_the_pair(tmp_path):
    raw = copy.deepcopy(EXAMPLE_RAW)
    raw["transmons"]["q1"] = raw["transmons"].pop("qa")
    raw["drives"]["q1"] = raw["drives"].pop("qa")
    for spec in raw["drives"].values():
        spec["couplings"]["q1"] = spec["couplings"].pop("qa")
    device = write(tmp_path, raw)
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    cfg["device"] = str(device)
    run = write(tmp_path, cfg, "run.yaml")
    with pytest.raises(ConfigError, match=r"run\.yaml: key 'device': .* has no transmon 'qa'"):
        validate_run_config(cfg, [str(run)])


def test_chip_stage_checks_its_device_and_pair(tmp_path):
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    cfg["chip"]["simultaneous"]["pair"] = ["qa", "qz"]
    run = write(tmp_path, cfg, "run.yaml")
    with pytest.raises(ConfigError, match=r"run\.yaml: key 'chip\.simultaneous\.pair\[1\]': no transmon 'qz'"):
        validate_run_config(cfg, [str(run)])
    cfg["chip"]["simultaneous"]["pair"] = ["qa", "qb"]
    cfg["chip"]["device"] = "config/config.yaml"
    run = write(tmp_path, cfg, "run.yaml")
    with pytest.raises(ConfigError, match=r"key 'chip\.device': config/config\.yaml is not a valid device file"):
        validate_run_config(cfg, [str(run)])


def test_duplicate_key_in_a_run_config(tmp_path):
    text = (ROOT / "config/config.yaml").read_text() + "\nchip: {enabled: true}\n"
    run = tmp_path / "run.yaml"
    run.write_text(text)
    with pytest.raises(ConfigError, match=r"run\.yaml: not valid YAML: .*'chip' appears twice"):
        validate_run_config(yaml.safe_load(text), [str(run)])


def test_design_refuses_a_run_config_as_device_in_one_line(tmp_path):
    """`wahwah design config/config.yaml ...` ended in a traceback: now one line, exit 1, nothing written."""
    out = tmp_path / "t.csv"
    proc = subprocess.run([sys.executable, "-m", "wahwah.cli", "design", "config/config.yaml", "--bias-point", "1",
                           "--tg", "16", "--theta", "pi", "--csv", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 1 and not out.exists()
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "config/config.yaml: key 'device': this is a run config" in lines[0]
