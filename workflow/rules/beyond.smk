# Beyond the paper: robustness and AWG realism, and the quantum speed limit. Every family's
# operating point (DRAG from the gates table, optimised Wah-Wah from wahwah_optima.csv, optimal
# control from results/waveforms/optimal_bias<b>.csv; the registry is
# wahwah.experiments.robustness.FAMILIES) at each gate time: max_phi P2b and gate error against a
# delta error, an amplitude error and Q_b frequency noise, the delta-error width, and the cost of the
# AWG (clock, low-pass, DAC bits). Not part of `rule all` unless beyond.enabled
# (docs/modelling/robustness.md). The bound: the shortest t_g of DRAG, Wah-Wah and optimal control
# at each threshold against delta, one job per chunk of delta values
# (docs/modelling/speed_limit_map.md, "The bound"):  snakemake --cores 2 beyond
from wahwah.control.speed_settings import (bound_settings, check_bound, chunk, delta_grid, probe_settings,
                                           pulse_settings)
from wahwah.experiments.robustness import FAMILIES

BEYOND = RUN["beyond"]
BOUND, BOUND_OPTIMAL = bound_settings(RUN)
BOUND_DELTAS = delta_grid(BOUND, SPEED_MAP_BIAS_DELTAS.values() if BOUND["bias_point_deltas"] else ())
try:
    check_bound(BOUND, RUN["pulses"]["sample_rate_GSps"], len(BOUND_DELTAS),
                lambda parts: file_setting(parts, configfiles_by_precedence(), "config/config.yaml"))
except ConfigError as exc:
    raise WorkflowError(f"invalid configuration: {exc}") from None
BOUND_CHUNKS = [f"{k + 1}of{BOUND['chunks']}" for k in range(BOUND["chunks"])]
OPTIMAL_WAVEFORMS = f"results/waveforms/optimal_bias{BEYOND['bias_point']}.csv"
# The file of each table a family of the registry reads (input of that name; a new family adds its own).
BEYOND_FAMILY_TABLES = {"gates": f"results/gates/bias{BEYOND['bias_point']}.csv",
                        "optima": "results/tables/wahwah_optima.csv", "optimal_waveforms": OPTIMAL_WAVEFORMS}
BEYOND_TARGETS = [
    "results/tables/robustness.csv",
    *expand("results/figures/robustness.{ext}", ext=["pdf", "png", "csv"]),
    "results/tables/speed_limits.csv",
    *expand("results/figures/quantum_speed_limit.{ext}", ext=["pdf", "png", "csv"]),
    "results/tables/optimal_pulses.csv",
    OPTIMAL_WAVEFORMS,
]


def bound_deltas(wc):
    k, n = (int(x) for x in wc.chunk.split("of"))
    return [float(d) for d in chunk(BOUND_DELTAS, k - 1, n)]


rule optimal_pulses:
    input:
        gates=BEYOND_FAMILY_TABLES["gates"],
        optima=BEYOND_FAMILY_TABLES["optima"],
        device=RUN["device"],
        code=src("experiments/robustness"),
    output:
        table="results/tables/optimal_pulses.csv",
        waveforms=OPTIMAL_WAVEFORMS,
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        bias_point=BEYOND["bias_point"],
        gate_times_ns=RUN["gate_times_ns"],
        thetas=BEYOND["thetas"],
        optimal=RUN["optimal"],
        pulses={k: v for k, v in RUN["pulses"].items() if k != "table"},
        numerics=RUN["numerics"],
        probe=probe_settings(RUN["landscape"]),
    log:
        "results/logs/beyond/optimal_pulses.log",
    benchmark:
        "results/benchmarks/optimal_pulses.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/optimal_pulses.py"


rule bound_chunk:
    input:
        device=RUN["device"],
        code=src("control/bound"),
    output:
        "results/bound/chunk{chunk}.csv",
    wildcard_constraints:
        chunk=r"\d+of\d+",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        deltas_MHz=bound_deltas,
        settings=BOUND,
        optimal=BOUND_OPTIMAL,
        rate_GSps=RUN["pulses"]["sample_rate_GSps"],
        pulses=pulse_settings(RUN["pulses"]),
        numerics=RUN["numerics"],
        probe=probe_settings(RUN["landscape"]),
    log:
        "results/logs/beyond/bound_chunk{chunk}.log",
    benchmark:
        "results/benchmarks/bound_chunk{chunk}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=20,
    script:
        "../scripts/bound.py"


rule bound_table:
    input:
        chunks=expand("results/bound/chunk{chunk}.csv", chunk=BOUND_CHUNKS),
    output:
        "results/tables/speed_limits.csv",
    params:
        settings=BOUND,
        optimal=BOUND_OPTIMAL,
    log:
        "results/logs/beyond/speed_limits.log",
    script:
        "../scripts/bound.py"


rule fig_quantum_speed_limit:
    input:
        table="results/tables/speed_limits.csv",
        code=src("figures/quantum_speed_limit"),
    output:
        pdf="results/figures/quantum_speed_limit.pdf",
        png="results/figures/quantum_speed_limit.png",
        csv="results/figures/quantum_speed_limit.csv",
    params:
        tg_max_ns=BOUND["tg_ns"]["max"],
    log:
        "results/logs/figures/quantum_speed_limit.log",
    script:
        "../scripts/fig_quantum_speed_limit.py"


rule robustness:
    input:
        **{t: BEYOND_FAMILY_TABLES[t] for t in sorted({FAMILIES[f].table for f in BEYOND["families"]})},
        device=RUN["device"],
        code=src("experiments/robustness"),
    output:
        table="results/tables/robustness.csv",
        scan="results/robustness/delta_scan.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        settings={k: v for k, v in BEYOND.items() if k != "enabled"},
        gate_times_ns=RUN["gate_times_ns"],
        pulses={k: v for k, v in RUN["pulses"].items() if k != "table"},
        numerics=RUN["numerics"],
        probe=probe_settings(RUN["landscape"]),
        decoherence={k: RUN["decoherence"][k] for k in ("t_max_us", "quadrature_tol")},
    log:
        "results/logs/beyond/robustness.log",
    benchmark:
        "results/benchmarks/robustness.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/robustness.py"


rule fig_robustness:
    input:
        table="results/tables/robustness.csv",
        scan="results/robustness/delta_scan.csv",
        code=src("figures/robustness"),
    output:
        pdf="results/figures/robustness.pdf",
        png="results/figures/robustness.png",
        csv="results/figures/robustness.csv",
    params:
        max_P2b=BEYOND["max_P2b"],
        delta_error_MHz=BEYOND["delta_error_MHz"],
    log:
        "results/logs/figures/robustness.log",
    benchmark:
        "results/benchmarks/fig_robustness.tsv"
    script:
        "../scripts/fig_robustness.py"


rule beyond:
    input:
        BEYOND_TARGETS,


localrules:
    fig_robustness,
    bound_table,
    fig_quantum_speed_limit,
    beyond,


if BEYOND["enabled"]:
    ALL_TARGETS.extend(BEYOND_TARGETS)
