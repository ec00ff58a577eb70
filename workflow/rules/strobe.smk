# Stroboscopic level populations during four Q_a pulses (Figs. 2 and S2).


rule stroboscopic:
    input:
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        code=src("device", "model", "pulses", "propagate", "gateset", "strobe"),
    output:
        "results/strobe/{theta}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        strobe=RUN["stroboscopic"],
        numerics=RUN["numerics"],
        theta=lambda wc: THETA_FILES[wc.theta],
    log:
        "results/logs/stroboscopic/{theta}.log",
    script:
        "../scripts/stroboscopic.py"
