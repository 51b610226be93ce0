# error-key: gas.[a collection]
# class: wrong type
# why: a sequence as a key
scene: {name: two_streams}
physics: {drag: true}
gas:
  ? [n, m]
  : 20
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 0.003, steps: 5}
