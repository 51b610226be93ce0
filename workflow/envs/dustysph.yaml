# The software of every rule, for `snakemake --use-conda`: Python with the
# package installed from this checkout (pyproject.toml pins the rest).
channels: [conda-forge]
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..[fast]
