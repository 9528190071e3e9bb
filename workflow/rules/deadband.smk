# The deadband system (model.reading.deadband = respected) as the nonsmooth
# system it is: the cycle family over gamma, its folds, the bistability interval, the saddles'
# unstable manifolds at four offsets (hidden / self-excited) and a basin map; in `all`
# (target: snakemake --cores 2 deadband).

DEADBAND = f"{RESULTS}/deadband"
DEADBAND_TEX = [f"{TEX}/macros_deadband.tex", f"{TEX}/deadband_fates.tex", f"{TEX}/deadband_confirm.tex"]
DEADBAND_FIGURES = ["deadband_family", "deadband_basin"]


rule deadband_family:
    input:
        orbits=f"{RESULTS}/cycles/orbits.parquet",
    output:
        **{t: f"{DEADBAND}/{t}.csv" for t in ("family", "folds", "grid", "floor", "confirm")},
    log:
        f"{RESULTS}/logs/deadband_family.log",
    benchmark:
        f"{RESULTS}/benchmarks/deadband_family.tsv"
    params:
        config=view("analysis.deadband", "analysis.solver", "model"),
        parameters=PARAMETERS,
    script:
        "../scripts/deadband_family.py"


rule deadband_manifolds:
    input:
        grid=f"{DEADBAND}/grid.csv",
    output:
        **{t: f"{DEADBAND}/{t}.csv" for t in ("manifold_runs", "manifold_fates", "classes", "manifolds")},
    log:
        f"{RESULTS}/logs/deadband_manifolds.log",
    benchmark:
        f"{RESULTS}/benchmarks/deadband_manifolds.tsv"
    threads: 2
    params:
        config=view(
            "analysis.deadband",
            "analysis.solver",
            "analysis.stability.residual_tol",
            "analysis.transients.classify",
            "analysis.transients.initial_state",
            "analysis.cycles.hidden.events",
            "analysis.cycles.hidden.manifold_offset",
            "model",
        ),
        parameters=PARAMETERS,
    script:
        "../scripts/deadband_manifolds.py"


rule deadband_basin:
    input:
        grid=f"{DEADBAND}/grid.csv",
    output:
        basin=f"{DEADBAND}/basin.csv",
    log:
        f"{RESULTS}/logs/deadband_basin.log",
    benchmark:
        f"{RESULTS}/benchmarks/deadband_basin.tsv"
    threads: 2
    params:
        config=view(
            "analysis.deadband",
            "analysis.solver",
            "analysis.stability.residual_tol",
            "analysis.transients.classify",
            "analysis.cycles.hidden.events",
            "model",
        ),
        parameters=PARAMETERS,
    script:
        "../scripts/deadband_basin.py"


rule deadband_report:
    input:
        **{
            t: f"{DEADBAND}/{t}.csv"
            for t in (
                "family",
                "folds",
                "grid",
                "floor",
                "confirm",
                "manifold_fates",
                "classes",
                "basin",
                "manifolds",
            )
        },
        amplitude=f"{RESULTS}/cycles/amplitude.csv",
    output:
        macros=f"{TEX}/macros_deadband.tex",
        fates=f"{TEX}/deadband_fates.tex",
        confirm=f"{TEX}/deadband_confirm.tex",
        family_figure=figure("deadband_family"),
        basin_figure=figure("deadband_basin"),
    log:
        f"{RESULTS}/logs/deadband_report.log",
    params:
        config=view("analysis.deadband", "analysis.transients.stability_test.delta"),
    script:
        "../scripts/deadband_report.py"


rule deadband_tex:  # target rules: the section's macros and tables, and each figure (one job writes them)
    input:
        rules.deadband_report.output.macros,
        rules.deadband_report.output.fates,
        rules.deadband_report.output.confirm,


rule fig_deadband_family:
    input:
        rules.deadband_report.output.family_figure,


rule fig_deadband_basin:
    input:
        rules.deadband_report.output.basin_figure,


rule deadband:
    input:
        rules.deadband_report.output,


REPORT_INPUTS.extend(DEADBAND_TEX)
REPORT_INPUTS.extend(f"{FIG}/{name}.pdf" for name in DEADBAND_FIGURES)
