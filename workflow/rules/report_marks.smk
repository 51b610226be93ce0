# How results are marked for `snakemake --report`: figures with the CSV of what they draw,
# and the tables the report shows.  Captions: workflow/report/<caption>.rst.  Paths: dustysph.paths.

from dustysph import paths


def figure_outputs(names, caption, category):
    """Each figure: its SVG, marked for `snakemake --report` (the rule's caption file in
    workflow/report/, the figure's name as label), and the CSV of what it draws."""
    files = []
    for name in names:
        files.append(report(str(paths.figure_file(name)), caption=f"../report/{caption}.rst",
                            category=category, labels={"figure": name}))
        files.append(str(paths.figure_file(name, ext="csv")))
    return files


def figure_inputs(names):
    """What the report reads of each figure: the SVG and its data CSV."""
    return [str(paths.figure_file(name, ext=ext)) for name in names for ext in ("svg", "csv")]


def report_table(path, caption, category):
    """A table the report shows, marked for `snakemake --report` too."""
    return report(path, caption=f"../report/{caption}.rst", category=category,
                  labels={"table": path.rsplit("/", 1)[-1]})
