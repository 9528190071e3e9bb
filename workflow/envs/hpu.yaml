# The software every rule uses, for `snakemake --use-conda` (optional: the README's
# set-up installs the same into a venv with pip from pyproject.toml).
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - -e ../..
