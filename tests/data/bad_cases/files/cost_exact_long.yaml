# error-key: drag.scheme
# class: cost
# why: exact on 3000 unknowns takes seconds per step: a million steps is weeks
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 1500}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 1500}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: exact}
time: {dt: 0.003, steps: 1000000}
output: {every: 1000000}
