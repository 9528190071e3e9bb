# Stage 1: parameters. Tables 1 and 2, the derived-parameter comparison and the
# table of assumptions, all regenerated from config.yaml.

PARAMETER_TABLES = ["derived_parameters", "table1", "table2", "assumptions"]


rule derived_parameters:
    output:
        csv=f"{RESULTS}/tables/derived_parameters.csv",
        tex=f"{TEX}/derived_parameters.tex",
    params:
        which="derived_parameters",
    script:
        "../scripts/parameter_tables.py"


rule table1:
    output:
        csv=f"{RESULTS}/tables/table1.csv",
        tex=f"{TEX}/table1.tex",
    params:
        which="table1",
    script:
        "../scripts/parameter_tables.py"


rule table2:
    output:
        csv=f"{RESULTS}/tables/table2.csv",
        tex=f"{TEX}/table2.tex",
    params:
        which="table2",
    script:
        "../scripts/parameter_tables.py"


rule assumptions:
    output:
        csv=f"{RESULTS}/tables/assumptions.csv",
        tex=f"{TEX}/assumptions.tex",
    params:
        which="assumptions",
    script:
        "../scripts/parameter_tables.py"


REPORT_INPUTS.extend(f"{TEX}/{name}.tex" for name in PARAMETER_TABLES)
