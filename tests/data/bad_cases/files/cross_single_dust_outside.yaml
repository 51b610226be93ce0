# error-key: scene.x0
# class: cross-key
# why: the dust particle outside the domain
scene: {name: single_dust, x0: 5.0}
gas: {rho: 1.0, theta: 0.9, n: 50}
dust: {rho: 0.01, theta: 0.1, v0: 1.0, n: 1}
time: {dt: 0.003, steps: 5}
