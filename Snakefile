# forcechains: reproduce "The Roles of Size, Packing, and Cohesion in the Emergence of
# Force Chains in Granular Packings" as a parameter sweep. See README.md.
from snakemake.utils import min_version

min_version("9.0")


# The default sweep; a --configfile is layered on it in common.smk (it states only what it
# changes, and names its own sweeps and seeds), so Snakemake's own merge is not used.
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"


# a study (variants, with the `study` key they require) and its benchmark (key `benchmark`)
if "study" in config:

    include: "workflow/rules/study.smk"


if "benchmark" in config:

    include: "workflow/rules/benchmark.smk"


include: "workflow/rules/docs.smk"


rule all:
    input:
        ALL_TARGETS,
