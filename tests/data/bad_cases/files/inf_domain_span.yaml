# error-key: domain.xmax
# class: nan/inf
# why: finite ends whose difference overflows
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.7e308, xmax: 1.7e308}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
