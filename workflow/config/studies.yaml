# The declared studies (workflow/studies/*.yaml, rules in workflow/rules/studies.smk).
studies:
  large: false   # true: each declaration's large_runs (larger resolutions, minutes more) replace its runs
