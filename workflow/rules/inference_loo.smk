# Which training data pin what (issue 20 §1): leave one group out, model discrepancy, the posterior's shape.
# Settings: config `inference.loo` (docs/modelling/inference_loo.md). Target `adequacy`; in `rule all` only
# with inference.loo.enabled (the smoke config). Fits read training inputs only; RB/QPT are predicted.

from wahwah.analysis.inference_loo import check_config as check_loo_config

LOO = RUN["inference"]["loo"]
if RUN["inference"]["enabled"]:
    try:
        check_loo_config(RUN, configfiles_by_precedence())
    except ConfigError as exc:
        raise WorkflowError(f"invalid configuration: {exc}") from None
LOO_VARIANTS = ["all"] + [f"drop_{g}" for g in LOO["groups"]] + (["discrepancy"] if LOO["discrepancy"]["enabled"] else [])
LOO_CFG = {"inference": RUN["inference"], **{k: RUN[k] for k in ("pulses", "numerics", "landscape", "readout")},
           "stroboscopic": RUN["inference_stroboscopic"]}


rule inference_loo_fit:
    input:
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        posterior="results/inference/posterior.json",
        code=src("analysis/inference_loo"),
    output:
        "results/inference/loo/{variant}_fit.json",
    wildcard_constraints:
        variant="|".join(LOO_VARIANTS),
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=LOO_CFG,
    log:
        "results/logs/inference/loo/fit_{variant}.log",
    benchmark:
        "results/benchmarks/inference_loo_fit_{variant}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/inference_loo_fit.py"


rule inference_loo_predict:
    input:
        fit="results/inference/loo/{variant}_fit.json",
        correlation=NOISE_FIT,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("experiments/predictive", "analysis/predictions", "analysis/inference_loo"),
    output:
        "results/inference/loo/{variant}_predictive.csv",
    wildcard_constraints:
        variant="|".join(LOO_VARIANTS),
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg={"inference": RUN["inference"], **{k: RUN[k] for k in ("pulses", "numerics", "calibration", "rb", "qpt")}},
        settings=DEC,
    log:
        "results/logs/inference/loo/predict_{variant}.log",
    benchmark:
        "results/benchmarks/inference_loo_predict_{variant}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/inference_loo_predict.py"


rule inference_loo_profile:
    input:
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        posterior="results/inference/posterior.json",
        code=src("analysis/inference_loo"),
    output:
        "results/inference/loo/profile.csv",
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=LOO_CFG,
    log:
        "results/logs/inference/loo/profile.log",
    benchmark:
        "results/benchmarks/inference_loo_profile.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/inference_loo_profile.py"


rule inference_loo_table:
    input:
        fits=expand("results/inference/loo/{variant}_fit.json", variant=LOO_VARIANTS),
        predictive=expand("results/inference/loo/{variant}_predictive.csv", variant=LOO_VARIANTS),
        code=src("analysis/inference_loo"),
    output:
        "results/tables/inference_loo.csv",
    params:
        loo=LOO,
    log:
        "results/logs/inference/loo/table.log",
    script:
        "../scripts/inference_loo_table.py"


rule fig_inference_loo:
    input:
        table="results/tables/inference_loo.csv",
        profile="results/inference/loo/profile.csv",
        posterior="results/inference/posterior.json",
        code=src("figures/inference_loo"),
    output:
        pdf="results/figures/inference_loo.pdf",
        png="results/figures/inference_loo.png",
        csv="results/figures/inference_loo.csv",
    log:
        "results/logs/figures/inference_loo.log",
    script:
        "../scripts/fig_inference_loo.py"


localrules:
    inference_loo_table,
    fig_inference_loo,


# Issue 20's target: §1 here; §2 (model_comparison.smk) extends the list; the rule `adequacy` is defined at
# the end of the Snakefile.
ADEQUACY = ["results/tables/inference_loo.csv", "results/inference/loo/profile.csv"] + expand(
    "results/figures/inference_loo.{ext}", ext=["pdf", "png", "csv"])


if LOO["enabled"] and RUN["inference"]["enabled"]:
    ALL_TARGETS.extend(ADEQUACY)
