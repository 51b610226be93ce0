# error-key: domain.xmax
# class: precision
# why: at 1e15 floats are 0.125 apart: 40 particles on a handful of positions
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: 1.0e+15, xmax: 1.000000000000002e+15}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
