"""The run configuration (config/config.yaml and --configfile overrides), validated as a whole.

Everything is checked before any job runs: the schema, the device file, and the
cross-references between them (bias points, gate times, Table S3 rows).
"""

from __future__ import annotations

from collections import Counter

from wahwah.config.configtools import ConfigError, file_setting, key_path, load_yaml, ordered_like, validate
from wahwah.config.devicefile import TRANSMONS, load_device_file
from wahwah.config.measurements import check_against_run, read_measurements
from wahwah.config.pulsetable import table_key


def validate_run_config(config: dict, configfiles: list[str]) -> tuple[dict, dict]:
    """Return (filled config, validated device mapping); raise ConfigError naming file and key."""
    files = [str(f) for f in configfiles]
    default_file = files[-1] if files else "<config>"
    loaded = [load_yaml(f, "config file") for f in files]  # a key given twice in one file: Snakemake keeps the last
    if loaded:  # key order as the lowest-precedence file (the workflow's `configfile:`) has it, whatever overrides
        config = ordered_like(config, loaded[0])

    def where(parts: list) -> str:
        return file_setting(parts, files, default_file)

    cfg = validate(config, "config", default_file, locate=where)
    device = load_device_file(cfg["device"], cfg["device_overrides"], where(["device_overrides"]))
    known = sorted(int(k) for k in device["bias_points"])

    def fail(parts: list, message: str):
        raise ConfigError(f"{where(parts)}: key '{key_path(parts)}': {message}")

    missing = [k for k in TRANSMONS if k not in device["transmons"]]
    if missing:
        fail(["device"], f"{cfg['device']} has no transmon {missing[0]!r}: the paper's stages drive the pair "
             f"{list(TRANSMONS)} (other transmons are spectators of the chip stage); allowed: a device with both")

    for i, b in enumerate(cfg["bias_points"]):
        if b not in known:
            fail(["bias_points", i], f"bias point {b} is not in {cfg['device']}; allowed: {known}")
    for i, row in enumerate(cfg["pulses"]["table"]):
        if row["bias_point"] not in known:
            fail(["pulses", "table", i, "bias_point"], f"bias point {row['bias_point']} is not in "
                 f"{cfg['device']}; allowed: {known}")
        if row["envelope"] == "drag" and (row["Am"] != 0.0 or row["fm_MHz"] != 0.0):
            fail(["pulses", "table", i, "Am"], "a drag row has no sideband modulation; allowed: Am = fm_MHz = 0")
        if row["envelope"] == "wahwah" and row["target"] != "qa":
            fail(["pulses", "table", i, "target"], "Wah-Wah pulses are defined for the Q_a drive; allowed: qa")
    counts = Counter(table_key(r) for r in cfg["pulses"]["table"])
    for i, row in enumerate(cfg["pulses"]["table"]):
        if counts[table_key(row)] > 1:
            fail(["pulses", "table", i], f"duplicate row for {table_key(row)}; allowed: one row per gate")

    def check_stage(section: str, envelopes: tuple, purpose: str) -> None:
        """A stage's bias point and gate time are simulated and Table S3 has its Q_a pulses."""
        stage = cfg[section]
        if stage["bias_point"] not in cfg["bias_points"]:
            fail([section, "bias_point"], f"must be one of bias_points {cfg['bias_points']}")
        if float(stage["tg_ns"]) not in [float(t) for t in cfg["gate_times_ns"]]:
            fail([section, "tg_ns"], f"must be one of gate_times_ns {cfg['gate_times_ns']}")
        for env in envelopes:
            for theta in ("pi", "pi/2"):
                if (stage["bias_point"], float(stage["tg_ns"]), "qa", env, theta) not in counts:
                    fail(["pulses", "table"], f"needs a row for the {env} {theta} Q_a pulse at bias point "
                         f"{stage['bias_point']}, tg_ns {stage['tg_ns']} (used by {purpose})")

    check_stage("stroboscopic", ("drag", "wahwah"), "Figs. 2 and S2")
    check_stage("decoherence", ("wahwah",), "the virtual-Z calibration")
    dec = cfg["decoherence"]
    scan = dec["virtual_z"]["coupling_scan"]
    if scan["min"] >= scan["max"]:
        fail(["decoherence", "virtual_z", "coupling_scan", "max"], "must exceed coupling_scan.min")
    if dec["idling"]["t_max_us"] > dec["t_max_us"]:
        fail(["decoherence", "idling", "t_max_us"], f"must not exceed decoherence.t_max_us = {dec['t_max_us']}")
    check_rb(cfg, counts, fail)
    check_qpt(cfg, fail)
    check_chip(cfg, fail)
    if cfg["beyond"]["bias_point"] not in cfg["bias_points"]:
        fail(["beyond", "bias_point"], f"must be one of bias_points {cfg['bias_points']}")
    if float(cfg["readout"]["tg_ns"]) not in [float(t) for t in cfg["gate_times_ns"]]:
        fail(["readout", "tg_ns"], f"{cfg['readout']['tg_ns']} is not one of gate_times_ns {cfg['gate_times_ns']}")
    land = cfg["landscape"]
    if land["n_Am"] > 1:
        k = -land["Am_min"] * (land["n_Am"] - 1) / (land["Am_max"] - land["Am_min"])
        if abs(k - round(k)) > 1e-9:
            fail(["landscape", "n_Am"], f"the A_m grid from {land['Am_min']} to {land['Am_max']} with "
                 f"{land['n_Am']} points misses A_m = 0 (the DRAG column); allowed: e.g. an odd n_Am on [-1, 1]")
    if land["fm_max_MHz"] <= land["fm_min_MHz"]:
        fail(["landscape", "fm_max_MHz"], f"must exceed fm_min_MHz = {land['fm_min_MHz']}")
    inf = cfg["inference"]
    strobe = cfg["stroboscopic"]
    # the trains the inference stage plays: Figs. 2 and S2's, at the phase steps the files were measured with
    cfg["inference_stroboscopic"] = strobe
    if inf["enabled"] and inf["measurements"]:  # the files' fit rows join inference.observations, in order
        m = read_measurements(inf["measurements"], device, strobe=strobe)
        check_against_run(m, cfg)
        inf["observations"] = list(inf["observations"]) + m.observations()
        measured = m.strobe.get("phase_step_deg", {}) if m.strobe else {}
        cfg["inference_stroboscopic"] = {**strobe, "phase_step_deg": {**strobe["phase_step_deg"], **measured}}
    return cfg, device


def check_rb(cfg: dict, table: dict, fail) -> None:
    """The RB stage's bias point, gate times, Table S3 rows, buffers and span are realisable."""
    rb = cfg["rb"]
    if rb["bias_point"] not in cfg["bias_points"]:
        fail(["rb", "bias_point"], f"must be one of bias_points {cfg['bias_points']}")
    for i, tg in enumerate(rb["gate_times_ns"]):
        if float(tg) not in [float(t) for t in cfg["gate_times_ns"]]:
            fail(["rb", "gate_times_ns", i], f"{tg} is not one of gate_times_ns {cfg['gate_times_ns']}")
        if "paper" in rb["wahwah_parameters"]:
            for theta in ("pi", "pi/2"):
                if (rb["bias_point"], float(tg), "qa", "wahwah", theta) not in table:
                    fail(["rb", "wahwah_parameters"], f"'paper' needs a Table S3 row (pulses.table) for the Wah-Wah "
                         f"{theta} Q_a pulse at bias point {rb['bias_point']}, tg_ns {tg}; allowed: [optimised]")
        tb_alt = rb["alternating"]["tb_min_ns"]
        if tb_alt is not None and tb_alt < float(tg) + 4.0:
            fail(["rb", "alternating", "tb_min_ns"], f"{tb_alt} ns is shorter than t_g + 4 ns = {float(tg) + 4:g} ns "
                 f"at tg_ns {tg}: the other transmon's pulse must fit centred in the buffer; allowed: >= t_g + 4 ns "
                 "or null (t_g + 4 ns)")
    if rb["span_us"] > cfg["decoherence"]["t_max_us"]:
        fail(["rb", "span_us"], f"must not exceed decoherence.t_max_us = {cfg['decoherence']['t_max_us']} "
             "(the noise ensemble is exact up to that time)")
    for i, case in enumerate(cfg["protocol"]["cases"]):
        params = case.rsplit("_", 1)[1] if "_wahwah_" in case else None
        if params and params not in rb["wahwah_parameters"]:
            fail(["protocol", "cases", i], f"{case} needs '{params}' in rb.wahwah_parameters "
                 f"{rb['wahwah_parameters']}; allowed: a case whose pulses the RB stage calibrates")
    check_protocol_models(cfg, fail)


# The pulses the posterior-mean gate set calibrates (experiments.predictive.PULSES): DRAG, Table S3's Wah-Wah.
CALIBRATED_PROTOCOL_CASES = ("qb_alternating_drag", "qb_alternating_wahwah_paper", "qb_standard", "qa_standard")


def check_protocol_models(cfg: dict, fail) -> None:
    """The full protocol study's device models: the run's own, and the posterior mean only beside the supplement's."""
    models = cfg["protocol"]["full"]["models"]
    key = ["protocol", "full", "models"]
    if cfg["model"] not in models:
        fail(key, f"{models} lacks the run's own model '{cfg['model']}' (key model); allowed: lists containing it")
    if cfg["model"] == "supplement" and "calibrated" in models:
        if not cfg["inference"]["enabled"]:
            fail(key, "'calibrated' needs the inference stage (inference.enabled: true); allowed: [supplement]")
        if cfg["rb"]["drag_parameters"] != "calibrated":
            fail(key, "'calibrated' recalibrates DRAG pulses (A and beta), so it needs rb.drag_parameters: "
                 "calibrated; allowed: [supplement]")
        for i, case in enumerate(cfg["protocol"]["cases"]):
            if case not in CALIBRATED_PROTOCOL_CASES:
                fail(["protocol", "cases", i], f"{case} has no posterior-mean gate set (protocol.full.models lists "
                     f"calibrated); allowed: {list(CALIBRATED_PROTOCOL_CASES)}")


def check_qpt(cfg: dict, fail) -> None:
    """Tomography runs on RB's gate times and pulse sets, within the noise ensemble's time and Q_a's sequences."""
    qpt, rb = cfg["qpt"], cfg["rb"]
    for i, tg in enumerate(qpt["gate_times_ns"]):
        if float(tg) not in [float(t) for t in rb["gate_times_ns"]]:
            fail(["qpt", "gate_times_ns", i], f"{tg} is not one of rb.gate_times_ns {rb['gate_times_ns']} "
                 "(tomography plays the RB stage's Q_a pulses)")
    for i, p in enumerate(qpt["wahwah_parameters"]):
        if p not in rb["wahwah_parameters"]:
            fail(["qpt", "wahwah_parameters", i], f"{p} is not one of rb.wahwah_parameters {rb['wahwah_parameters']}")
    longest = 3 * max(float(t) for t in qpt["gate_times_ns"])  # the preparation and two pre-rotation pulses
    for i, t in enumerate(qpt["t_idle_us"]):
        if 1e3 * t + longest > 1e3 * cfg["decoherence"]["t_max_us"]:
            fail(["qpt", "t_idle_us", i], f"{t} us: with its pulses the sequence outlasts decoherence.t_max_us = "
                 f"{cfg['decoherence']['t_max_us']} us, beyond which the noise ensemble is not exact; allowed: "
                 f"<= {cfg['decoherence']['t_max_us'] - longest * 1e-3:.3f} us")
    if qpt["heatmap_t_idle_us"] not in qpt["t_idle_us"]:
        fail(["qpt", "heatmap_t_idle_us"], f"must be one of qpt.t_idle_us {qpt['t_idle_us']}")
    budget = qpt["budget"]
    for i, tg in enumerate(budget["gate_times_ns"]):
        if float(tg) not in [float(t) for t in qpt["gate_times_ns"]]:
            fail(["qpt", "budget", "gate_times_ns", i], f"{tg} is not one of qpt.gate_times_ns {qpt['gate_times_ns']}")
    for i, t in enumerate(budget["t_idle_us"]):
        if 1e3 * t + max(float(g) for g in budget["gate_times_ns"]) > 1e3 * cfg["decoherence"]["t_max_us"]:
            fail(["qpt", "budget", "t_idle_us", i], f"{t} us outlasts decoherence.t_max_us = "
                 f"{cfg['decoherence']['t_max_us']} us with the preparation slot")
    if "full" not in budget["variants"]:
        fail(["qpt", "budget", "variants"], "must contain full (the model every other variant is compared with)")
    dist = qpt["distribution"]
    if float(dist["tg_ns"]) not in [float(t) for t in qpt["gate_times_ns"]]:
        fail(["qpt", "distribution", "tg_ns"], f"{dist['tg_ns']} is not one of qpt.gate_times_ns {qpt['gate_times_ns']}")
    for i, t in enumerate(dist["t_idle_us"] or []):
        if 1e3 * t + 3 * float(dist["tg_ns"]) > 1e3 * cfg["decoherence"]["t_max_us"]:
            fail(["qpt", "distribution", "t_idle_us", i], f"{t} us: with its pulses the sequence outlasts "
                 f"decoherence.t_max_us = {cfg['decoherence']['t_max_us']} us")


def check_chip(cfg: dict, fail) -> dict:
    """The chip stage's device file is a valid device with the stage's bias point and pair; returns its mapping."""
    chip = cfg["chip"]
    try:
        device = load_device_file(chip["device"])
    except ConfigError as exc:
        fail(["chip", "device"], f"{chip['device']} is not a valid device file: {exc}")
    known = sorted(int(k) for k in device["bias_points"])
    if chip["bias_point"] not in known:
        fail(["chip", "bias_point"], f"bias point {chip['bias_point']} is not in {chip['device']}; allowed: {known}")
    names = list(device["transmons"])
    for i, k in enumerate(chip["simultaneous"]["pair"]):
        if k not in names:
            fail(["chip", "simultaneous", "pair", i], f"no transmon {k!r} in {chip['device']}; allowed: {names}")
    sim = chip["simultaneous"]
    if sorted(sim["pair"]) != ["qa", "qb"]:
        fail(["chip", "simultaneous", "pair"], f"{sim['pair']}: the open-system engine's RB runs the pair qa, qb; "
             "allowed: [qa, qb] or [qb, qa]")
    if sim["phase_points"] % 2 == 0:
        fail(["chip", "simultaneous", "phase_points"], f"{sim['phase_points']} is even; allowed: an odd number")
    if sim["alternating_tb_ns"] is not None and sim["alternating_tb_ns"] < chip["tg_ns"] + 4.0:
        fail(["chip", "simultaneous", "alternating_tb_ns"], f"{sim['alternating_tb_ns']} ns leaves no room for the "
             f"other pulse; allowed: >= t_g + 4 = {chip['tg_ns'] + 4.0:g} ns")
    if "wahwah" in sim["families"]:
        rows = {table_key(r) for r in cfg["pulses"]["table"]}
        if not all((chip["bias_point"], float(chip["tg_ns"]), sim["pair"][0], "wahwah", th) in rows
                   for th in ("pi", "pi/2")):
            fail(["chip", "simultaneous", "families"], f"wahwah needs Table S3 rows (pulses.table) of "
                 f"{sim['pair'][0]} at bias point {chip['bias_point']} and t_g = {chip['tg_ns']:g} ns; allowed "
                 "without them: [drag]")
    check_chip_design(chip, fail)
    return device


def check_chip_design(chip: dict, fail) -> None:
    """Cross-checks of chip.design the schema cannot make: a grid with A_m = 0 inside, f_m range not empty."""
    grid = chip["design"]["grid"]
    empty = grid["Am_max"] < 0 or grid["Am_max"] <= grid["Am_min"]
    for key, bad in (("Am_min", grid["Am_min"] > 0), ("Am_max", empty)):
        if bad:
            fail(["chip", "design", "grid", key], f"the A_m range [{grid['Am_min']}, {grid['Am_max']}] must contain "
                 "0 (DRAG) and be non-empty")
    if grid["fm_max_MHz"] <= grid["fm_min_MHz"]:
        fail(["chip", "design", "grid", "fm_max_MHz"], f"must exceed fm_min_MHz = {grid['fm_min_MHz']}")
