$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of a forcechains sweep (see docs/operations.md, "Configuration").
type: object
additionalProperties: false
required: [system, physics, protocol, sweeps, seeds]
properties:
  system:
    description: "the lattice (sites_per_row x rows discs, box width sites_per_row x a) and the indenter"
    type: object
    additionalProperties: false
    required: [sites_per_row, rows, fraction_A]
    properties:
      sites_per_row: {type: integer, minimum: 4, maximum: 1000, description: lattice sites per row (box width / a)}
      rows: {type: integer, minimum: 4, maximum: 1000, description: lattice rows}
      fraction_A: {type: number, minimum: 0, maximum: 1, description: fraction of large (A) grains}
      indenter: {enum: [plate, points], default: plate,
                 description: "the indenter: a flat frictionless rigid plate (the model) or a row of point particles (comparison)"}
      indenter_spacing: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 0.1,
                         description: "spacing of the point-row indenter's particles (indenter points; at most 0.1)"}
      start: {enum: [lattice, amorphous], default: lattice,
              description: "the initial positions: the paper's hex lattice, or the same grains (N, radii, A/B counts, box width, wall, indenter) at random non-overlapping positions filling half a slab of that width (the amorphous reference of the order claim, order_reference)"}
  physics:
    description: "material and load, reduced units: K_rep in force per length, pressure in force per unit width"
    type: object
    additionalProperties: false
    required: [K_rep, pressure, delta_cohesion]
    properties:
      K_rep: {type: number, exclusiveMinimum: 0, description: repulsive stiffness}
      pressure: {type: number, exclusiveMinimum: 0, description: indenter load per unit width}
      delta_cohesion: {type: number, minimum: 0.001, maximum: 0.5,
                       description: cohesive range as a fraction of r_rep (assumption 0.01)}
  protocol:
    description: >-
      a mapping of these settings; or the name of a preset (forcechains.model.presets.PRESETS: paper,
      fast); or a mapping with `preset: <name>` and settings that override the preset's
    type: object
    additionalProperties: false
    required: [timestep, damping, ke_threshold, max_steps]
    properties:
      timestep: {type: number, exclusiveMinimum: 0, maximum: 0.0015,
                 description: "MD timestep; at most 1.5e-3, below the lowest blow-up limit measured (docs/benchmarks/archive/previous-model); the default 1e-3 also avoids a numerical limit cycle of cohesive packings (docs/model.md)"}
      damping: {type: number, exclusiveMinimum: 0, description: "Langevin damping time (assumption 1: the authors' deck)"}
      ke_threshold: {type: number, exclusiveMinimum: 0, description: kinetic energy per particle at equilibrium}
      max_steps: {type: integer, minimum: 1, description: steps after which a case is flagged not converged}
      balance_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 1.0e-4,
                    description: relative tolerance on wall and indenter force balance}
      check_every: {type: integer, minimum: 1, default: 100, description: steps between stop-criterion checks}
      thermo_every: {type: integer, minimum: 1, default: 1000, description: steps between thermo lines}
      thermostat: {enum: [langevin, viscous], default: langevin,
                   description: "langevin at T = 0, or viscous: the same drag m/damping without random numbers"}
      checkpoint_every: {type: integer, minimum: 0, default: 100000,
                         description: "steps between LAMMPS restart files (0 = none); a rerun resumes from the last"}
      method: {enum: [damped], default: damped,
               description: "damped dynamics (the paper), the one method (FIRE, damped dynamics then FIRE, and FIRE then damped dynamics were rejected: docs/model.md, Rejected methods)"}
      stop: {enum: [ke, force, velocity], default: ke,
             description: "what ends damped dynamics besides force balance: kinetic energy, largest net force, indenter speed"}
      force_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 1.0e-3,
                  description: "largest contact-force residual on a grain, before the drag, / (P a) at equilibrium (stop force)"}
      velocity_tol: {type: number, exclusiveMinimum: 0, default: 1.0e-6,
                     description: "indenter speed at equilibrium (stop velocity), d per time unit"}
      skin: {type: number, exclusiveMinimum: 0, maximum: 2, default: 0.3, description: neighbour-list skin (d)}
      pair_style: {enum: [plugin, hybrid], default: plugin,
                   description: "how LAMMPS evaluates a cohesive contact law: plugin, the one-pass linear/cohesive pair style built by the pair_plugin rule (the hybrid where no C++ compiler is found), or hybrid, a hybrid/overlay of harmonic/cut terms; the same law in another summation order (docs/benchmarks/pair_plugin.md). Without cohesion both are one harmonic/cut term, faster over a run (pair_plugin_dense.md)"}
      settle: {type: boolean, default: true,
               description: "the paper's unloaded stage before the load: damped dynamics with the indenter held and not pushing, until the kinetic energy per particle is below ke_threshold at consecutive checks spanning `hold` damping times (the paper, Simulation Setup)"}
      hold: {type: number, minimum: 0, maximum: 100, default: 1.0,
             description: "damping times over which a damped stop criterion (and the unloaded stage's) must hold at consecutive checks before the run stops; 0: the first check that meets it stops (a snapshot)"}
  execution:
    description: "how a LAMMPS run uses the cores (read per variant); changing it re-runs nothing"
    type: object
    additionalProperties: false
    default: {}
    properties:
      tasks: {type: integer, minimum: 1, default: 1, description: MPI ranks per LAMMPS run}
      omp_threads: {type: integer, minimum: 1, default: 1,
                    description: "OpenMP threads per MPI rank (LAMMPS -sf omp); 1 = plain styles"}
      longest_first: {type: boolean, default: true,
                      description: "start the cases of largest expected cost first (the packing and simulate jobs' priority, forcechains.bench.cost); false: every job priority 0, Snakemake's own order"}
  analysis:
    description: "how the force chains, g(r) and the checks of a state are computed; editing these re-runs only the analysis steps that read them"
    type: object
    additionalProperties: false
    default: {}
    properties:
      min_chain_size: {type: integer, minimum: 1, default: 4, description: smallest component kept as a chain}
      tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-3,
                description: relative margin by which a value must exceed its mean (assumption)}
      stress_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 1.0e-3,
                   description: "tolerance on the virial stress balance |sum S_yy/(Lx h) + P|/P"}
      edge_mean: {enum: [magnitude, signed, repulsive], default: magnitude,
                  description: "edge criterion over the pairs with nonzero force: |F| > mean |F| (magnitude, the model), F > signed mean (signed), F > mean of repulsive pairs (repulsive)"}
      peters_tolerance: {type: number, minimum: 0, maximum: 90, default: 45.0,
                         description: "Peters et al. (2005) chains: largest angle (degrees) between a grain's most compressive principal axis and the branch vector to a chain neighbour"}
      peters_min_length: {type: integer, minimum: 1, default: 3,
                          description: "Peters et al. (2005) chains: fewest grains in a chain"}
      rdf_r_max: {type: number, exclusiveMinimum: 0, default: 5.0,
                  description: "largest r of g(r); checked before any job against every packing of the sweeps: below half the box width, and at most half the least compressed height less R_A (forcechains.config.lengths)"}
      rdf_dr: {type: number, exclusiveMinimum: 0, default: 0.02, description: bin width of g(r)}
      claim_alpha: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.05,
                    description: "level of the claims' one-sided and equivalence tests (results/claims.md)"}
      claim_margin: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.02,
                     description: "equivalence margin in N_F, declared before the run: 'N_F constant' holds when every pair of plateau points is shown within it (TOST), does not hold when one lies significantly outside it. Default 0.02: the default protocol's N_F error, `fast` against the paper's protocol at 50 x 50 differing by 0.0015-0.023 in mean absolute N_F difference per group (docs/benchmarks/speed_vs_error/speed_vs_error.csv, column e_N_F)"}
  sweeps:
    description: "named grids of (D_size, D_cohesion[, extra axes: dotted keys of physics, system, protocol, and variant]); D_size in [0, 1] (paper eq. 2.2), D_cohesion = K_att / K_rep in [0, 1]"
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [D_size, D_cohesion]
      patternProperties:
        "^(physics|system|protocol)[.][A-Za-z_]+$":
          description: >-
            an extra axis: a setting of physics, system or protocol by its dotted key, with its
            values (each valid for that key), e.g. physics.pressure: [1.0, 4.0, 16.0] or
            system.indenter: [plate, points]; a case at the key's own value is the case without
            the axis, one elsewhere gets the suffix _<setting><value> (forcechains.config.axes;
            system.start is refused)
          type: array
          minItems: 1
          uniqueItems: true
      properties:
        variant:
          description: >-
            an extra axis of named values, each a set of settings of physics, system or
            protocol, nested or dotted ({damping_3: {protocol: {preset: fast, damping: 3.0}},
            points: {system.indenter: points}}); a value setting nothing away from the config's
            own is the default (the plain case), one elsewhere gets the suffix _variant<name>;
            the top-level variants key is the same axis, each value a whole sweep in its folder
          type: object
          minProperties: 1
          propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_.-]*$"}
          additionalProperties:
            type: object
            description: "settings of physics, system or protocol, nested or dotted (checked by forcechains.config.axes_schema)"
        D_size:
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: number, minimum: 0, maximum: 1}
        D_cohesion:
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: number, minimum: 0, maximum: 1}
  seeds:
    description: "random seeds of the A/B assignment; every grid point runs once per seed"
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0}
  order_reference:
    description: >-
      the disorder reference of the order claims (docs/model.md, "Packing order"): amorphous
      packings built like the sweep's cases (same system, physics, protocol; system.start
      amorphous), without cohesion, under results/<sweep>reference/cases/; their local and global
      |psi_6| and g(r) first minimum enter the sweep's dataset as ref_* variables
    type: object
    additionalProperties: false
    default: {}
    properties:
      D_size:
        type: array
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 1}
        default: [1.0]
        description: "D_size of the reference packings (the paper's disordered case 1 by default); an empty list: no reference, the order claims are not checked"
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
        description: "seeds of the reference packings (A/B assignment and positions); absent: the sweep's seeds. One seed gives no order verdict"
  variants:
    description: >-
      Optional: the axis variant (as sweeps.<name>.variant) given to every sweep, its values
      named sets of overrides (system/physics/protocol, and here also execution/analysis);
      each value runs as a whole sweep under results/variants/<name>/, combined by the study
      rule: the spelling for a value that changes what the whole sweep shares (its size,
      execution, analysis, the amorphous reference, a benchmark's protocols).
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        system: {type: object}
        physics: {type: object}
        protocol: {type: [object, string], description: "overrides, or the name of a preset (paper)"}
        execution: {type: object}
        analysis: {type: object}
  benchmark:
    description: >-
      Optional, with variants: compare every variant (a protocol) with the reference case by
      case, against the round-off floor of its twin, on the chosen and then the held-out seeds
      (forcechains.bench.speed, speed against error)
    type: object
    additionalProperties: false
    required: [reference, twin]
    properties:
      reference: {type: string, description: name of the variant that is the reference}
      twin: {type: string,
             description: "name of the reference's round-off twin: the reference with only the neighbour skin changed (another force summation order); its distances to the reference are the floor"}
      viscous_reference:
        type: string
        description: "optional: name of the reference with viscous drag instead of Langevin; speed-ups over it count no gain that is only a cheaper thermostat"
      choose_seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
        description: "seeds on which the protocol is chosen (a subset of seeds; absent: all of seeds)"
      confirm_seeds:
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 0}
        description: "held-out seeds on which the choice is confirmed (a subset of seeds, disjoint from choose_seeds; absent or empty: no confirmation)"
  study:
    description: "with variants: the name of the combined dataset and figure, and the figure's x axis"
    type: object
    additionalProperties: false
    required: [name, x]
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9_-]+$", description: output name of the study}
      x: {enum: [variant, n_grains], description: "x axis of the study figure"}
  docs:
    description: >-
      The summary of this config's results that the docs target writes (snakemake ... docs,
      workflow/rules/docs.smk) under results/docs/<stem>/ and make docs copies into docs/results:
      its tables, and copies of the claims and figures it quotes
    type: object
    additionalProperties: false
    default: {}
    properties:
      summary:
        enum: [auto, sweep, indenter, size, stages, robustness, none]
        default: auto
        description: "which summary: auto (sweep for a config without variants, none for one with variants), sweep (a config without variants: cases, N_F per group, the readings' effect, claims, claims matrix, figures), indenter (variants plate and points, paired), size (the first variant against the second, unpaired: two sizes), stages (variants model, load_at_t0 and snapshot_stop, paired), robustness (every variant's claims and N_F against the first's, the whole claims matrix), none (a study config without a summary)"
      stem:
        type: string
        pattern: "^[A-Za-z0-9_-]+$"
        default: default_run
        description: "name of the summary's directory (results/docs/<stem>/) and main file (<stem>.md)"
      run_time:
        type: string
        description: "optional (sweep, robustness): the wall-time record of the run (python -m forcechains.bench timed_run, JSON), relative to the repository, quoted in the summary"
