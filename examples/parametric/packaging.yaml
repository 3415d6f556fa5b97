# Run 1 (bump steer) with a packaging brief, to show the region shapes beyond the thesis's box
# and sphere (docs/study.md, "Design regions"): the outer tie-rod joint may sit anywhere in a
# cylinder along the steering arm, but not where the brake caliper is (a keep-out sphere);
# the inner joint stays in run 1's box, less a keep-out cylinder along the rack housing.
# Coordinates in mm (ISO 8855, docs/conventions.md). The thesis has no such case: the shapes
# and their sizes are illustrative.
name: Parametric run 1 with packaging regions
model: model.yaml
include_baseline: true
design:
  - point: CHAS_TiePnt
    axle: front
    box: [[63.3, 203.0, 233.2], [73.3, 213.0, 243.2]]
    exclude:
      - {cylinder: {axis: [[63.3, 200.0, 234.0], [63.3, 216.0, 234.0]], radius: 4}}
  - point: UPRI_TiePnt
    axle: front
    cylinder: {axis: [[133.9, 715.0, 191.3], [133.9, 775.0, 191.3]], radius: 40}
    exclude:
      - {sphere: {centre: [160.0, 745.0, 215.0], radius: 22}}
evaluations:
  heave: {motion: heave, range: [-50, 50, 5]}
objectives:
  - {name: bump_steer, evaluation: heave, channel: toe_fl, target: 0}
ga:
  population: 50
  generations: 200
  selection: {type: truncation, size: 10}
  replacement: {type: generational}
  crossover: {type: blx_voluminal, alpha: 2}
  mutation: {type: gaussian, rate: 0.10, sigma: 2}
  seed: 1
  threads: 2
polish: {evaluations: 300}
