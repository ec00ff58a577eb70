"""Shared fixtures: the paper's device and its calibrated Table S3 pulses."""

from pathlib import Path

import numpy as np
import pytest

from wahwah.device import load_device
from wahwah.gates import calibrate
from wahwah.model import driven_pair
from wahwah.pulses import Shape

ROOT = Path(__file__).resolve().parents[1]
DEVICE_FILE = ROOT / "config" / "devices" / "vesterinen2014.yaml"
DT_NS = 0.2
LEVELS = 4  # the default truncation (config/config.yaml)


@pytest.fixture(scope="session")
def device():
    return load_device(DEVICE_FILE, 1)


@pytest.fixture(scope="session")
def pair(device):
    return driven_pair(device, "qa", LEVELS)


TABLE_S3_BIAS1_TG16 = {
    ("drag", "pi"): Shape(16.0, beta_ns=0.6),
    ("wahwah", "pi"): Shape(16.0, 0.9, 12.5, 0.9),
    ("drag", "pi/2"): Shape(16.0, beta_ns=0.6),
    ("wahwah", "pi/2"): Shape(16.0, 0.9, 25.0, 1.85),
}


@pytest.fixture(scope="session")
def paper_gates(pair):
    """Table S3 pulses at bias point 1, tg = 16 ns, A_theta calibrated at fixed beta."""
    thetas = {"pi": np.pi, "pi/2": np.pi / 2}
    return {key: calibrate(pair["qa"], shape, thetas[key[1]], 1.0, DT_NS, fix_beta=True)
            for key, shape in TABLE_S3_BIAS1_TG16.items()}
