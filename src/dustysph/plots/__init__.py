"""The report's figures, drawn from what the studies wrote (metrics and tables), never from runs.

One module per study that has figures: ``figure(name, inputs) -> matplotlib Figure`` draws the figure
``name`` of the study's declaration from ``inputs`` (``style.Inputs``); the engine saves it
(``style.save_figure``: print size, deterministic bytes, the data beside it as CSV).
"""
