# error-key: kernel.h_factor
# class: degenerate
# why: 2h = 3.2 in a domain of length 2
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 5}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 5}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
kernel: {h_factor: 4.0}
