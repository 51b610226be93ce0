$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  The workflow's configuration (config/config.yaml, merged with any --config/--configfile),
  checked by snakemake.utils.validate when the Snakefile is parsed: the switch of the large
  resolutions, and any study's parameters by its name (each checked against its declaration's
  config_schema, and every run it then plans validated as a case, workflow/rules/config.smk).
type: object
additionalProperties: {type: object, description: "a study's parameters (its declaration's config:), checked against the declaration"}
required: [studies]

properties:
  studies:
    description: "The declared studies (workflow/studies/*.yaml): large runs each one's large_runs in place of its runs."
    type: object
    additionalProperties: false
    required: [large]
    properties:
      large: {type: boolean}
