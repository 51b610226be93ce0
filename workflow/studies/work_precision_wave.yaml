# Speed against accuracy (issue 6), work-precision on the wave: the whole predictor-corrector step
# (pressure, continuity, drag) against the exact linear solution; its error includes the SPH
# discretisation, which the dt ladder cannot remove (dustysph.studies.work_precision_wave, drawn by
# dustysph.plots.work_precision_wave). Its report text is in the work-precision section.
order: 101
description: "Work-precision on the dusty wave at K = 100, every term on, over a ladder of dt."
measure: dustysph.studies.work_precision_wave
plots: dustysph.plots.work_precision_wave
case: cases/dustywave.yaml
tables: [work_precision_wave]
figures: {work_precision_dustywave_K100: {}}
resources:
  # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
  threads_env: {OMP_NUM_THREADS: threads, OPENBLAS_NUM_THREADS: threads}
grids:
  # Each method at each dt = t_end / n of the ladder (dt c / h from 1.5 to 0.19), labelled <n>_<method>,
  # the method's label its slug as the metrics name it. Beyond the paper (issue 14): the remedies, the
  # scheme and sweeps with their overrides.
  ladder:
    label: "{n}_{method}"
    set: {drag.K: 100, gas.n: 32, dust.n: 32, time.t_end: 0.5, time.courant: null, output.every: 1}
    axes:
      n: {key: time.dt, values: {n8: 0.0625, n16: 0.03125, n32: 0.015625, n64: 0.0078125}}
      method:
        values:
          explicit_x1: {drag.scheme: explicit, drag.sweeps: 1}
          BE_x2: {drag.scheme: backward_euler, drag.sweeps: 2}
          two_stage_x1: {drag.scheme: two_stage, drag.sweeps: 1}
          two_stage_x2: {drag.scheme: two_stage, drag.sweeps: 2}
          two_stage_x8: {drag.scheme: two_stage, drag.sweeps: 8}
          exact_x1: {drag.scheme: exact, drag.sweeps: 1}
          two_stage_x2_reconstruction: {drag.scheme: two_stage, drag.sweeps: 2, drag.reconstruction: limited}
          two_stage_x2_strang_symmetric: {drag.scheme: two_stage, drag.sweeps: 2, integrator: strang, drag.order: symmetric}
          exponential_x2_strang_symmetric: {drag.scheme: exponential, drag.sweeps: 2, integrator: strang, drag.order: symmetric}
          two_stage_x2_strang_symmetric_reconstruction: {drag.scheme: two_stage, drag.sweeps: 2, integrator: strang,
                                                         drag.order: symmetric, drag.reconstruction: limited}
  # The references at dt = t_end / 128, half the finest of the ladder: the same particles with the exact
  # frozen drag, and each remedy itself (the reconstruction changes the SPH equations, and the Strang
  # coupling converges at second order to a limit the section-6 step reaches only at first).
  references:
    label: "reference_{method}"
    set: {drag.K: 100, gas.n: 32, dust.n: 32, time.t_end: 0.5, time.courant: null, output.every: 1, time.dt: 0.00390625}
    axes:
      method:
        values:
          exact_x1: {drag.scheme: exact, drag.sweeps: 1}
          two_stage_x2_reconstruction: {drag.scheme: two_stage, drag.sweeps: 2, drag.reconstruction: limited}
          two_stage_x2_strang_symmetric: {drag.scheme: two_stage, drag.sweeps: 2, integrator: strang, drag.order: symmetric}
          exponential_x2_strang_symmetric: {drag.scheme: exponential, drag.sweeps: 2, integrator: strang, drag.order: symmetric}
          two_stage_x2_strang_symmetric_reconstruction: {drag.scheme: two_stage, drag.sweeps: 2, integrator: strang,
                                                         drag.order: symmetric, drag.reconstruction: limited}
config:
  name: dustywave_K100          # the scene's name in the table and the figure's
  label: "dusty wave, $K = 100$"  # in the report's maths markup (dustysph.mathtext)
  tolerances: [1.0e-2, 1.0e-4]  # the errors against the fine-dt run whose cheapest method is found
config_schema:
  type: object
  additionalProperties: false
  required: [name, label, tolerances]
  properties:
    name: {type: string, pattern: "^[A-Za-z0-9_]+$"}
    label: {type: string}
    tolerances: {type: array, items: {type: number, exclusiveMinimum: 0}}
