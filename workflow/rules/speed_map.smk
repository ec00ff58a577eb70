# Beyond the paper: the speed-limit map. Shortest t_g at which DRAG and optimised Wah-Wah Q_a
# pulses meet max_phi P2b <= speed_map.max_P2b and gate error <= speed_map.max_gate_error,
# against delta = f12_b - f01_a (Q_b's f01 swept). One job per chunk of delta values, then a
# concatenation and the figure. Not part of `rule all` unless speed_map.enabled (it costs
# minutes; docs/modelling/speed_limit_map.md):  snakemake --cores 2 speed_limit_map
from wahwah.config.configtools import file_setting
from wahwah.control.speed_settings import (bias_point_deltas, check_settings, chunk, delta_grid, probe_settings,
                                           pulse_settings)

SPEED_MAP = RUN["speed_map"]
SPEED_MAP_BIAS_DELTAS = bias_point_deltas(DEVICE_RAW)
try:
    check_settings(SPEED_MAP, DEVICE_RAW,
                   lambda parts: file_setting(parts, configfiles_by_precedence(), "config/config.yaml"))
except ConfigError as exc:
    raise WorkflowError(f"invalid configuration: {exc}") from None
SPEED_MAP_DELTAS = delta_grid(SPEED_MAP, SPEED_MAP_BIAS_DELTAS.values() if SPEED_MAP["bias_point_deltas"] else ())
SPEED_MAP_CHUNKS = [f"{k + 1}of{SPEED_MAP['chunks']}" for k in range(SPEED_MAP["chunks"])]
SPEED_MAP_SETTINGS = {k: v for k, v in SPEED_MAP.items() if k not in ("enabled", "chunks", "operating_tg_ns")}
SPEED_MAP_TARGETS = [
    "results/tables/speed_limit_map.csv",
    *expand("results/figures/speed_limit_map.{ext}", ext=["pdf", "png", "csv"]),
]


def speed_map_deltas(wc):
    k, n = (int(x) for x in wc.chunk.split("of"))
    return [float(d) for d in chunk(SPEED_MAP_DELTAS, k - 1, n)]


rule speed_map_chunk:
    input:
        device=RUN["device"],
        code=src("control/speed_map"),
    output:
        "results/speed_map/chunk{chunk}.csv",
    wildcard_constraints:
        chunk=r"\d+of\d+",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        deltas_MHz=speed_map_deltas,
        settings=SPEED_MAP_SETTINGS,
        pulses=pulse_settings(RUN["pulses"]),
        numerics=RUN["numerics"],
        probe=probe_settings(RUN["landscape"]),
    log:
        "results/logs/speed_map/chunk{chunk}.log",
    benchmark:
        "results/benchmarks/speed_map_chunk{chunk}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    script:
        "../scripts/speed_limit_map.py"


rule speed_map_table:
    input:
        chunks=expand("results/speed_map/chunk{chunk}.csv", chunk=SPEED_MAP_CHUNKS),
    output:
        # A wildcard (with one allowed value) keeps this table out of the report's generic list of
        # rule outputs, and so out of `rule all`, unless speed_map.enabled puts it in ALL_TARGETS.
        "results/tables/{speed_map_table}.csv",
    wildcard_constraints:
        speed_map_table="speed_limit_map",
    params:
        settings=SPEED_MAP_SETTINGS,
        bias_deltas=SPEED_MAP_BIAS_DELTAS,
    log:
        "results/logs/speed_map/{speed_map_table}.log",
    script:
        "../scripts/speed_limit_map.py"


rule fig_speed_limit_map:
    input:
        table="results/tables/speed_limit_map.csv",
        code=src("figures/speed_limit_map"),
    output:
        pdf="results/figures/speed_limit_map.pdf",
        png="results/figures/speed_limit_map.png",
        csv="results/figures/speed_limit_map.csv",
    params:
        bias_deltas=SPEED_MAP_BIAS_DELTAS,
        operating_tg_ns=SPEED_MAP["operating_tg_ns"],
        thresholds={k: SPEED_MAP[k] for k in ("max_P2b", "max_gate_error")},
    log:
        "results/logs/figures/speed_limit_map.log",
    script:
        "../scripts/fig_speed_limit_map.py"


rule speed_limit_map:
    input:
        SPEED_MAP_TARGETS,


localrules:
    speed_map_table,
    fig_speed_limit_map,
    speed_limit_map,


if SPEED_MAP["enabled"]:
    ALL_TARGETS.extend(SPEED_MAP_TARGETS)
