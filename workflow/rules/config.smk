# The configuration: config/config.yaml (loaded by the Snakefile) merged with any --config or
# --configfile, checked here when the Snakefile is parsed, so a bad value fails `snakemake -n`
# with one line and no job starts: first the schema (snakemake.utils.validate), then every case
# the variants run (dustysph.config.load_case, the same validation as `dustysph run`).
import sys

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from dustysph import workflow as wf

CONFIG_SCHEMA = "workflow/schemas/config.schema.yaml"

_problem = wf.config_size_problem(dict(config))
if _problem:
    print(f"error: {_problem}", file=sys.stderr)
    sys.exit(2)
try:
    config.update(wf.typed(dict(config)))
except wf.ConfigValueError as e:
    print(f"error: {e}", file=sys.stderr)
    sys.exit(2)
try:
    validate(config, "../schemas/config.schema.yaml")
except WorkflowError as e:
    # Snakemake's message is several lines; name the first failing key in one
    _problem = wf.config_error(dict(config), CONFIG_SCHEMA) or " ".join(str(e).split())
    print(f"error: {_problem}", file=sys.stderr)
    sys.exit(2)
_problem = wf.check_cases(config)
if _problem:
    print(f"error: {_problem}", file=sys.stderr)
    sys.exit(2)

# `snakemake --report` embeds the results as they are: verify their chain first (a truncated figure,
# a hand-edited metric or report would otherwise be embedded and the command exit 0).
if any(a == "--report" or a.startswith("--report=") for a in sys.argv[1:]):
    # (imported under its own name: Snakemake's own code shares this namespace and calls itertools' chain)
    from dustysph import chain as dustysph_chain

    try:
        dustysph_chain.verify("results", steps=dustysph_chain.expected_steps(claims=True, report=True))
    except dustysph_chain.ChainError as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        sys.exit(2)
