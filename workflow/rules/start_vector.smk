# Issue 13 item 4 (first part): the scenario A -> B -> C from readings of the paper's start
# vector. Optional (~2 min per reading): snakemake --cores 1 start_vector


rule start_vector:
    output:
        f"{RESULTS}/start_vector/outcomes.csv",
    log:
        f"{RESULTS}/logs/start_vector.log",
    params:
        config=stage_config("start_vector", "transients", "solver"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/start_vector.py"
