angular-momentum:
  robust: true
  verdict: reproduced
centre-of-mass-limit:
  robust: n/a
  verdict: reproduced
dustybox-continuum-rest:
  robust: true
  verdict: reproduced
dustybox-exact-sph:
  robust: true
  verdict: reproduced
dustywave-2d:
  robust: true
  verdict: reproduced
dustywave-3d:
  robust: true
  verdict: not reproduced
dustywave-damping-2d-3d:
  robust: false
  verdict: reproduced
explicit-diverges:
  robust: true
  verdict: reproduced
explicit-dt-ratio:
  robust: true
  verdict: reproduced
factor-s-2d:
  robust: true
  verdict: reproduced
factor-s-3d:
  robust: true
  verdict: reproduced
generalisation-2d-3d:
  robust: true
  verdict: not reproduced
layer-2d-delta-v:
  robust: false
  verdict: not reproduced
layer-2d-gradient:
  robust: false
  verdict: reproduced
momentum-conservation:
  robust: true
  verdict: reproduced
perf-explicit-limit-paper:
  robust: true
  verdict: reproduced
perf-explicit-limit-sph:
  robust: true
  verdict: reproduced
perf-two-stage-negative:
  robust: n/a
  verdict: reproduced
perf-two-sweeps-satisfactory:
  robust: true
  verdict: not reproduced
perf-two-sweeps-tenfold-nn:
  robust: false
  verdict: reproduced
perf-two-sweeps-tenfold-real:
  robust: false
  verdict: explained
remedy-damping-2d:
  robust: true
  verdict: not reproduced
remedy-damping-k100:
  robust: false
  verdict: explained
remedy-damping-k30:
  robust: false
  verdict: reproduced
remedy-k1-unchanged:
  robust: true
  verdict: reproduced
remedy-quadratic-1d:
  robust: false
  verdict: reproduced
remedy-quadratic-3d:
  robust: true
  verdict: reproduced
remedy-quadratic-streaming:
  robust: true
  verdict: explained
remedy-quadratic-two-streams:
  robust: true
  verdict: explained
remedy-reconstruction-operator:
  robust: false
  verdict: reproduced
remedy-strang-order:
  robust: true
  verdict: reproduced
remedy-symmetric-asymmetry:
  robust: true
  verdict: reproduced
remedy-symmetric-cost:
  robust: n/a
  verdict: reproduced
resolution-criterion-2d-3d:
  robust: true
  verdict: reproduced
sed-bar-delta-v:
  robust: false
  verdict: explained
sed-gas-velocity:
  robust: false
  verdict: not reproduced
sed-gas-velocity-equilibrium:
  robust: false
  verdict: refuted
sed-gradient-inside:
  robust: false
  verdict: explained
sed-gradient-outside:
  robust: true
  verdict: reproduced
sed-gradient-paper-value:
  robust: true
  verdict: not reproduced
sed-momentum-budget:
  robust: true
  verdict: reproduced
sed-moves-as-unit:
  robust: false
  verdict: reproduced
sed-rear-kink:
  robust: true
  verdict: not reproduced
sed-relative-velocity:
  robust: false
  verdict: not reproduced
sed-theory-continuity:
  robust: true
  verdict: reproduced
sed-theory-summation:
  robust: true
  verdict: not reproduced
sed-walls-at-rest:
  robust: false
  verdict: reproduced
streaming-drag-double-hump:
  robust: true
  verdict: reproduced
streaming-drag-paper-kernel:
  robust: true
  verdict: explained
table1-anomaly-k0p1-t15:
  robust: true
  verdict: not reproduced
table1-backward-euler:
  robust: true
  verdict: not reproduced
table1-be-serious-k1:
  robust: false
  verdict: reproduced
table1-column-a:
  robust: true
  verdict: not reproduced
table1-column-b:
  robust: true
  verdict: not reproduced
table1-column-exact:
  robust: n/a
  verdict: not reproduced
table1-exact:
  robust: n/a
  verdict: not reproduced
table1-k1-floor:
  robust: true
  verdict: explained
table1-two-stage:
  robust: true
  verdict: not reproduced
table1-two-stage-accuracy:
  robust: true
  verdict: reproduced
table1-two-stage-vs-be:
  robust: true
  verdict: reproduced
two-streams-k10:
  robust: true
  verdict: reproduced
two-streams-k1000:
  robust: true
  verdict: reproduced
two-streams-kernel:
  robust: true
  verdict: explained
two-streams-two-stage:
  robust: false
  verdict: explained
waves-h-variation:
  robust: false
  verdict: refuted
waves-large-drag:
  robust: false
  verdict: reproduced
waves-phases-together:
  robust: false
  verdict: explained
waves-pulse-splits:
  robust: false
  verdict: explained
waves-sph-matches-theory:
  robust: false
  verdict: reproduced
waves-sph-speed:
  robust: false
  verdict: explained
waves-theory-speed:
  robust: n/a
  verdict: explained
waves-zero-drag:
  robust: false
  verdict: reproduced
