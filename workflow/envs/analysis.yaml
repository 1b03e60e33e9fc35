# Analysis rules (analyse, aggregate, figures) for `snakemake --sdm conda`.
channels: [conda-forge, nodefaults]
dependencies:
  - python=3.11
  - numpy=2.4
  - pandas=3.1
  - xarray=2026.9
  - netcdf4=1.7
  - networkx=3.6
  - scipy=1.17
  - seaborn=0.13.2
  - matplotlib=3.11
  - jinja2=3.1
  - pyyaml=6.0
  - jsonschema=4.26
  - pip
  - pip:
      - -e ../..
