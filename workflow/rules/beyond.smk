# Beyond the paper: robustness and AWG realism. Every family's operating point (DRAG from the
# gates table, optimised Wah-Wah from wahwah_optima.csv; the registry is
# wahwah.experiments.robustness.FAMILIES) at each gate time: max_phi P2b and gate error against a
# delta error, an amplitude error and Q_b frequency noise, the delta-error width, and the cost of the
# AWG (clock, low-pass, DAC bits). Not part of `rule all` unless beyond.enabled (config/README.md,
# "Robustness and AWG realism"):  snakemake --cores 2 beyond
from wahwah.control.speed_map import probe_settings
from wahwah.experiments.robustness import FAMILIES

BEYOND = RUN["beyond"]
# The file of each table a family of the registry reads (input of that name; a new family adds its own).
BEYOND_FAMILY_TABLES = {"gates": f"results/gates/bias{BEYOND['bias_point']}.csv",
                        "optima": "results/tables/wahwah_optima.csv"}
BEYOND_TARGETS = [
    "results/tables/robustness.csv",
    *expand("results/figures/robustness.{ext}", ext=["pdf", "png", "csv"]),
]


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
    beyond,


if BEYOND["enabled"]:
    ALL_TARGETS.extend(BEYOND_TARGETS)
