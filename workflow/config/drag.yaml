# Variants of the drag-only tests (Monaghan 1997, section 5).  Read through Snakemake's config
# (validated by workflow/schemas/config.schema.yaml); override on the command line, e.g.
#   snakemake --cores 2 --config 'drag={two_streams: {K: [10, 100, 1000]}}'
drag:
  two_streams:
    case: cases/two_streams.yaml
    K: [10, 1000]                       # Fig. 1 and Fig. 2 (both required); add any other K > 0
    schemes: [backward_euler, two_stage, exact]   # exact = exp(-A dt), the reference
    explicit:                           # explicit Euler at the paper's dt: K = 1000 is past its limit
      K: [1000]
    figures: [10, 1000]                 # Fig. 1 and Fig. 2 regenerated
    counterfactual: {drag.order: distance}   # BE and two-stage rerun with this one choice changed:
                                        # pairs nearest first instead of gas-major (claim two-streams-two-stage)
