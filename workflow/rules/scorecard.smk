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


SCORECARD_PARTS.insert(0, "results/tables/scorecard/foundation.csv")  # foundation rows first


rule scorecard:
    input:
        lambda wc: SCORECARD_PARTS,  # evaluated after every stage has added its part
    output:
        "results/tables/scorecard.csv",
    log:
        "results/logs/scorecard/scorecard.log",
    script:
        "../scripts/concat_tables.py"


localrules:
    scorecard,


ALL_TARGETS.append("results/tables/scorecard.csv")
