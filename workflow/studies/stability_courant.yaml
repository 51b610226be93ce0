# Speed against accuracy (issue 6): the Courant limit of the predictor-corrector (section 6) on the
# dusty wave, by bisection on dt c / h of real runs, with the drag implicit and explicit
# (dustysph.studies.stability_courant). Bisections: a computation on the case, its parameters under
# config. Its report text is in the stability section.
order: 103
description: "The Courant limit of the predictor-corrector on the dusty wave, drag implicit and explicit."
measure: dustysph.studies.stability_courant
cases: [cases/dustywave.yaml]
tables: [stability_courant]
resources:
  # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
  threads_env: {OMP_NUM_THREADS: threads, OPENBLAS_NUM_THREADS: threads}
config:
  # the predictor-corrector on the wave: largest stable dt c / h, drag implicit and explicit
  case: cases/dustywave.yaml
  set: {gas.n: 32, dust.n: 32, time.t_end: null, time.steps: 40, output.every: 100000}   # 40 steps: a 10-fold growth is 1.06 per step
  K: [1, 100]
  courant_hi: 3.0             # bisection bracket [0, courant_hi]
  bisections: 6
config_schema:
  type: object
  additionalProperties: false
  required: [case, set, K, courant_hi, bisections]
  properties:
    case: {enum: [cases/dustywave.yaml]}   # the declared case
    set: {type: object}
    K: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
    courant_hi: {type: number, exclusiveMinimum: 0}
    bisections: {type: integer, minimum: 1}
