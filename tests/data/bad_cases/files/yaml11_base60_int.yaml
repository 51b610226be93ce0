# error-key: time.steps
# class: yaml 1.1 number
# why: 1:30 is 90 in YAML 1.1 (base 60), text in YAML 1.2
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 1:30}
