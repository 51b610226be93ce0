# error-key: dust.theta
# class: unphysical
# why: 2 dust particles in 1000 gas: the SPH sum (2.10) gives theta_g = -14 and negative gas masses (exit 0 before)
scene: {name: sedimentation}
physics: {drag: true, pressure: true, viscosity: true, gravity: true, continuity: true, walls: true}
integrator: predictor_corrector
gas: {rho: 1.0, theta: 0.5, c: 10.0, n: 1000}
dust: {rho: 1000.0, theta: 0.5, n: 2}
domain: {xmin: 0.0, xmax: 1.0}
kernel: {h_factor: 2.0}
drag: {K: 10.0}
time: {dt: 1.0e-5, steps: 3}
