"""The report layer: audit, inconsistencies, tables, macros, figures and the LaTeX build."""
