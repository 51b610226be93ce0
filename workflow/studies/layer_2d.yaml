# The falling dust layer in 2D (issue 11, item 5): cases/sedimentation.yaml with a periodic x and the
# walls in y, against (7.6) and (7.7), beside the same measurement in 1D (dustysph.scenes.sedimentation
# through the generic scene study). The 2D strip keeps the paper's vertical resolution (100 gas
# particles per column, 25 dust across the layer, h = 2 dp, dt = 0.001) so that it differs from the 1D
# column only by the dimension; 0.12 wide (12 gas and 15 dust columns) is the narrowest periodic box
# the kernel allows (its support 2h = 0.04 under half the width). The gradient is measured at the
# paper's t = 0.161 (Fig. 7), the relative velocity at t = 0.433 (Fig. 5).
order: 130               # its report section's place among the declared studies
priority: 5              # the Snakemake priority of its job: long chains start first
description: "The falling dust layer in 1D and in a 2D strip (periodic x, walls in y) against (7.6) and (7.7)."
measure: dustysph.studies.layer_2d    # the scene study's metrics, and the 2D strip's particles
plots: dustysph.plots.layer_2d
case: cases/sedimentation.yaml
tables: [layer_2d_snapshots]   # run d2's particles at every frame it writes, t = 0, 0.161, 0.322, 0.433
runs:
  d1: {output.every: 161, scene.gradient_time: 0.161}
  d2: {domain.dim: 2, domain.xmin: "[0.0, 0.0]", domain.xmax: "[0.12, 1.0]", domain.periodic: "[true, false]",
       output.every: 161, scene.gradient_time: 0.161}
robustness:
  # Both runs rerun at h/dp + 0.1 (as the 1D layer's robustness; the pair order is varied there); at
  # dt/2 (30 s) and at 2N with dt/2 (c dt/h kept; 8x the cost of the 2D run, about 2 minutes) only
  # under --config 'studies={large: true}', to keep the workflow within its time. About 15 s on one core.
  split: false   # one job for all (each process's start-up and the scheduler's bookkeeping cost a second or more a job)
  priority: 5
  variations:
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_half: {time.dt: {scale: 0.5}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}, time.dt: {scale: 0.5}}
    # the h/dp scan (the claims' scans) besides the case's 2: a narrower kernel costs less (pairs ~ h^2)
    h1p0: {kernel.h_factor: {replace: 1.0}}
    h1p2: {kernel.h_factor: {replace: 1.2}}
    h1p5: {kernel.h_factor: {replace: 1.5}}
  large_only: [dt_half, n_double]
  labels: {h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$ at $\\mathrm{d}t/2$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$",
           h1p5: "$h/\\Delta x = 1.5$"}
figures:
  layer_2d_flow: {runs: [d2]}
metrics: [delta_v_rel_error, delta_v_interior, delta_v_theory_interior, grad_inside, grad_inside_theory,
          grad_inside_rel_error, grad_time, momentum_budget_rel, v_gas_layer, v_gas_theory_layer, v_gas_horizontal_rms,
          v_gas_horizontal_rms_at_gradient_time, theta_gas_column_spread, layer_thickness]
table: [domain.dim, delta_v_interior, delta_v_theory_interior, delta_v_rel_error, grad_time, grad_inside,
        grad_inside_theory, grad_inside_rel_error, v_gas_layer, v_gas_horizontal_rms, layer_thickness, momentum_budget_rel]
report:
  - id: layer-2d
    title: "The falling dust layer in 2D"
    paragraphs:
      - >-
        The layer test of section 7 in two dimensions: the same column (100 gas particles on cell centres, 25 dust particles across
        $0.6 \le y \le 0.8$, $h = 2\,\mathrm{d}p$, $c$ = 10, $K$ = 10, $g$ = 10 towards $-y$, rigid walls at $y$ = 0 and 1 made of hydrostatic mirror ghosts)
        repeated across a periodic $x$ of width 0.12, started at rest. At $t$ = 0.433 the relative velocity in the layer is
        {{ m.layer_2d.d2__delta_v_interior | fmt(4) }} against {{ m.layer_2d.d2__delta_v_theory_interior | fmt(4) }} from (7.6),
        {{ (100 * m.layer_2d.d2__delta_v_rel_error) | fmt(2) }} % (1D: {{ (100 * m.layer_2d.d1__delta_v_rel_error) | fmt(2) }} %,
        which the $\eta$ clipping of (2.16) explains there; the clipping's bias depends on the dimension). At $t$ =
        {{ m.layer_2d.d2__grad_time | fmt(3) }} the gas density gradient inside the layer is {{ m.layer_2d.d2__grad_inside | fmt(3) }}
        against {{ m.layer_2d.d2__grad_inside_theory | fmt(3) }} from (7.7), {{ (100 * m.layer_2d.d2__grad_inside_rel_error) | fmt(2) }} %
        (1D: {{ (100 * m.layer_2d.d1__grad_inside_rel_error) | fmt(2) }} %; the rest start is not yet in its terminal state). The
        momentum budget along $y$ (gravity and the walls' impulse) closes to {{ m.layer_2d.d2__momentum_budget_rel | fmt(2) }}.
      - >-
        The 2D layer does not stay a set of identical columns. The 12 gas and 15 dust columns sit at different offsets, so each
        gas column sees a slightly different dust sum (2.10): its void fraction differs from the row's mean by up to
        {{ m.layer_2d.d2__theta_gas_column_spread | fmt(2) }} at the start. From that seed a horizontal gas flow grows: its rms is
        {{ m.layer_2d.d2__v_gas_horizontal_rms_at_gradient_time | fmt(2) }} at $t$ = {{ m.layer_2d.d2__grad_time | fmt(3) }} and
        {{ m.layer_2d.d2__v_gas_horizontal_rms | fmt(2) }} at $t$ = 0.433, when the layer is {{ m.layer_2d.d2__layer_thickness | fmt(3) }}
        thick (1D: {{ m.layer_2d.d1__layer_thickness | fmt(3) }}, from 0.2) and the gas in it moves at
        {{ m.layer_2d.d2__v_gas_layer | fmt(2) }} (1D: {{ m.layer_2d.d1__v_gas_layer | fmt(2) }}). A heavy dusty layer over lighter
        gas is Rayleigh–Taylor unstable, fastest at the shortest wavelengths the strip holds; the 1D test cannot show it, and the
        suite has not separated the physical instability from a numerical one (that would take wider strips and a resolution
        study of the growth rate). The gradient is measured before the flow matters.
    figures:
      - path: results/figures/layer_2d_flow.svg
        caption: "The particles of the 2D strip (1200 gas, 375 dust) at $t$ = 0, 0.161, 0.322 and 0.433, gas and dust side by side at their true aspect (0.12 wide, 1 high), each coloured by its horizontal velocity $v_x$ on one scale per phase for all times (the gas's rms is {{ m.layer_2d.d2__v_gas_horizontal_rms_at_gradient_time | fmt(2) }} at $t$ = 0.161 and {{ m.layer_2d.d2__v_gas_horizontal_rms | fmt(2) }} at 0.433; the dust's scale is finer). At $t$ = 0.161, when the gradient is measured, the flow is faint; by $t$ = 0.322 bands of gas moving left and right have grown just below the falling layer and at the top of the column, and the dust layer carries flows of its own, opposite in its upper and lower halves; at $t$ = 0.433 the strongest gas flow is a band below the layer."
    tables:
      - path: results/tables/layer_2d_runs.csv
        caption: "The falling layer in 1D and in the 2D strip: the relative velocity at $t$ = 0.433 against (7.6) and the gas density gradient inside the layer at $t$ = 0.161 against (7.7)."
