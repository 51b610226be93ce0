# error-key: drag.K
# class: nan/inf
# why: .nan passes a minimum (NaN compares false) but not the finiteness check
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: .nan, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
