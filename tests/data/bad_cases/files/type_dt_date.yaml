# error-key: time.dt
# class: wrong type
# why: YAML 1.1 reads 2020-01-01 as a date, YAML 1.2 as text: either way not a time step
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 2020-01-01, steps: 5}
