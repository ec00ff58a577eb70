# Reproduction scorecard: every number the paper quotes beside its simulated value.


rule scorecard_foundation:
    input:
        devices=expand("results/device/bias{bias}.json", bias=BIAS_POINTS),
        gates="results/tables/gates.csv",
        strobe=expand("results/strobe/{theta}.csv", theta=["pi", "pi2"]),
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/foundation.csv",
    log:
        "results/logs/scorecard/foundation.log",
    script:
        "../scripts/scorecard_foundation.py"


# the calibrated model's column: from the inference stage's predictions (default model, stage enabled)
SCORECARD_PREDICTIONS = (["results/tables/predictions.csv"] if RUN["inference"]["enabled"] and RUN["model"] == "supplement"
                         else [])
SCORECARD_PARTS.insert(0, "results/tables/scorecard/foundation.csv")  # foundation rows first


rule scorecard:
    input:
        parts=lambda wc: SCORECARD_PARTS,  # evaluated after every stage has added its part
        predictions=SCORECARD_PREDICTIONS,
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard.csv",
    params:
        tg_ns=float(RUN["inference"]["predictive"]["tg_ns"]),
    log:
        "results/logs/scorecard/scorecard.log",
    script:
        "../scripts/scorecard.py"


localrules:
    scorecard,
    scorecard_foundation,


ALL_TARGETS.append("results/tables/scorecard.csv")
