# error-key: drag.K
# class: wrong type
# why: yes is a boolean in YAML 1.1 and text in YAML 1.2: either way not a drag coefficient
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: yes, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
