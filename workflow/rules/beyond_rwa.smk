# The RB pulses beyond the rotating-wave approximation (issue 20 §2, docs/modelling/model_comparison.md): each
# pulse with the line's real field (counter-rotating terms on every transition, ps steps) against its RWA
# propagator, on both transmons; part of target `adequacy` (rule at the end of the Snakefile). Settings `beyond_rwa`.
from wahwah.experiments.beyond_rwa import check_config as check_rwa_config, resolved_settings as rwa_settings

try:
    check_rwa_config(RUN, configfiles_by_precedence())
except ConfigError as exc:
    raise WorkflowError(f"invalid configuration: {exc}") from None
BEYOND_RWA = rwa_settings(RUN)


rule beyond_rwa:
    input:
        gates=f"results/gates/bias{BEYOND_RWA['bias_point']}.csv",
        device=RUN["device"],
        code=src("experiments/beyond_rwa"),
    output:
        table="results/tables/beyond_rwa.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        settings=BEYOND_RWA,
    log:
        "results/logs/beyond_rwa.log",
    benchmark:
        "results/benchmarks/beyond_rwa.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/beyond_rwa.py"


rule fig_beyond_rwa:
    input:
        table="results/tables/beyond_rwa.csv",
        code=src("figures/beyond_rwa"),
    output:
        pdf="results/figures/beyond_rwa.pdf",
        png="results/figures/beyond_rwa.png",
        csv="results/figures/beyond_rwa.csv",
    log:
        "results/logs/figures/beyond_rwa.log",
    script:
        "../scripts/fig_beyond_rwa.py"


localrules:
    fig_beyond_rwa,


BEYOND_RWA_TARGETS = ["results/tables/beyond_rwa.csv"] + expand("results/figures/beyond_rwa.{ext}",
                                                                 ext=["pdf", "png", "csv"])
ADEQUACY.extend(BEYOND_RWA_TARGETS)
if BEYOND_RWA["enabled"]:
    ALL_TARGETS.extend(BEYOND_RWA_TARGETS)
