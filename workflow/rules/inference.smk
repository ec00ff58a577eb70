# Inference (issue 13): the uncertain couplings fitted to Figs. 2, S2, S3, Table S3 and the phases;
# RB and QPT predicted, held out. Settings: config `inference` (docs/modelling/inference.md).
# It always runs on the supplement's model (SUPPLEMENT_DEVICE), whatever `model` says.

# inference.loo and inference.model_comparison are issue 20's studies (inference_loo.smk, model_comparison.smk),
# not settings of these rules: left out of their params (changing a variant does not refit the default model)
INF = {k: v for k, v in RUN["inference"].items() if k not in ("loo", "model_comparison")}
INF_CODE = ("analysis/inference",)
# the trains as the measurement files played them (inference_stroboscopic; Fig. 2's own phase step may differ)
INF_CFG = {"inference": INF, **{k: RUN[k] for k in ("pulses", "numerics", "landscape", "readout")},
           "stroboscopic": RUN["inference_stroboscopic"]}
INF_CHUNKS = [str(c) for c in range(INF["predictive"]["chunks"])]


rule inference_fit:
    input:
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        code=src(*INF_CODE, "analysis/calibrate"),
    output:
        posterior="results/inference/posterior.json",
        table="results/tables/inference.csv",
        samples="results/inference/samples.csv",
        device=CALIBRATED_DEVICE,
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=INF_CFG,
    threads: 2
    log:
        "results/logs/inference/fit.log",
    benchmark:
        "results/benchmarks/inference_fit.tsv"
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/inference_fit.py"


rule inference_profile:
    input:
        posterior="results/inference/posterior.json",
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        code=src(*INF_CODE, "analysis/calibrate"),
    output:
        "results/inference/profile.csv",
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg=INF_CFG,
    log:
        "results/logs/inference/profile.log",
    benchmark:
        "results/benchmarks/inference_profile.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/inference_profile.py"


rule inference_predict:
    input:
        posterior="results/inference/posterior.json",
        correlation=NOISE_FIT,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("experiments/predictive", "analysis/predictions"),
    output:
        "results/inference/predictive_{chunk}.csv",
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg={"inference": INF, **{k: RUN[k] for k in ("pulses", "numerics", "calibration", "rb", "qpt")}},
        settings=DEC,
        chunks=len(INF_CHUNKS),
    log:
        "results/logs/inference/predict_{chunk}.log",
    benchmark:
        "results/benchmarks/inference_predict_{chunk}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/inference_predict.py"


rule inference_predictions:
    input:
        predictive=expand("results/inference/predictive_{chunk}.csv", chunk=INF_CHUNKS),
        posterior="results/inference/posterior.json",
        rb_eps="results/tables/rb_eps.csv",
        qpt="results/tables/qpt.csv",
        code=src("analysis/predictions"),
    output:
        predictions="results/tables/predictions.csv",
        sensitivity="results/inference/sensitivity.csv",
    params:
        inference=INF,
        rb=RB,
    log:
        "results/logs/inference/predictions.log",
    script:
        "../scripts/inference_predictions.py"


rule fig_inference:
    input:
        table="results/tables/inference.csv",
        posterior="results/inference/posterior.json",
        profile="results/inference/profile.csv",
        samples="results/inference/samples.csv",
        predictions="results/tables/predictions.csv",
        sensitivity="results/inference/sensitivity.csv",
        code=src("figures/inference"),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="inference|predictions|sensitivity",
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_inference.py"


localrules:
    inference_predictions,
    fig_inference,


if INF["enabled"] and RUN["model"] == "supplement":
    ALL_TARGETS.extend(["results/tables/inference.csv", "results/tables/predictions.csv"])
    ALL_TARGETS.extend(expand("results/figures/{fig}.{ext}", fig=["inference", "predictions", "sensitivity"],
                              ext=["pdf", "png", "csv"]))
