# Final stage: the LaTeX report, built with latexmk from paper/ and the
# generated tables, macros and figures.


rule report:
    input:
        main="paper/hpu-report.tex",
        sections=sorted(glob.glob("paper/sections/*.tex")),
        generated=REPORT_INPUTS,
    output:
        REPORT_PDF,
    log:
        f"{RESULTS}/logs/report.log",
    conda:
        "../envs/hpu.yaml"
    script:
        "../scripts/build_report.py"
