# Candidate missing physics judged held out (issue 20 §2): the supplement's model, the calibrated model and one
# variant per device extension (config `inference.model_comparison`, docs/modelling/model_comparison.md), each
# fitted on the inference stage's training data, then its held-out RB/QPT at the LOO stage's reduced counts.
# Target `adequacy` (rule defined at the end of the Snakefile); in `rule all` only with model_comparison.enabled.

from wahwah.analysis.model_comparison import CALIBRATED, SUPPLEMENT, check_config as check_mc_config

MC = RUN["inference"]["model_comparison"]
if RUN["inference"]["enabled"]:
    try:
        check_mc_config(RUN, configfiles_by_precedence())
    except ConfigError as exc:
        raise WorkflowError(f"invalid configuration: {exc}") from None
MC_MODELS = [SUPPLEMENT, CALIBRATED] + [v["name"] for v in MC["variants"]]
# RB on the coupled pair (pair engine): the variants with the bus exchange J, and the calibrated model (J = 0)
PAIR_RB_MODELS = [CALIBRATED] + [v["name"] for v in MC["variants"] if v["switch"] == "bus"]


def _mc_predict_cfg(wildcards):
    """The LOO stage's predictive settings; the supplement's model has no posterior: its mean only."""
    cfg = {"inference": RUN["inference"], **{k: RUN[k] for k in ("pulses", "numerics", "calibration", "rb", "qpt")}}
    if wildcards.model != SUPPLEMENT:
        return cfg
    loo = {**RUN["inference"]["loo"], "predictive": {**RUN["inference"]["loo"]["predictive"], "draws": 0}}
    return {**cfg, "inference": {**RUN["inference"], "loo": loo}}


rule model_comparison_fit:
    input:
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        posterior="results/inference/posterior.json",
        code=src("analysis/model_comparison", "experiments/bus", "physics/extensions"),
    output:
        "results/inference/model_comparison/{model}_fit.json",
    wildcard_constraints:
        model="|".join(MC_MODELS),
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=LOO_CFG,
    log:
        "results/logs/inference/model_comparison/fit_{model}.log",
    benchmark:
        "results/benchmarks/model_comparison_fit_{model}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    script:
        "../scripts/model_comparison_fit.py"


rule model_comparison_predict:
    input:
        fit="results/inference/model_comparison/{model}_fit.json",
        correlation=NOISE_FIT,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("experiments/predictive", "analysis/predictions", "analysis/inference_loo"),
    output:
        "results/inference/model_comparison/{model}_predictive.csv",
    wildcard_constraints:
        model="|".join(MC_MODELS),
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=_mc_predict_cfg,
        settings=DEC,
    log:
        "results/logs/inference/model_comparison/predict_{model}.log",
    benchmark:
        "results/benchmarks/model_comparison_predict_{model}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/inference_loo_predict.py"


rule model_comparison_pair_rb:
    input:
        fit="results/inference/model_comparison/{model}_fit.json",
        correlation=NOISE_FIT,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("experiments/pair_rb", "analysis/pair_rb"),
    output:
        "results/inference/model_comparison/{model}_pair_rb.csv",
    wildcard_constraints:
        model="|".join(PAIR_RB_MODELS),
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg={"inference": RUN["inference"], **{k: RUN[k] for k in ("pulses", "numerics", "calibration", "rb", "qpt")}},
        settings=DEC,
    log:
        "results/logs/inference/model_comparison/pair_rb_{model}.log",
    benchmark:
        "results/benchmarks/model_comparison_pair_rb_{model}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/model_comparison_pair_rb.py"


rule model_comparison_table:
    input:
        fits=expand("results/inference/model_comparison/{model}_fit.json", model=MC_MODELS),
        predictive=expand("results/inference/model_comparison/{model}_predictive.csv", model=MC_MODELS),
        pair_rb=expand("results/inference/model_comparison/{model}_pair_rb.csv", model=PAIR_RB_MODELS),
        code=src("analysis/model_comparison", "analysis/pair_rb"),
    output:
        "results/tables/model_comparison.csv",
    params:
        settings=MC,
    log:
        "results/logs/inference/model_comparison/table.log",
    script:
        "../scripts/model_comparison_table.py"


rule fig_model_comparison:
    input:
        table="results/tables/model_comparison.csv",
        code=src("figures/model_comparison"),
    output:
        pdf="results/figures/model_comparison.pdf",
        png="results/figures/model_comparison.png",
        csv="results/figures/model_comparison.csv",
    log:
        "results/logs/figures/model_comparison.log",
    script:
        "../scripts/fig_model_comparison.py"


localrules:
    model_comparison_table,
    fig_model_comparison,


MODEL_COMPARISON = ["results/tables/model_comparison.csv"] + expand("results/figures/model_comparison.{ext}",
                                                                    ext=["pdf", "png", "csv"])
ADEQUACY.extend(MODEL_COMPARISON)
if MC["enabled"] and RUN["inference"]["enabled"]:
    ALL_TARGETS.extend(MODEL_COMPARISON)
