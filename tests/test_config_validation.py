"""Bad input stops the run with one message naming the file, the key and what is allowed."""

import copy

import pytest
import yaml

from wahwah.config.configtools import ConfigError, deep_merge
from wahwah.physics.device import load_device
from wahwah.config.runconfig import validate_run_config

from conftest import DEVICE_FILE, ROOT

BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE["device"] = str(DEVICE_FILE)


def run_with(tmp_path, change=None, drop=None, device_text=None):
    """Validate the default config with ``change`` deep-merged in a second file."""
    cfg = copy.deepcopy(BASE)
    if device_text is not None:
        dev = tmp_path / "device.yaml"
        dev.write_text(device_text)
        cfg["device"] = str(dev)
    base_file = tmp_path / "config.yaml"
    base_file.write_text(yaml.safe_dump(cfg))
    user_file = tmp_path / "user.yaml"
    user_file.write_text(yaml.safe_dump(change or {}))
    merged = deep_merge(cfg, change or {})
    for key in drop or []:
        merged.pop(key)
    return validate_run_config(merged, [str(base_file), str(user_file)])


CASES = [
    ("unknown top-level key", {"gate_time_ns": [16]}, "user.yaml", "gate_time_ns", "allowed keys"),
    ("unknown nested key", {"numerics": {"dt": 0.1}}, "user.yaml", "numerics.dt", "allowed keys"),
    ("wrong type", {"gate_times_ns": ["16"]}, "user.yaml", "gate_times_ns[0]", "expected number"),
    ("negative gate time", {"gate_times_ns": [-16]}, "user.yaml", "gate_times_ns[0]", "must be > 0"),
    ("zero time step", {"numerics": {"dt_ns": 0}}, "user.yaml", "numerics.dt_ns", "must be > 0"),
    ("too few levels", {"numerics": {"levels": 2}}, "user.yaml", "numerics.levels", "must be >= 3"),
    ("unknown bias point", {"bias_points": [1, 7]}, "user.yaml", "bias_points[1]", "allowed: [1, 2, 3]"),
    ("bad theta", {"pulses": {"table": [{"bias_point": 1, "tg_ns": 16, "target": "qa", "envelope": "drag",
                                         "theta": "pi/4", "beta_ns": 0.6}]}},
     "user.yaml", "pulses.table[0].theta", "allowed values"),
    ("|Am| > 1", {"pulses": {"table": [{"bias_point": 1, "tg_ns": 16, "target": "qa", "envelope": "wahwah",
                                        "theta": "pi", "Am": 1.2, "fm_MHz": 12.5, "beta_ns": 0.9}]}},
     "user.yaml", "pulses.table[0].Am", "must be <= 1"),
    ("strobe bias point not simulated", {"bias_points": [2]}, "config.yaml", "stroboscopic.bias_point",
     "must be one of bias_points"),
    ("T2 > 2 T1", {"device_overrides": {"transmons": {"qa": {"coherence": {"T2_echo_us": 16.0}}}}},
     "with device_overrides from", "transmons.qa.coherence.T2_echo_us", "T2 <= 2*T1"),
    ("coupling <= 0", {"device_overrides": {"drives": {"qa": {"couplings": {"qa": [0.0, 2.4], "qb": [0.5, 1.2]}}}}},
     "user.yaml", "drives.qa.couplings.qa[0]", "must be > 0"),
    ("positive anharmonicity", {"device_overrides": {"transmons": {"qa": {"anharmonicity_MHz": 367.0}}}},
     "user.yaml", "transmons.qa.anharmonicity_MHz", "must be < 0"),
    ("alternating buffer shorter than t_g + 4 ns", {"rb": {"alternating": {"tb_min_ns": 18.0}}},
     "user.yaml", "rb.alternating.tb_min_ns", "allowed: >= t_g + 4 ns"),
    ("RB gate time not calibrated", {"rb": {"gate_times_ns": [16, 18]}}, "user.yaml", "rb.gate_times_ns[1]",
     "is not one of gate_times_ns"),
    ("unknown Pauli set", {"rb": {"pauli_sets": ["clifford"]}}, "user.yaml", "rb.pauli_sets[0]", "allowed values"),
    ("RB span beyond the noise ensemble", {"rb": {"span_us": 8.0}}, "user.yaml", "rb.span_us",
     "must not exceed decoherence.t_max_us"),
    ("idle time beyond the noise ensemble", {"qpt": {"t_idle_us": [0.0, 3.99]}}, "user.yaml", "qpt.t_idle_us[1]",
     "allowed: <= "),
    ("no shots", {"qpt": {"shots_per_sequence": 0}}, "user.yaml", "qpt.shots_per_sequence", "must be >= 1"),
    ("readout shots", {"readout": {"shots": 0}}, "user.yaml", "readout.shots", "must be >= 1"),
    ("single-shot fidelity 0", {"device_overrides": {"transmons": {"qa": {"readout": {"single_shot_fidelity": 0.0}}}}},
     "user.yaml", "transmons.qa.readout.single_shot_fidelity", "must be > 0"),
    ("single-shot fidelity above 1", {"device_overrides": {"transmons": {"qb": {"readout": {"single_shot_fidelity": 1.2}}}}},
     "user.yaml", "transmons.qb.readout.single_shot_fidelity", "must be <= 1"),
    ("QPT gate time without RB", {"qpt": {"gate_times_ns": [18]}}, "user.yaml", "qpt.gate_times_ns[0]",
     "is not one of rb.gate_times_ns"),
    ("robustness bias point not simulated", {"beyond": {"bias_point": 4}}, "user.yaml", "beyond.bias_point",
     "must be one of bias_points"),
    ("negative AWG bandwidth", {"beyond": {"awg": {"bandwidth_MHz": -100.0}}}, "user.yaml", "beyond.awg.bandwidth_MHz",
     "must be > 0"),
    ("zero DAC bits", {"beyond": {"awg": {"bits": [0, 10]}}}, "user.yaml", "beyond.awg.bits[0]", "must be >= 2"),
    ("negative DAC bits", {"beyond": {"awg": {"bits": [-8]}}}, "user.yaml", "beyond.awg.bits[0]", "must be >= 2"),
    ("robustness threshold 1", {"beyond": {"max_P2b": 1.0}}, "user.yaml", "beyond.max_P2b", "must be < 1"),
    ("robustness threshold 0", {"beyond": {"max_P2b": 0.0}}, "user.yaml", "beyond.max_P2b", "must be > 0"),
    ("unknown AWG filter", {"beyond": {"awg": {"filter": "bessel"}}}, "user.yaml", "beyond.awg.filter", "allowed values"),
    ("typo in device key", {"device_overrides": {"transmons": {"qa": {"f01_Ghz": 6.3}}}},
     "user.yaml", "transmons.qa.f01_Ghz", "allowed keys"),
    ("simultaneous pair off the engine", {"chip": {"simultaneous": {"pair": ["qa", "qc"]}}}, "user.yaml",
     "chip.simultaneous.pair", "allowed: [qa, qb]"),
    ("even relative-phase grid", {"chip": {"simultaneous": {"phase_points": 14}}}, "user.yaml",
     "chip.simultaneous.phase_points", "allowed: an odd number"),
    ("alternating buffer too short", {"chip": {"simultaneous": {"alternating_tb_ns": 10.0}}}, "user.yaml",
     "chip.simultaneous.alternating_tb_ns", "allowed: >= t_g + 4"),
    ("wahwah without Table S3 rows", {"chip": {"tg_ns": 18.0}}, "config.yaml", "chip.simultaneous.families",
     "allowed without them: [drag]"),
]


@pytest.mark.parametrize("name, change, file_part, key, allowed", CASES, ids=[c[0] for c in CASES])
def test_bad_config_is_rejected_with_file_key_and_allowed(tmp_path, name, change, file_part, key, allowed):
    with pytest.raises(ConfigError) as err:
        run_with(tmp_path, change)
    message = str(err.value)
    assert file_part in message and f"'{key}'" in message and allowed in message, message


def test_missing_key(tmp_path):
    with pytest.raises(ConfigError, match=r"config.yaml: key 'numerics'.*required"):
        run_with(tmp_path, drop=["numerics"])


def test_device_file_missing(tmp_path):
    with pytest.raises(ConfigError, match=r"nowhere\.yaml: device file does not exist"):
        run_with(tmp_path, {"device": str(tmp_path / "nowhere.yaml")})


def test_device_file_not_yaml(tmp_path):
    with pytest.raises(ConfigError, match=r"device\.yaml: not valid YAML"):
        run_with(tmp_path, device_text="transmons: [unclosed\n")


def test_device_bias_point_incomplete(tmp_path):
    text = DEVICE_FILE.read_text().replace("      f01_GHz: 6.636\n", "")
    with pytest.raises(ConfigError, match=r"key 'bias_points.2.qb.f01_GHz': missing"):
        run_with(tmp_path, device_text=text)


def test_unknown_bias_point_for_library_users():
    with pytest.raises(ConfigError, match=r"bias point 9 is not in the device file; allowed: \[1, 2, 3\]"):
        load_device(DEVICE_FILE, 9)


def _reversed_keys(value):
    if isinstance(value, dict):
        return {k: _reversed_keys(value[k]) for k in reversed(list(value))}
    return [_reversed_keys(v) for v in value] if isinstance(value, list) else value


def test_params_text_does_not_depend_on_the_merge_order(tmp_path):
    """Snakemake merges override files in a key order of its own and reruns a rule whose params' text changes:
    a merged config whose mappings come in another order validates to the same text. Fig. 2's own phase step
    leaves the inference stage's trains (played at the measurement file's steps) as they were, to the byte."""
    base_file, user = tmp_path / "config.yaml", tmp_path / "user.yaml"
    base_file.write_text(yaml.safe_dump(BASE, sort_keys=False))
    change = {"stroboscopic": {"phase_step_deg": {"pi": 200.0}}}
    user.write_text(yaml.safe_dump(change))
    merged = deep_merge(copy.deepcopy(BASE), change)
    plain, _ = validate_run_config(merged, [str(base_file), str(user)])
    shuffled, _ = validate_run_config(_reversed_keys(merged), [str(base_file), str(user)])
    assert list(_reversed_keys(merged)) != list(merged) and repr(shuffled) == repr(plain)
    default, _ = validate_run_config(copy.deepcopy(BASE), [str(base_file)])
    assert plain["stroboscopic"]["phase_step_deg"]["pi"] == 200.0
    assert repr(shuffled["inference_stroboscopic"]) == repr(default["inference_stroboscopic"])


def test_default_config_is_valid_and_defaults_filled(tmp_path):
    cfg, device = run_with(tmp_path)
    assert cfg["numerics"]["levels"] == 4 and device["name"] == "vesterinen2014"
    partial = copy.deepcopy(BASE)
    del partial["calibration"]["xtol"]
    filled, _ = validate_run_config(partial, [])
    assert filled["calibration"]["xtol"] == 1e-6
