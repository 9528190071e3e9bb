# The scenario A -> B -> C from readings of the paper's start vector and of mu_0
# between the phases (~15 s), and the basin map of phase A over the start's (theta_D, s) plane
# (~2 min on one core; target start_vector_basin). Both in the report.

SV = f"{RESULTS}/start_vector"


rule start_vector_outcomes:  # the scenario from each reading, its macros and audit table
    input:
        manifest=config["analysis"]["audit"]["manifest"],
    output:
        outcomes=f"{SV}/outcomes.csv",
        macros=f"{TEX}/macros_start_vector.tex",
        table=f"{TEX}/start_vector_audit.tex",
    log:
        f"{RESULTS}/logs/start_vector.log",
    params:
        config=view(
            "analysis.start_vector",
            "analysis.transients",
            "analysis.solver",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=PARAMETERS,
    script:
        "../scripts/start_vector.py"


rule start_vector_basin_run:  # the basin map, its figure and macros
    input:
        outcomes=f"{SV}/outcomes.csv",
    output:
        basin=f"{SV}/basin.csv",
        macros=f"{TEX}/macros_start_vector_basin.tex",
        figure=figure("start_vector_basin"),
    log:
        f"{RESULTS}/logs/start_vector_basin.log",
    threads: 2
    params:
        config=view(
            "analysis.start_vector.basin",
            "analysis.transients",
            "analysis.solver",
            "analysis.stability.residual_tol",
            "model",
        ),
        parameters=PARAMETERS,
    script:
        "../scripts/start_vector_basin.py"


rule start_vector_tex:  # target: the section's macros and audit table
    input:
        rules.start_vector_outcomes.output.macros,
        rules.start_vector_outcomes.output.table,


rule start_vector:  # target: the section without the basin map
    input:
        rules.start_vector_outcomes.output,


rule start_vector_basin:  # target: the basin map
    input:
        rules.start_vector_basin_run.output,


REPORT_INPUTS.extend([rules.start_vector_outcomes.output.macros, rules.start_vector_outcomes.output.table])
REPORT_INPUTS.extend([rules.start_vector_basin_run.output.macros, f"{FIG}/start_vector_basin.pdf"])
