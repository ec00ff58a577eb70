# wahwah: reproduce Vesterinen et al. (2014) by simulation. See README.md.
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/gates.smk"
include: "workflow/rules/strobe.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/decoherence.smk"
include: "workflow/rules/leakage.smk"
include: "workflow/rules/rb.smk"
include: "workflow/rules/protocol.smk"
include: "workflow/rules/readout.smk"
include: "workflow/rules/qpt.smk"
include: "workflow/rules/anatomy.smk"
include: "workflow/rules/qpt_distribution.smk"
# The inference stage fits the supplement's model; with `model: calibrated` every stage runs on its
# output instead, so its rules are left out (nothing may rebuild the device the other stages read).
if RUN["model"] == "supplement":

    include: "workflow/rules/inference.smk"
    include: "workflow/rules/inference_loo.smk"
    include: "workflow/rules/model_comparison.smk"
    include: "workflow/rules/line_sensitivity.smk"
    include: "workflow/rules/beyond_rwa.smk"


include: "workflow/rules/speed_map.smk"
include: "workflow/rules/scorecard.smk"
include: "workflow/rules/beyond.smk"
include: "workflow/rules/chip.smk"


# every stage has added to PROTOCOL_FULL (the target `protocol`); the report reads ALL_TARGETS
if PROTO["full"]["enabled"]:
    ALL_TARGETS.extend(PROTOCOL_FULL)


include: "workflow/rules/report.smk"


# The issue-19 study of the RB and QPT numbers as the experiment measured them (§2-§4).
rule protocol:
    input:
        PROTOCOL_FULL,


localrules:
    protocol,


# Issue 20: which data pin the model (§1, inference_loo.smk) and candidate missing physics (§2,
# model_comparison.smk); both stages have added to ADEQUACY.
if RUN["model"] == "supplement":

    rule adequacy:
        input:
            ADEQUACY,

    localrules:
        adequacy,


rule all:
    input:
        ALL_TARGETS,
    default_target: True
