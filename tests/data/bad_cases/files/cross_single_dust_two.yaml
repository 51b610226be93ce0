# error-key: dust.n
# class: cross-key
# why: the single-dust scene with two dust particles
scene: {name: single_dust, x0: 0.0}
gas: {rho: 1.0, theta: 0.9, n: 50}
dust: {rho: 0.01, theta: 0.1, v0: 1.0, n: 2}
time: {dt: 0.003, steps: 5}
