"""Snakemake adapter: compare every protocol of a benchmark config with its reference."""

from forcechains.bench import distance, speed, speed_report
from forcechains.infra.atomic import write_text_atomic
from forcechains.infra.logs import log_to
from forcechains.study import figures

log = log_to(snakemake.log[0])
p = snakemake.params
cases = [tuple(c) for c in p.cases]
variants = {name: distance.load_variant(d, cases) for name, d in p.variants.items()}
table, summary = speed.compare(variants, p.reference, p.twin, p.seed_sets, p.viscous_reference)
speed_report.write_csv(speed.paired_cases(variants, p.reference, p.twin), snakemake.output.cases)
speed_report.write_csv(table, snakemake.output.table)
speed_report.write_csv(summary, snakemake.output.summary)
text = speed_report.markdown(summary, table, (p.reference, p.twin))
write_text_atomic(text, snakemake.output.markdown)
figures.save(speed_report.pareto_figure(summary, p.reference), snakemake.output.png.removesuffix(".png"))
log.info("speed against error, %d protocols vs %s:\n%s", len(variants), p.reference, text)
