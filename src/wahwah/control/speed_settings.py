"""Settings, grids and cross-checks of the speed-limit map and the bound (the workflow reads them at parse time).

The map's and the bound's grids of delta (MHz) and t_g (ns), their chunks, the probe and
envelope settings they take from the config's ``landscape`` and ``pulses`` sections, and the
checks the schema cannot make (ConfigError naming file and key). Imports nothing of the
simulation: cheap at parse time. The searches: :mod:`wahwah.control.speed_map` (DRAG and
Wah-Wah) and :mod:`wahwah.control.bound` (and optimal control).
"""

from __future__ import annotations

import numpy as np

from wahwah.config.configtools import ConfigError, key_path
from wahwah.physics.device import resolve

ROUND = 9  # decimals of grid values (MHz, ns): equal values compare equal
PROBE_KEYS = ("n_phases", "n_pulses", "buffer_ns", "beta_start_ns", "max_gate_error", "calibration_tol",
              "max_iterations")  # of the config's `landscape` section: the Fig. S3 leakage probe
PULSE_KEYS = ("sigma_over_tg", "edge_offset")  # of `pulses`: the envelope


def probe_settings(landscape_section: dict) -> dict:
    """The leakage probe and calibration settings of the config's ``landscape`` section (not its grid)."""
    return {k: landscape_section[k] for k in PROBE_KEYS}


def pulse_settings(pulses_section: dict) -> dict:
    """The envelope settings of the config's ``pulses`` section (not Table S3)."""
    return {k: pulses_section[k] for k in PULSE_KEYS}


def bias_point_deltas(device_raw: dict) -> dict[int, float]:
    """delta / 2pi (MHz) of every bias point of a validated device mapping."""
    return {int(b): resolve(device_raw, int(b)).delta_MHz() for b in sorted(device_raw["bias_points"], key=int)}


def check_settings(settings: dict, device_raw: dict, where=lambda parts: "<config>") -> None:
    """Cross-checks the schema cannot make; ConfigError names the file (``where(parts)``) and key."""
    def fail(parts, message):
        raise ConfigError(f"{where(parts)}: key '{key_path(parts)}': {message}")

    known = sorted(int(b) for b in device_raw["bias_points"])
    if settings["bias_point"] not in known:
        fail(["speed_map", "bias_point"], f"bias point {settings['bias_point']} is not in the device file; "
             f"allowed: {known}")
    for name in ("delta_MHz", "tg_ns"):
        if settings[name]["max"] < settings[name]["min"]:
            fail(["speed_map", name, "max"], f"must not be below {name}.min = {settings[name]['min']}")
    grid = settings["landscape"]
    if grid["fm_max_MHz"] <= grid["fm_min_MHz"]:
        fail(["speed_map", "landscape", "fm_max_MHz"], f"must exceed fm_min_MHz = {grid['fm_min_MHz']}")
    if settings["chunks"] > len(delta_grid(settings)):
        fail(["speed_map", "chunks"], f"{settings['chunks']} chunks for {len(delta_grid(settings))} delta values; "
             "allowed: at most one chunk per delta")


def axis(spec: dict) -> np.ndarray:
    """Values min, min + step, ... <= max (inclusive within 1e-9 of a step), rounded."""
    n = int(np.floor((spec["max"] - spec["min"]) / spec["step"] + 1e-9)) + 1
    return np.round(spec["min"] + spec["step"] * np.arange(n), ROUND)


def delta_grid(settings: dict, extra_MHz=()) -> np.ndarray:
    """Sorted unique delta values (MHz): the ``delta_MHz`` range plus ``extra_MHz`` (e.g. the bias points')."""
    values = np.concatenate([axis(settings["delta_MHz"]), np.round(np.asarray(list(extra_MHz), float), ROUND)])
    return np.unique(values)


def tg_grid(settings: dict) -> np.ndarray:
    """Gate times (ns) of the map, ascending."""
    return axis(settings["tg_ns"])


def chunk(values: np.ndarray, index: int, count: int) -> np.ndarray:
    """Chunk ``index`` of ``count``: every count-th value from the index-th (cheap and dear deltas mixed)."""
    if not 0 <= index < count:
        raise ValueError(f"chunk {index} of {count}")
    return np.asarray(values)[index::count]


def check_threshold(value: float, name: str) -> float:
    """``value`` if 0 < value < 1, else ConfigError naming ``name`` (an option or key)."""
    if not 0 < value < 1:
        raise ConfigError(f"{name}: threshold {value:g}; allowed: 0 < threshold < 1")
    return float(value)


def optimal_basis(settings: dict, tg_ns: float, rate_GSps: float) -> dict:
    """The ``optimal`` settings with ``basis`` clipped to the pulse's samples (t_g x rate)."""
    return {**settings, "basis": int(min(settings["basis"], round(tg_ns * rate_GSps)))}


def bound_settings(run: dict) -> tuple[dict, dict]:
    """(settings of :func:`wahwah.control.bound.bound`, its optimiser settings) of a validated run config:
    ``beyond.bound``'s grids, thresholds, thetas and chunks with ``speed_map``'s bias point, search and landscape;
    ``optimal`` with ``beyond.bound``'s max_iterations and random_starts."""
    b, sm = run["beyond"]["bound"], run["speed_map"]
    settings = {**{k: sm[k] for k in ("bias_point", "bias_point_deltas", "search", "landscape")},
                **{k: b[k] for k in ("thresholds", "delta_MHz", "tg_ns", "thetas", "chunks")}}
    return settings, {**run["optimal"], "max_iterations": b["max_iterations"], "random_starts": b["random_starts"]}


def check_bound(settings: dict, rate_GSps: float, n_deltas: int, where=lambda parts: "<config>") -> None:
    """Cross-checks of :func:`bound_settings`' settings the schema cannot make (ConfigError naming the key)."""
    def fail(parts, message):
        raise ConfigError(f"{where(parts)}: key '{key_path(parts)}': {message}")

    for name in ("delta_MHz", "tg_ns"):
        if settings[name]["max"] < settings[name]["min"]:
            fail(["beyond", "bound", name, "max"], f"must not be below {name}.min = {settings[name]['min']}")
    samples = tg_grid(settings) * rate_GSps
    if np.any(np.abs(samples - np.round(samples)) > 1e-9):
        fail(["beyond", "bound", "tg_ns"], f"every t_g must be a whole number of samples at pulses.sample_rate_GSps "
             f"= {rate_GSps:g}; allowed: min and step multiples of {1 / rate_GSps:g} ns")
    if settings["chunks"] > n_deltas:
        fail(["beyond", "bound", "chunks"], f"{settings['chunks']} chunks for {n_deltas} delta values; allowed: at "
             "most one chunk per delta")
