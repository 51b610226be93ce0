# The workflow's configuration (the Snakemake workflow catalog's place for it: config/config.yaml, its
# schema workflow/schemas/config.schema.yaml). Every study's own parameters live in its declaration
# (workflow/studies/<name>.yaml, `config:`); override them on the command line by the study's name:
#   snakemake --cores 2 --config 'two_streams={K: [10, 100, 1000]}'
# (validated against the declaration's config_schema when the Snakefile is parsed).
studies:
  large: false   # true: each declaration's large_runs (larger resolutions, minutes more) replace its runs
