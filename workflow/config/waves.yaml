# Variants of the wave test (Monaghan 1997, section 7, Fig. 3) and of the dusty-wave dispersion study.
waves:
  pulse:
    case: cases/waves.yaml               # the parameters as stated: theta_g = 0.9, rho_d = 100, K = 500
    consistent:                          # the parameters for which (7.2) gives the paper's 0.712
      gas.theta: 0.99
      dust.theta: 0.01
      time.t_end: 1.1                    # the pulses (c = 0.71) reach L/2 - 1.5 d
    fig3_times:
      stated: [0.0, 0.5, 1.0, 1.5, 2.0]
      consistent: [0.0, 0.2, 0.4, 0.6, 0.8]
    small_amplitude: {scene.amplitude: 0.005}   # a linear pulse: separates the 5 % pulse's nonlinearity
    zero_drag: {physics.drag: false}            # (7.1)
    drag_variants:                              # the pair order the paper leaves open, and an exact drag solve
      - {drag.order: random}
      - {drag.order: colour}
      - {drag.scheme: exact_be, drag.sweeps: 1}
    h_factors: [1.0, 1.2, 1.3, 1.5, 2.0]   # the paper: "variations of 1% depending on h / dx"
    box_lengths: [2.0, 0.2, 0.02]                # 100 dx; sets h / (c t_s) = 26, 2.6, 0.26
  dispersion:
    case: cases/dustywave.yaml
    K: [0.01, 0.1, 1, 3, 10, 30, 100, 1000, 10000]
    K_line: [0.01, 10000, 121]           # dense grid of the exact curves: from, to, points
    t_end: 0.6                           # 0.6 to 0.85 of a period at c = 1 to 0.71
    quality_bar_rel: 0.02                # the issue's target where h < c t_s
    stability_check: {K: 10000, resolution: n32_h1, t_end: 1.5, schemes: [two_stage, exact]}   # dt/t_s ~ 190
    K_overdamping_example: 100           # a K past h = c t_s quoted in the report
    reference_resolution: n64_h1         # the one whose drag-smoothed theory gives the predicted threshold
    dt_check: {K: 10, resolution: n32_h1, courant: [0.3, 0.15, 0.075]}   # time stepping's share of the error
    resolutions:
      - {label: n32_h1, n: 32, h_over_dx: 1.0}
      - {label: n64_h1, n: 64, h_over_dx: 1.0}
      - {label: n64_h1p3, n: 64, h_over_dx: 1.3}   # the paper's h / dx
