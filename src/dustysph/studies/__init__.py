"""Parameter studies: each module measures one topic and declares the metrics it writes
(``declared_metrics(config)``); ``STUDIES`` lists them for the declared-metrics test."""

STUDIES = ("table1", "two_streams", "waves", "sedimentation", "stability", "sweeps", "work_precision",
           "performance", "economy", "robustness", "dimensions")
