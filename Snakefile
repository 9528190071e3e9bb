# hpu: reproduction of Leonov, Kuznetsov, Solovyeva, "A dynamical model of
# Sayano-Shushenskaya hydropower plant: stability, oscillations, and accident".
#
# This file only includes the stages and names the targets; the science lives
# in the hpu package, the settings in config.yaml. `snakemake -n` shows the plan.
#
# config.yaml (then each --configfile, then --config) is read by workflow/rules/common.smk with hpu's
# strict reader, whose errors name the file and line; not by a `configfile:` directive, whose second,
# YAML 1.1 reading of the file cost a fifth of a second of every `snakemake -n`.


report: "workflow/report/workflow.rst"  # Snakemake's HTML report: snakemake --report results/report/hpu-report.html


wildcard_constraints:  # every wildcard of the workflow: chunk and point indices
    chunk=r"\d+",
    i=r"\d+",


include: "workflow/rules/common.smk"
include: "workflow/rules/parameters.smk"
include: "workflow/rules/balance.smk"
include: "workflow/rules/stability.smk"
include: "workflow/rules/transients.smk"
include: "workflow/rules/cycles.smk"
include: "workflow/rules/consistent.smk"
include: "workflow/rules/attribution.smk"
include: "workflow/rules/mechanism.smk"
include: "workflow/rules/codim2.smk"
include: "workflow/rules/start_vector.smk"
include: "workflow/rules/uncertainty.smk"
include: "workflow/rules/schematics.smk"
include: "workflow/rules/audit.smk"
include: "workflow/rules/accident.smk"
include: "workflow/rules/auto07p.smk"
include: "workflow/rules/andes.smk"
include: "workflow/rules/map2d.smk"
include: "workflow/rules/deadband.smk"
include: "workflow/rules/elastic.smk"
include: "workflow/rules/harmonic.smk"
include: "workflow/rules/limit_forms.smk"
include: "workflow/rules/convergence.smk"
include: "workflow/rules/report.smk"


rule all:  # the report: the whole study (the 2-D map is the README's scale-out example, not in it)
    default_target: True
    input:
        REPORT_PDF,


rule crosschecks:  # target: AUTO-07p (cycle branch and codim-2 curves) and ANDES (also in `all`)
    input:
        rules.auto07p.input,
        rules.codim2_auto07p.output,
        rules.andes.input,
        rules.elastic_auto07p.output,


# every rule that runs a script depends on the hpu code it imports; keep this last
add_code_fingerprints(workflow.rules)
