$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  The workflow's configuration (workflow/config/*.yaml, merged with any --config/--configfile),
  checked by snakemake.utils.validate when the Snakefile is parsed.  The cases the variants run
  are validated separately, one by one (workflow/rules/common.smk).
type: object
additionalProperties: {type: object, description: "a study's parameters (its declaration's config:), checked against the declaration"}
required: [drag, waves, sedimentation, robustness, studies]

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

properties:
  drag:
    type: object
    additionalProperties: false
    required: [two_streams]
    properties:
      two_streams:
        type: object
        additionalProperties: false
        required: [case, K, schemes, explicit, figures, counterfactual]
        properties:
          case: {$ref: "#/$defs/case"}
          counterfactual: {$ref: "#/$defs/overrides"}
          K:
            type: array
            items: {$ref: "#/$defs/positive"}
            uniqueItems: true
            allOf: [{contains: {const: 10}}, {contains: {const: 1000}}]   # Figs 1 and 2, the claims
          schemes:
            type: array
            items: {enum: [backward_euler, two_stage, exact]}
            allOf: [{contains: {const: backward_euler}}, {contains: {const: two_stage}},
                    {contains: {const: exact}}]
          explicit:
            type: object
            additionalProperties: false
            required: [K]
            properties:
              K: {type: array, items: {$ref: "#/$defs/positive"}, contains: {const: 1000}}
          figures:
            type: array
            items: {enum: [10, 1000]}
  waves:
    type: object
    additionalProperties: false
    required: [pulse, dispersion]
    properties:
      pulse:
        type: object
        additionalProperties: false
        required: [case, consistent, fig3_times, small_amplitude, zero_drag, drag_variants, h_factors, box_lengths]
        properties:
          case: {$ref: "#/$defs/case"}
          consistent: {$ref: "#/$defs/overrides"}
          fig3_times:
            type: object
            additionalProperties: false
            required: [stated, consistent]
            properties:
              stated: {type: array, items: {type: number, minimum: 0}}
              consistent: {type: array, items: {type: number, minimum: 0}}
          small_amplitude: {$ref: "#/$defs/overrides"}
          zero_drag: {$ref: "#/$defs/overrides"}
          drag_variants: {type: array, items: {$ref: "#/$defs/overrides"}}
          h_factors: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, contains: {const: 1.3}}
          box_lengths: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 3}
      dispersion:
        type: object
        additionalProperties: false
        required: [case, K, K_line, t_end, quality_bar_rel, stability_check, K_overdamping_example,
                   reference_resolution, dt_check, resolutions]
        properties:
          case: {$ref: "#/$defs/case"}
          K: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2}
          K_line: {type: array, prefixItems: [{$ref: "#/$defs/positive"}, {$ref: "#/$defs/positive"},
                                               {$ref: "#/$defs/count"}], minItems: 3, maxItems: 3}
          t_end: {$ref: "#/$defs/positive"}
          quality_bar_rel: {$ref: "#/$defs/positive"}
          stability_check:
            type: object
            required: [K, resolution, t_end, schemes]
            properties:
              K: {$ref: "#/$defs/positive"}
              resolution: {type: string}
              t_end: {$ref: "#/$defs/positive"}
              schemes: {type: array, items: {type: string}}
          K_overdamping_example: {$ref: "#/$defs/positive"}
          reference_resolution: {type: string}
          dt_check:
            type: object
            required: [K, resolution, courant]
            properties:
              K: {$ref: "#/$defs/positive"}
              resolution: {type: string}
              courant: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2}
          resolutions:
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [label, n, h_over_dx]
              properties:
                label: {$ref: "#/$defs/slug"}
                n: {$ref: "#/$defs/count"}
                h_over_dx: {$ref: "#/$defs/positive"}
  sedimentation:
    type: object
    additionalProperties: false
    required: [case, times, eta2_small, h_factor_alt, godunov_cells, velocity_offset]
    properties:
      case: {$ref: "#/$defs/case"}
      times: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
      eta2_small: {type: number, minimum: 0}
      h_factor_alt: {$ref: "#/$defs/positive"}
      godunov_cells: {$ref: "#/$defs/count"}
      velocity_offset: {type: number}
  robustness:
    type: object
    additionalProperties: false
    required: [labels, drag, waves, sedimentation]
    properties:
      labels: {type: object, propertyNames: {$ref: "#/$defs/slug"}, additionalProperties: {type: string}}
      drag:
        type: object
        additionalProperties: false
        required: [two_streams]
        properties:
          two_streams: {$ref: "#/$defs/variations"}
      waves:
        type: object
        additionalProperties: false
        required: [pulse, h_sweep, convergence_only, dispersion]
        properties:
          pulse: {$ref: "#/$defs/variations"}
          h_sweep: {type: array, items: {$ref: "#/$defs/slug"}}
          convergence_only: {type: array, items: {$ref: "#/$defs/slug"}}
          dispersion: {$ref: "#/$defs/variations"}
      sedimentation:
        type: object
        additionalProperties: false
        required: [layer, runs, walls]
        properties:
          layer: {$ref: "#/$defs/variations"}
          runs: {type: object, additionalProperties: {type: array, items: {$ref: "#/$defs/slug"}}}
          walls: {type: array, items: {$ref: "#/$defs/slug"}}
  studies:
    description: "The declared studies (workflow/studies/*.yaml): large runs each one's large_runs in place of its runs."
    type: object
    additionalProperties: false
    required: [large]
    properties:
      large: {type: boolean}
