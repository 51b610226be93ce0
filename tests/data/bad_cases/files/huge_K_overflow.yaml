# error-key: drag.K
# class: huge number
# why: the drag coefficients (3.3) overflow to inf
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 1.0e+307, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
