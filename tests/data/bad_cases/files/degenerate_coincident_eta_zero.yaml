# error-key: drag.eta2
# class: degenerate
# why: coincident gas and dust with eta2 = 0 divide by zero in (3.3) (a ZeroDivisionError before)
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler, eta2: 0.0}
time: {dt: 0.003, steps: 5}
layout: {interleave: coincident}
