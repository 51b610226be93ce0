# error-key: gas.v0
# class: yaml 1.1 number
# why: -07: octal in YAML 1.1
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: -07, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
