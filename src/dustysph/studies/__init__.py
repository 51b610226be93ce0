"""The studies: every one a declaration (``workflow/studies/<name>.yaml``, ``declaration``) measured by
one engine (``engine``), with a measurement module each (``measure(study)``, ``metric_names(decl)``);
``scene`` is the generic study of a scene.  ``python -m dustysph.studies`` is their command line.
"""
