"""Shared fixtures: the paper's device at bias point 1, its calibrated Table S3 pulses and open system; the
smoke workflow built once per session."""

import os
import threading
from pathlib import Path

# One BLAS thread per process, set before numpy loads OpenBLAS: pytest-xdist already runs a worker per
# core (and Snakemake runs each smoke job with its own thread count); more threads only contend.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
import pytest

from wahwah.physics.device import load_device
from wahwah.physics.engine import open_system
from wahwah.control.gates import calibrate
from wahwah.physics.model import driven_pair, driven_transmon
from wahwah.physics.pulses import THETAS, Shape
from smoke import shared_build

_BUILD = pytest.StashKey[threading.Thread]()

ROOT = Path(__file__).resolve().parents[1]
DEVICE_FILE = ROOT / "config" / "devices" / "vesterinen2014.yaml"
DT_NS = 0.2
LEVELS = 4  # the default truncation (config/config.yaml)
OPEN_LEVELS = 3  # the open-system tests run on three levels (the engine is general in d)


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
    return {key: calibrate(pair["qa"], shape, THETAS[key[1]], 1.0, DT_NS, fix_beta=True)
            for key, shape in TABLE_S3_BIAS1_TG16.items()}


@pytest.fixture(scope="session")
def system(device):
    return open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4)


@pytest.fixture(scope="session")
def pulses(device):
    """Calibrated 16 ns pulses of Table S3 (beta fixed, A calibrated): name -> (shape, amplitude, carrier)."""
    table = {("qa", "wahwah", "pi"): (0.9, 12.5, 0.9), ("qa", "wahwah", "pi/2"): (0.9, 25.0, 1.85),
             ("qa", "drag", "pi"): (0.0, 0.0, 0.6), ("qa", "drag", "pi/2"): (0.0, 0.0, 0.6),
             ("qb", "drag", "pi"): (0.0, 0.0, 0.7), ("qb", "drag", "pi/2"): (0.0, 0.0, 0.7)}
    out = {}
    for (target, env, theta), (am, fm, beta) in table.items():
        op = driven_transmon(device, target, target, OPEN_LEVELS)
        gate = calibrate(op, Shape(16.0, am, fm, beta), THETAS[theta], device.lambdas(target, target, OPEN_LEVELS)[0],
                         DT_NS, fix_beta=True)
        out[(target, env, theta)] = (gate.shape, gate.amplitude, target)
    return out


@pytest.fixture(scope="session")
def qb_calibrated(device):
    """Q_b DRAG pi and pi/2 with A and beta calibrated: theta -> (shape, amplitude, carrier)."""
    op = driven_transmon(device, "qb", "qb", OPEN_LEVELS)
    out = {}
    for theta in ("pi", "pi/2"):
        gate = calibrate(op, Shape(16.0, 0.0, 0.0, 0.3), THETAS[theta],
                         device.lambdas("qb", "qb", OPEN_LEVELS)[0], DT_NS)
        out[theta] = (gate.shape, gate.amplitude, "qb")
    return out


@pytest.fixture(scope="session")
def rng():
    return np.random.default_rng(20140601)


def _smoke_base(config) -> Path:
    """The folder shared by all pytest-xdist workers of this session (the session's own without xdist)."""
    base = config._tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def pytest_collection_finish(session):
    """Start the shared smoke build in the background as soon as a selected test needs it.

    The build (two cores for a few minutes) then overlaps the unit tests instead of waiting for the
    alphabetically last modules; the ``smoke_build`` fixture waits for it. Runs after ``-k``/``-m``
    deselection, so a selection without such a test builds nothing.
    """
    config = session.config
    if any("smoke_build" in getattr(item, "fixturenames", ()) for item in session.items):
        thread = threading.Thread(target=_build_quietly, args=(_smoke_base(config),), daemon=True)
        thread.start()
        config.stash[_BUILD] = thread


def _build_quietly(base: Path) -> None:
    try:
        shared_build(base)
    except Exception:  # noqa: BLE001 - the fixture reports the failure (shared_build keeps it)
        pass


def pytest_sessionfinish(session):
    thread = session.config.stash.get(_BUILD, None)
    if thread is not None:
        thread.join()


@pytest.fixture(scope="session")
def smoke_build(pytestconfig):
    """The smoke workflow, built once per test session (all pytest-xdist workers) by the README's command.

    Tests read it; a test that changes it works on a copy (``smoke.copy_build``).
    """
    return shared_build(_smoke_base(pytestconfig))


@pytest.fixture(scope="session")
def run_raw(tmp_path_factory):
    """The validated default run config at 3 levels (fast) and the paper's device mapping."""
    import yaml

    from wahwah.config.configtools import deep_merge
    from wahwah.config.runconfig import validate_run_config

    base = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg = deep_merge({**base, "device": str(DEVICE_FILE)}, {"numerics": {"levels": 3}})
    path = tmp_path_factory.mktemp("cfg") / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return validate_run_config(cfg, [str(path)])


def config_error(tmp_path, base: dict, change: dict, check) -> str:
    """The ConfigError message of the run config ``base`` (config.yaml) with ``change`` (user.yaml) on top:
    validated, then ``check(run, files)``; fails the test if nothing is refused."""
    import copy

    import yaml

    from wahwah.config.configtools import ConfigError, deep_merge
    from wahwah.config.runconfig import validate_run_config

    files = [tmp_path / "config.yaml", tmp_path / "user.yaml"]
    files[0].write_text(yaml.safe_dump(base))
    files[1].write_text(yaml.safe_dump(change))
    with pytest.raises(ConfigError) as err:
        run, _ = validate_run_config(deep_merge(copy.deepcopy(base), change), list(map(str, files)))
        check(run, list(map(str, files)))
    return str(err.value)

