"""Helpers shared by the thin Snakemake scripts (imported first by each of them)."""

import json
import logging
import sys
from pathlib import Path

# The checkout's own library first, so a workflow run uses the code beside it.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))


def logger(snakemake) -> logging.Logger:
    """A logger writing to the rule's log file (and nowhere else)."""
    log = logging.getLogger(snakemake.rule)
    log.setLevel(logging.INFO)
    handler = logging.FileHandler(snakemake.log[0], mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(handler)
    return log


def open_system_of(snakemake, bias_point=None):
    """The open system a decoherence-stage job simulates (at the stage's bias point by default)."""
    from wahwah.physics.device import load_device
    from wahwah.physics.engine import system_from_settings

    p = snakemake.params
    bias = p.settings["bias_point"] if bias_point is None else bias_point
    device = load_device(p.device, bias, p.overrides)
    return system_from_settings(device, p.numerics, resolved_noise(snakemake, p.settings))


def resolved_noise(snakemake, settings: dict) -> dict:
    """``settings`` with each ``fitted`` correlation time replaced by the noise fit's (input ``correlation``)."""
    taus = settings["correlation_time_us"]
    if "fitted" not in taus.values():
        return settings
    fit = json.loads(Path(snakemake.input.correlation[0]).read_text())
    return {**settings, "correlation_time_us": {k: fit[k] if v == "fitted" else v for k, v in taus.items()}}


def rb_system_of(snakemake):
    """(open system at the RB bias point with the virtual-Z stage's omega_01^b coupling to Q_a, that coupling)."""
    from wahwah.experiments.virtualz import with_coupling

    coupling = json.loads(Path(snakemake.input.coupling).read_text())["used"]
    return with_coupling(open_system_of(snakemake, snakemake.params.rb["bias_point"]), "qb", "qa", coupling), coupling


def inference_problem_of(snakemake):
    """(inference Problem of the run's training data, device mapping) from the readout stage's tables
    (inputs ``readout``, ``gates``, ``pulses12``; params ``device``, ``overrides``, ``cfg``)."""
    import pandas as pd

    from wahwah.analysis.inference import chain_from_tables, problem_from_config
    from wahwah.config.devicefile import load_device_file
    from wahwah.physics.device import resolve

    p, i = snakemake.params, snakemake.input
    raw = load_device_file(p.device, p.overrides)
    chain = chain_from_tables(resolve(raw, p.cfg["stroboscopic"]["bias_point"]), pd.read_csv(i.readout),
                              pd.read_csv(i.gates), pd.read_csv(i.pulses12), p.cfg["readout"]["tg_ns"],
                              p.cfg["numerics"])
    return problem_from_config(p.cfg, raw, chain), raw
