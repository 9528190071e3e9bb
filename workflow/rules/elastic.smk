# Beyond the paper: an elastic water column (model.reading.water_column = elastic, n lumped
# pi-sections) against the rigid one, for both variants: the instability windows and modes against n
# and over T_e -> 0, the column's frequency response against -Z_w tanh(s T_e) (hpu.analysis.elastic).
# One job in `all`, and AUTO-07p's Hopf points of the elastic model (without AUTO-07p or gfortran, a
# status naming what is missing).

ELASTIC = f"{RESULTS}/elastic"
ELASTIC_TABLES = ["convergence_n", "convergence_T_e", "modes", "transfer", "summary"]


rule elastic:  # the study's tables, then its figures, table and macros from those tables (one job)
    output:
        **{name: f"{ELASTIC}/{name}.csv" for name in ELASTIC_TABLES},
        fig_windows=figure("elastic_windows"),
        fig_convergence=figure("elastic_convergence"),
        fig_transfer=figure("elastic_transfer"),
        table=f"{TEX}/elastic_modes.tex",
        macros=f"{TEX}/macros_elastic.tex",
    log:
        f"{RESULTS}/logs/elastic.log",
    benchmark:
        f"{RESULTS}/benchmarks/elastic.tsv"
    params:
        config=view("analysis.elastic", "analysis.stability.residual_tol", "model"),
        parameters=VARIANT_DIGESTS,  # both variants' Parameters (the wave speed among them)
    script:
        "../scripts/elastic.py"


rule elastic_auto07p:  # AUTO-07p's Hopf points of the elastic model, both variants
    input:
        summary=f"{ELASTIC}/summary.csv",
        convergence=f"{ELASTIC}/convergence_T_e.csv",
    output:
        hopf=f"{ELASTIC}/auto07p_hopf.csv",
        macros=f"{TEX}/macros_elastic_auto07p.tex",
        work=directory(f"{ELASTIC}/auto07p_work"),
    log:
        f"{RESULTS}/logs/elastic_auto07p.log",
    params:
        config=view("analysis.elastic.auto07p", "analysis.auto07p", "model"),
        parameters=VARIANT_DIGESTS,
        tool=tool_status("auto07p"),  # "available", or what is missing: installing it re-runs the rule
    script:
        "../scripts/elastic_auto07p.py"


REPORT_INPUTS.extend(rules.elastic.output[len(ELASTIC_TABLES) :])
REPORT_INPUTS.append(rules.elastic_auto07p.output.macros)
