# Stage: equilibria and local stability (Sec. "Local analysis"): all equilibria,
# python-control linearization, the printed Jacobian, Routh-Hurwitz, Hopf points, the
# readings map (chunked: one job per chunk, then a gather rule) and the T_c calibration.

STAB = f"{RESULTS}/stability"
PUBLISHED_STABILITY = "paper/published.yaml"  # the manifest
STABILITY_FIGURES = ["eq_lsqnonlin", "readings_map", "hopf_alpha"]
STABILITY_TABLES = ["hopf_table", "jacobian_table", "linearization_table", "readings_table"]
READINGS_CHUNKS = list(range(config["analysis"]["stability"]["readings_map"]["chunks"]))


rule equilibria:
    output:
        f"{STAB}/equilibria.csv",
    log:
        f"{RESULTS}/logs/equilibria.log",
    params:
        config=stage_config("balance", "stability"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/equilibria_table.py"


rule linearization:
    output:
        linearization=f"{STAB}/linearization.csv",
        printed_jacobian=f"{STAB}/printed_jacobian.csv",
        routh=f"{STAB}/routh_hurwitz.csv",
        boundaries=f"{STAB}/routh_boundaries.csv",
        candidates=f"{STAB}/sign_flip_candidates.csv",
    log:
        f"{RESULTS}/logs/linearization.log",
    params:
        config=stage_config("stability"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/linearization.py"


rule hopf_points:
    output:
        hopf=f"{STAB}/hopf_points.csv",
        scan=f"{STAB}/critical_scan.csv",
    log:
        f"{RESULTS}/logs/hopf_points.log",
    params:
        config=stage_config("balance", "stability", "solver"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/hopf_points.py"


rule readings_map_chunk:
    output:
        f"{STAB}/readings_map/chunk_{{chunk}}.csv",
    wildcard_constraints:
        chunk=r"\d+",
    log:
        f"{RESULTS}/logs/readings_map/chunk_{{chunk}}.log",
    params:
        config=stage_config("stability"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/readings_map_chunk.py"


rule readings_map:
    input:
        expand(f"{STAB}/readings_map/chunk_{{chunk}}.csv", chunk=READINGS_CHUNKS),
    output:
        f"{STAB}/readings_map.csv",
    log:
        f"{RESULTS}/logs/readings_map.log",
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/readings_map_gather.py"


rule calibrate_T_c:
    input:
        published=PUBLISHED_STABILITY,
    output:
        f"{STAB}/calibration.csv",
    log:
        f"{RESULTS}/logs/calibrate_T_c.log",
    params:
        config=stage_config("stability"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/calibrate_T_c.py"


rule fig_stability:
    input:
        published=PUBLISHED_STABILITY,
        equilibria=f"{STAB}/equilibria.csv",
        scan=f"{STAB}/critical_scan.csv",
        hopf=f"{STAB}/hopf_points.csv",
        readings_map=f"{STAB}/readings_map.csv",
    output:
        eq_lsqnonlin=figure("eq_lsqnonlin"),
        readings_map=figure("readings_map"),
        hopf_alpha=figure("hopf_alpha"),
    log:
        f"{RESULTS}/logs/fig_stability.log",
    params:
        config=config_subset("parameters.governor", "model.reading"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/fig_stability.py"


rule stability_tex:
    input:
        published=PUBLISHED_STABILITY,
        equilibria=f"{STAB}/equilibria.csv",
        hopf=f"{STAB}/hopf_points.csv",
        linearization=f"{STAB}/linearization.csv",
        printed_jacobian=f"{STAB}/printed_jacobian.csv",
        routh=f"{STAB}/routh_hurwitz.csv",
        boundaries=f"{STAB}/routh_boundaries.csv",
        candidates=f"{STAB}/sign_flip_candidates.csv",
        readings_map=f"{STAB}/readings_map.csv",
        calibration=f"{STAB}/calibration.csv",
    output:
        macros=f"{TEX}/macros_stability.tex",
        hopf_table=f"{TEX}/hopf_table.tex",
        jacobian_table=f"{TEX}/jacobian_table.tex",
        linearization_table=f"{TEX}/linearization_table.tex",
        readings_table=f"{TEX}/readings_table.tex",
    log:
        f"{RESULTS}/logs/stability_tex.log",
    params:
        config=stage_config("stability"),
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/stability_tex.py"


REPORT_INPUTS.append(f"{TEX}/macros_stability.tex")
REPORT_INPUTS.extend(f"{TEX}/{name}.tex" for name in STABILITY_TABLES)
REPORT_INPUTS.extend(f"{FIG}/{name}.pdf" for name in STABILITY_FIGURES)
