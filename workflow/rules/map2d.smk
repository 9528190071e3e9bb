# Optional stage: a 2-D stability and amplitude map over (gamma, T_c), at least
# 10,000 points, in chunk jobs gathered by one rule. Not part of `rule all`:
#   snakemake --cores 2 map2d            (locally; the time is stated in the README)
#   snakemake --profile profiles/slurm map2d

MAP2D = f"{RESULTS}/map2d"
MAP2D_CHUNKS = list(range(config["analysis"]["map2d"]["chunks"]))


rule map2d_chunk:
    output:
        f"{MAP2D}/chunks/chunk_{{chunk}}.csv",
    log:
        f"{RESULTS}/logs/map2d_chunk_{{chunk}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/map2d_chunk_{{chunk}}.tsv"
    params:
        config=view(
            "analysis.map2d",
            "analysis.cycles",
            "analysis.stability.hopf.xtol",
            "analysis.stability.hopf.h_transversal",
            "analysis.stability.hopf.h_forms",
            "analysis.stability.residual_tol",
            "analysis.solver",
            "model",
        ),
        parameters=PARAMETERS,
    script:
        "../scripts/map2d_chunk.py"


rule map2d_gather:
    input:
        expand(f"{MAP2D}/chunks/chunk_{{chunk}}.csv", chunk=MAP2D_CHUNKS),
    output:
        f"{MAP2D}/map.csv",
    log:
        f"{RESULTS}/logs/map2d_gather.log",
    params:
        sort=["T_c", "gamma"],
    script:
        "../scripts/gather_csv.py"


rule fig_map2d:
    input:
        f"{MAP2D}/map.csv",
        curves=f"{RESULTS}/codim2/curves.csv",  # the continued Hopf curve drawn on the map
    output:
        figure("map2d", in_report=False),
    log:
        f"{RESULTS}/logs/fig_map2d.log",
    params:
        config=view("analysis.map2d"),
    script:
        "../scripts/fig_map2d.py"


rule map2d:
    input:
        rules.map2d_gather.output,
        rules.fig_map2d.output,
