# error-key: drag.scheme
# class: cost
# why: exact on 4000 unknowns at K = 1e5: expm_multiply every step, its cost growing with K dt
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 2000}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 2000}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 1.0e+5, scheme: exact}
time: {dt: 0.003, steps: 5}
