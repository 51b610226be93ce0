# The paper's closing claims that the suite cannot test yet.
- id: generalisation
  title: "Two and three dimensions"
  paragraphs:
    - >-
      The paper closes by stating that the method generalises to two and three dimensions because every SPH
      equation is in vector form. The solver keeps its arrays [n, dim], but every test the suite runs is
      one-dimensional, so the claim is listed here as not reproduced, with the reason: not yet measured.
      The 2D and 3D tests (dustybox, the drag-sum factor s of (3.3), angular momentum) come with a later issue,
      which replaces this row's metric.
