# error-key: scene.grid
# class: huge count
# why: a billion grid points: a memory error that named gas.n before
scene: {name: sedimentation, grid: 1000000000}
physics: {drag: true, pressure: true, viscosity: true, gravity: true, continuity: true, walls: true}
integrator: predictor_corrector
gas: {rho: 1.0, theta: 0.999, c: 10.0, n: 100}
dust: {rho: 1000.0, theta: 0.001, n: 25}
domain: {xmin: 0.0, xmax: 1.0}
kernel: {h_factor: 2.0}
time: {dt: 0.001, steps: 3}
