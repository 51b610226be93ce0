# Fixture table layout: the same format as report/tables.yaml.
headers:
  K: "K"
  wall_seconds: "wall time [s]"
tables:
  tables/table1_k0p1.csv:
    headers:
      t/dt: "step t/dt"
    note: "Velocities in units of v(0) = 1."
  tables/long.csv:
    show: [case, K, steps, note]
    footnotes: [note]
  tables/wide.csv:
    headers:
      quantity_0: "first quantity [length/time]"
