# Quick start (fresh machine with Python >= 3.11 and pip):
#   make run    set up .venv and run the default sweep with its figures
#   make test   set up .venv and run the test suite
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup run paper paper-check plugin-check hold-check stages benchmark robustness makespan indenter docs reference mutations mutations-lammps template-mutations mutations-fast test lint clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(BIN)/snakemake --cores 2

# the paper's study at its size, in its own directory (runs/paper/results, runs/paper/logs)
# so that it and the default sweep never overwrite each other's cases
paper: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/studies/paper.yaml --directory runs/paper

# speed against error: every protocol of config/benchmarks/benchmark.yaml against the paper's
benchmark: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/benchmarks/benchmark.yaml
	mkdir -p docs/benchmarks/speed_vs_error
	cp results/benchmarks/speed_vs_error* results/figures/speed_vs_error.png docs/benchmarks/speed_vs_error/

# the chosen default against the reference at the paper's size (100 x 100, 2 groups x 2 seeds),
# in its own directory so that its benchmark tables never overwrite the 50 x 50 ones
paper-check: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/benchmarks/paper_check.yaml --directory runs/paper_check
	mkdir -p docs/benchmarks/paper_check
	cp runs/paper_check/results/benchmarks/speed_vs_error* runs/paper_check/results/figures/speed_vs_error.png \
		docs/benchmarks/paper_check/

# the plugin pair style against the hybrid/overlay at 100 x 100, by the paired rule
# (config/benchmarks/plugin_check.yaml; issue 36)
plugin-check: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/benchmarks/plugin_check.yaml --directory runs/plugin_check
	mkdir -p docs/benchmarks/plugin_check
	cp runs/plugin_check/results/benchmarks/speed_vs_error* runs/plugin_check/results/figures/speed_vs_error.png \
		docs/benchmarks/plugin_check/
	$(BIN)/python -m forcechains.bench roundoff --protocol plugin --cases docs/benchmarks/plugin_check/speed_vs_error_cases.csv \
		--choose 51 52 --confirm 53 54 --out docs/benchmarks/plugin_check/roundoff.md

# the stop that holds against the snapshot stop, by the paired rule (config/benchmarks/hold_check.yaml)
hold-check: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/benchmarks/hold_check.yaml --directory runs/hold_check
	mkdir -p docs/benchmarks/hold_check
	cp runs/hold_check/results/benchmarks/speed_vs_error* runs/hold_check/results/figures/speed_vs_error.png \
		docs/benchmarks/hold_check/

# the unloaded stage and the held stop, paired on the default sweep (config/studies/stages.yaml)
stages: $(STAMP)
	$(BIN)/snakemake --cores 2 all docs --configfile config/studies/stages.yaml
	mkdir -p docs/results/stages
	cp -r results/docs/stages/. docs/results/stages/

# the claims under the choices that need their own simulations (config/studies/robustness.yaml:
# damping time, delta_cohesion, the point row; wall time in docs/results/robustness/robustness.md)
robustness: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/studies/robustness.yaml

# the start order of a sweep's cases against its makespan, from the committed case times (the
# other benchmarks: `.venv/bin/python -m forcechains.bench --list`)
makespan: $(STAMP)
	$(BIN)/python -m forcechains.bench makespan

# the plate against the point row on the same cases (config/studies/indenter.yaml)
indenter: $(STAMP)
	$(BIN)/snakemake --cores 2 --configfile config/studies/indenter.yaml

# docs/results from the runs' summaries, then the README's verdict table from the paper study's
# claims matrix (forcechains.study.verdict_table): each config's docs target (config key docs,
# workflow/rules/docs.smk) writes results/docs/<stem>/ from exactly the files it reads, then a
# plain copy of it into docs/results. Run the sweeps first (`make run`, `make indenter`,
# `make robustness`, `make paper`, `snakemake --cores 2 --configfile config/studies/size_default.yaml`):
# the docs target runs whatever of its inputs is missing or stale; the paper's and the
# robustness summaries are skipped while their datasets are absent.
SUMMARY := $(BIN)/snakemake --cores 2
docs: $(STAMP)
	$(SUMMARY) docs
	cp -r results/docs/default_run/. docs/results/
	if [ -f runs/paper/results/forcechains.nc ]; then \
		$(SUMMARY) docs --configfile config/studies/paper.yaml --directory runs/paper && \
		cp -r runs/paper/results/docs/paper_run/. docs/results/paper/; fi
	$(SUMMARY) docs --configfile config/studies/indenter.yaml
	cp -r results/docs/indenter/. docs/results/
	if [ -f results/study/robustness.nc ]; then \
		$(SUMMARY) docs --configfile config/studies/robustness.yaml && \
		cp -r results/docs/robustness/. docs/results/robustness/; fi
	$(SUMMARY) docs --configfile config/studies/size_default.yaml
	cp -r results/docs/size_default/. docs/results/
	$(BIN)/python -m forcechains.study.verdict_table --readme README.md --matrix docs/results/paper/claims_matrix.csv

# the references generated from the code: config/README.md (the configs from their header
# comments, the keys from the schema), the test table from the tests' docstrings (tests check
# both are current)
reference: $(STAMP)
	$(BIN)/python -m forcechains.config.schema_doc > config/README.md
	$(BIN)/python tests/suite_table.py > docs/tests.md

# every mutant mutmut makes of the package, against the tests without LAMMPS, Snakemake and
# SLURM ([tool.mutmut] in pyproject.toml), in a copy of the tree (.mutmut/, kept: a later call
# re-tests only what changed; its record is committed, docs/mutations/mutmut.json.gz, and a fresh
# clone resumes from it); docs/mutations.md from its results (tests/mutmut_full.py)
mutations: $(STAMP)
	$(BIN)/python tests/mutmut_full.py

# the modules only LAMMPS tests reach (LAMMPS in tests/mutmut_full.py: the runner, its probe, the
# engine's command, the plugin's build, the benchmarks that run LAMMPS) against the tests with real
# LAMMPS too, in .mutmut-lammps/ (kept, and committed as docs/mutations/mutmut-lammps.json.gz);
# make mutations' report takes their results from it (hours from nothing)
mutations-lammps: $(STAMP)
	$(BIN)/python tests/mutmut_full.py --lammps

# the hand-written mutants of the LAMMPS templates and the schema's defaults, which mutmut
# cannot reach, against the suite with real LAMMPS (docs/template_mutations.md, ~30 min)
template-mutations: $(STAMP)
	$(BIN)/python tests/mutation_check.py

# CI's mutation check: mutmut on the force-chain kernels against their unit tests, and the
# schema's hand-written mutants (a few minutes); fails if a mutant survives
mutations-fast: $(STAMP)
	$(BIN)/python tests/mutmut_fast.py
	$(BIN)/python tests/mutation_check.py --fast

test: $(STAMP)
	$(BIN)/python -m pytest -q -n 2 --dist loadgroup

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/snakemake --lint
	$(BIN)/snakemake -n --cores 2 -q
	$(BIN)/snakemake docs -n --cores 2 -q
	$(BIN)/snakemake docs -n --cores 2 -q --configfile config/studies/paper.yaml --directory runs/paper
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/paper.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/benchmarks/benchmark.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/benchmarks/paper_check.yaml --directory runs/paper_check
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/indenter.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/sensitivity.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/size_default.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/robustness.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/studies/stages.yaml
	$(BIN)/snakemake -n --cores 2 -q --configfile config/benchmarks/hold_check.yaml --directory runs/hold_check
	$(BIN)/snakemake -n --cores 2 -q --configfile config/benchmarks/plugin_check.yaml --directory runs/plugin_check

clean:
	rm -rf results logs .snakemake
