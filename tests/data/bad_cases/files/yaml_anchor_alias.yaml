# error-key: gas
# class: yaml hostile
# why: an anchor on a section, reused by an alias
scene: {name: two_streams}
physics: {drag: true}
gas: &g {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: *g
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
