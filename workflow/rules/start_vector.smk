# Issue 13 item 4 (first part): the scenario A -> B -> C from readings of the paper's start
# vector. Optional (~2 min per reading): snakemake --cores 1 start_vector
# The report's section uses the macros when they are built and says so when they are not.


rule start_vector_outcomes:
    output:
        f"{RESULTS}/start_vector/outcomes.csv",
    log:
        f"{RESULTS}/logs/start_vector.log",
    params:
        config=view("analysis.start_vector", "analysis.transients", "analysis.solver", "model"),
        parameters=PARAMETERS,
    script:
        "../scripts/start_vector.py"


rule start_vector_tex:
    input:
        f"{RESULTS}/start_vector/outcomes.csv",
    output:
        f"{TEX}/macros_start_vector.tex",
    log:
        f"{RESULTS}/logs/start_vector_tex.log",
    params:
        config=config_subset("analysis.start_vector"),
    script:
        "../scripts/start_vector_tex.py"


rule start_vector:
    input:
        rules.start_vector_outcomes.output,
        rules.start_vector_tex.output,
