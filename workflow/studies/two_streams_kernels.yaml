# The two streams of Fig. 1 (K = 10, backward Euler, cases/two_streams.yaml) with both drag kernels,
# streaming (the paper's Δv₀ = 1) and nearly at rest (Δv₀ = 2e-4, the same centre-of-mass velocity),
# measured by the scene's own metrics (dustysph.scenes.two_streams) through the generic scene study.
order: 140               # its report section's place among the declared studies
description: "The two streams of Fig. 1 with the paper's drag kernel and the double hump, streaming and nearly at rest."
case: cases/two_streams.yaml
runs:
  stream_paper: {drag.kernel: paper}
  stream_dh: {drag.kernel: double_hump}
  rest_paper: {drag.kernel: paper, gas.v0: 1.0001, dust.v0: 0.9999}
  rest_dh: {drag.kernel: double_hump, gas.v0: 1.0001, dust.v0: 0.9999}
robustness:
  # As the two streams' own robustness (workflow/config/robustness.yaml): the pair order, h/dx -+ 0.1,
  # and refinement in dt and N to three levels. Under a second in all: one job.
  split: false
  variations:
    order_dust_major: {drag.order: dust_major}
    order_random: {drag.order: random}
    h_minus: {kernel.h_factor: {add: -0.1}}
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_half: {time.dt: {scale: 0.5}, time.steps: {scale: 2}}
    dt_quarter: {time.dt: {scale: 0.25}, time.steps: {scale: 4}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    n_quadruple: {gas.n: {scale: 4}, dust.n: {scale: 4}}
    # the h/dx scan (the claims' scans) besides the case's 1.5: a value, so a run that fixes h keeps it
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h2p0: {kernel.h_factor: 2.0}
  labels: {order_dust_major: "order=dust-major", order_random: "order=random", h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$",
           dt_half: "$\\mathrm{d}t/2$", dt_quarter: "$\\mathrm{d}t/4$", n_double: "$2N$", n_quadruple: "$4N$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h2p0: "$h/\\Delta x = 2$"}
metrics: [decay_rate_over_continuum, relative_velocity_final, relative_velocity_continuum_final, momentum_drift]
table: [drag.kernel, gas.v0, dust.v0, relative_velocity_final, relative_velocity_continuum_final, decay_rate_over_continuum,
        momentum_drift]
report:
  - id: two-streams-kernels
    title: "The two streams with both drag kernels"
    paragraphs:
      - >-
        In the two streams of Fig. 1 ($K$ = 10, backward Euler, 50 particles of each phase, the dust staggered half a spacing) the
        interior's relative velocity after 15 steps is {{ m.two_streams_kernels.stream_paper__relative_velocity_final | fmt(3) }}
        (from 1) where the continuum leaves {{ m.two_streams_kernels.stream_paper__relative_velocity_continuum_final | fmt(3) }}:
        over the run it decays at {{ m.two_streams_kernels.stream_paper__decay_rate_over_continuum | fmt(3) }}
        of the continuum rate with the paper's kernel, {{ m.two_streams_kernels.stream_dh__decay_rate_over_continuum | fmt(3) }} with the
        double hump. Nearly at rest ($\Delta v_0$ = 2×10⁻⁴) the two kernels give {{ m.two_streams_kernels.rest_paper__decay_rate_over_continuum | fmt(3) }}
        and {{ m.two_streams_kernels.rest_dh__decay_rate_over_continuum | fmt(3) }}: the paper's kernel is right for phases at rest on
        staggered lattices and slow for phases that slide through each other, as the dustybox shows in every dimension (at
        rest the deficit of both is backward Euler's: its two sweeps of $b/2$, $b = \mathrm{d}t/t_\mathrm{s}$ = 0.12, relax a coupled mode at
        $2 \ln(1 + b/2)/b$ = 0.97 of the exact rate).
    tables:
      - path: results/tables/two_streams_kernels_runs.csv
        caption: "The two streams of Fig. 1 with both drag kernels, streaming and nearly at rest: the interior relative velocity after 15 steps against the continuum, and the decay rate over the continuum's."
