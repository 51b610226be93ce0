# The dusty wave on relaxed ("glass") particles, the set-up SPH users run on (issue 20): does its error
# converge with N where the lattices' does not? Glasses relaxed once by their own rules (glasses:,
# dustysph glass: seeded, deterministic, the summation density uniform to 1 %), the dust on the gas's
# own sites (layout.interleave: coincident: the one placement in which the uniform medium at rest is
# an equilibrium of (2.18)-(2.19) on a disordered set, dustysph.glass), measured as the lattice study
# measures its runs (dustysph.studies.glass). In 2D an M4 glass exists only at h/dx <= 1.2: at 1.3 and
# above the minimisation pairs the particles (the M4 pairing instability); `pairing` measures it.
# 128 per side is the third level of a large build only (`--config 'studies={large: true}'`: its
# relaxation takes about a minute and its runs minutes each, past the workflow's five minutes): the
# default build has two levels.
order: 180
description: "The dusty wave on relaxed glass particles in 2D, and the h/Δx at which an M4 glass exists."
measure: dustysph.studies.glass
plots: dustysph.plots.lattice
case: cases/dustywave.yaml
glasses:
  g_n32_h1p2_s1: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1}
  g_n64_h1p2_s1: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1}
runs:
  d2glassaxis_n32_h1p2: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n32_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
  d2glassdiagonal_n32_h1p2: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n32_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
  d2glassaxis_n64_h1p2: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n64_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
  d2glassdiagonal_n64_h1p2: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n64_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
large_glasses:
  g_n128_h1p2_s1: {domain.dim: 2, gas.n: 128, dust.n: 128, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1}
large_added_runs:
  d2glassaxis_n128_h1p2: {domain.dim: 2, gas.n: 128, dust.n: 128, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n128_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
  d2glassdiagonal_n128_h1p2: {domain.dim: 2, gas.n: 128, dust.n: 128, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n128_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
config:
  pairing: {n: 32, seed: 1, h_over_dx: [1.2, 1.3, 1.5, 2.0]}
figures:
  glass_d2glassaxis: {series: [d2glassaxis], title: "2D glass ($h = 1.2\\,\\Delta x$), the wave along $x$"}
  glass_d2glassdiagonal: {series: [d2glassdiagonal], title: "2D glass ($h = 1.2\\,\\Delta x$), the wave along the diagonal"}
robustness:
  # The finest glass runs at half the step (the pairing part is not rerun: no step enters it).
  split: false
  variations:
    dt_half: {time.courant: {scale: 0.5}, time.dt: {scale: 0.5}, time.steps: {scale: 2}}
  runs: {dt_half: ["*_n64_h1p2"]}
  labels: {dt_half: "$\\mathrm{d}t/2$"}
report:
  - id: glass
    title: "The dusty wave on relaxed (glass) particles"
    paragraphs:
      - >-
        Lattices are not what SPH users run on: a glass is a disordered set relaxed until its density is
        uniform. The gas is relaxed in the periodic square ($n^2$ points at random, seeded, then the energy
        $\sum W_{ab}$ minimised until every particle's kernel-gradient sum vanishes: the summation density is uniform
        to {{ m.glass.glass_g_n32_h1p2_s1__density_rms | fmt(2) }} rms at 32 per side and
        {{ m.glass.glass_g_n64_h1p2_s1__density_rms | fmt(2) }} at 64), and the dust sits on the gas's own sites,
        the one placement in which the uniform medium at rest is an equilibrium of (2.18)-(2.19) on a
        disordered set (the coincident partner then carries no drag: the summed drag rate is
        {{ m.glass.d2glassaxis_n64_h1p2__drag_sum | fmt(3) }} of the continuum's). An M4 glass exists only at
        $h/\Delta x$ ≤ 1.2 in 2D: at 1.3, 1.5 and 2 the minimisation pairs
        {{ m.glass.pairing_h1p3__paired_fraction | fmt(2) }}, {{ m.glass.pairing_h1p5__paired_fraction | fmt(2) }} and
        {{ m.glass.pairing_h2p0__paired_fraction | fmt(2) }} of the particles (the M4 pairing instability: the
        kernel's 2D transform is negative at some wavenumber, {@dehnen2012}).
      - >-
        On the $h = 1.2\Delta x$ glass the dusty wave's phase error along $x$ is
        {{ m.glass.d2glassaxis_n32_h1p2__phase_speed_rel_error | fmt(2) }} at 32 per side and
        {{ m.glass.d2glassaxis_n64_h1p2__phase_speed_rel_error | fmt(2) }} at 64 (diagonal
        {{ m.glass.d2glassdiagonal_n32_h1p2__phase_speed_rel_error | fmt(2) }} and
        {{ m.glass.d2glassdiagonal_n64_h1p2__phase_speed_rel_error | fmt(2) }}), the damping error
        {{ m.glass.d2glassaxis_n32_h1p2__damping_rate_rel_error | fmt(2) }} and {{ m.glass.d2glassaxis_n64_h1p2__damping_rate_rel_error | fmt(2) }}.
    figures:
      - path: results/figures/glass_d2glassaxis.svg
        caption: "2D glass at $h = 1.2\\Delta x$, the wave along $x$: |error| against $N$ per side."
      - path: results/figures/glass_d2glassdiagonal.svg
        caption: "2D glass, the wave along the diagonal."
