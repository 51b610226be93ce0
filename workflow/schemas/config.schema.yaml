$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  The workflow's configuration (workflow/config/*.yaml, merged with any --config/--configfile),
  checked by snakemake.utils.validate when the Snakefile is parsed.  The cases the variants run
  are validated separately, one by one (workflow/rules/common.smk).
type: object
additionalProperties: {type: object, description: "a study's parameters (its declaration's config:), checked against the declaration"}
required: [performance, studies]

$defs:
  case: {type: string, pattern: "^cases/[A-Za-z0-9_]+\\.yaml$"}
  positive: {type: number, exclusiveMinimum: 0}
  count: {type: integer, minimum: 1}
  overrides:
    description: "--set overrides: dotted case key -> scalar (null: back to the default)"
    type: object
    propertyNames: {pattern: "^[a-z_]+\\.[A-Za-z0-9_]+$"}
    additionalProperties: {type: [number, string, boolean, "null"]}
  slug: {type: string, pattern: "^[a-z0-9]+(?:[-_][a-z0-9]+)*$"}
  variations:
    type: object
    propertyNames: {$ref: "#/$defs/slug"}
    additionalProperties: {$ref: "#/$defs/overrides"}
  name: {type: string, pattern: "^[A-Za-z0-9_]+$"}
  scene:
    type: object
    required: [name, case, set]
    properties:
      name: {$ref: "#/$defs/name"}
      label: {type: string}
      case: {$ref: "#/$defs/case"}
      set: {$ref: "#/$defs/overrides"}

properties:
  performance:
    type: object
    additionalProperties: false
    required: [work_precision, stability, sweeps, scaling, economy]
    properties:
      work_precision:
        type: object
        required: [t_end, steps, scenes, wave]
        properties:
          t_end: {$ref: "#/$defs/positive"}
          steps: {type: array, items: {$ref: "#/$defs/count"}, minItems: 2}
          exact_be_max_steps: {$ref: "#/$defs/count"}
          tolerances: {type: array, items: {$ref: "#/$defs/positive"}}
          paper_steps: {$ref: "#/$defs/count"}
          scenes: {type: array, items: {$ref: "#/$defs/scene"}}
          wave: {$ref: "#/$defs/scene"}
      stability:
        type: object
        required: [explicit, two_stage, same_dt, courant]
        properties:
          explicit:
            type: object
            required: [cases, steps, bisections]
            properties:
              cases: {type: array, items: {$ref: "#/$defs/scene"}}
              steps: {$ref: "#/$defs/count"}
              bisections: {$ref: "#/$defs/count"}
          two_stage:
            type: object
            required: [case, set, b]
            properties:
              case: {$ref: "#/$defs/case"}
              set: {$ref: "#/$defs/overrides"}
              b: {type: array, items: {$ref: "#/$defs/positive"}}
          same_dt:
            type: object
            required: [case, set, runs]
            properties:
              case: {$ref: "#/$defs/case"}
              set: {$ref: "#/$defs/overrides"}
          courant:
            type: object
            required: [case, set, K]
            properties:
              case: {$ref: "#/$defs/case"}
              set: {$ref: "#/$defs/overrides"}
              K: {type: array, items: {$ref: "#/$defs/positive"}}
      sweeps:
        type: object
        required: [case, set, couplings, orders, sweeps, satisfactory_scenes]
        properties:
          case: {$ref: "#/$defs/case"}
          set: {$ref: "#/$defs/overrides"}
          orders: {type: array, items: {enum: [gas_major, dust_major, distance, random, colour]}}
          sweeps: {type: array, items: {$ref: "#/$defs/count"}}
          satisfactory_scenes: {type: array, items: {$ref: "#/$defs/scene"}}
      scaling:
        type: object
        required: [n, scheme, sweeps, K, three_d, colour_threads, symmetric, goals]
        properties:
          n: {type: array, items: {$ref: "#/$defs/count"}}
          K: {$ref: "#/$defs/positive"}
          three_d:
            type: object
            required: [n, repeat, steps_per_sample]
            properties:
              n: {type: array, items: {$ref: "#/$defs/count"}}
          symmetric:
            type: object
            required: [n, repeat]
            properties:
              n: {$ref: "#/$defs/count"}
              repeat: {$ref: "#/$defs/count"}
          colour_threads:
            type: object
            required: [n, threads, repeat]
            properties:
              n: {$ref: "#/$defs/count"}
              threads: {$ref: "#/$defs/count"}
              repeat: {$ref: "#/$defs/count"}
          goals: {type: object, additionalProperties: {$ref: "#/$defs/positive"}}
      economy:
        type: object
        required: [claims_dir, cases]
        properties:
          claims_dir: {type: string}
          cases: {type: array, items: {$ref: "#/$defs/scene"}}
  studies:
    description: "The declared studies (workflow/studies/*.yaml): large runs each one's large_runs in place of its runs."
    type: object
    additionalProperties: false
    required: [large]
    properties:
      large: {type: boolean}
