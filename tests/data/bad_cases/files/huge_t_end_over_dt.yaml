# error-key: time.t_end
# class: huge count
# why: t_end / dt overflows to infinity
scene: {name: two_streams}
physics: {drag: true}
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 20}
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 20}
domain: {xmin: -1.0, xmax: 1.0}
drag: {K: 10.0, scheme: backward_euler}
time: {dt: 1.0e-300, t_end: 1.0e+10}
