# A short study on the imported Chrono car (docs/import.md, worked example): less bump steer and
# a front roll centre nearer 60 mm, moving the front tie-rod and lower-arm chassis points.
name: Chrono car bump steer
model: chrono.yaml
include_baseline: true

design:
  - {point: CHAS_TiePnt, axle: front, box: [[-259, 459, 280], [-219, 499, 340]]}
  - {point: UPRI_TiePnt, axle: front, sphere: {centre: [-180, 898, 310], radius: 20}}
  - {point: CHAS_LowFor, axle: front, box: [[229, 469, 110], [249, 489, 170]]}
  - {point: CHAS_LowAft, axle: front, box: [[-249, 529, 116], [-229, 549, 176]]}

evaluations:
  heave: {motion: heave, range: [-50, 50, 5]}

objectives:
  - {name: bump_steer_fl, evaluation: heave, channel: toe_fl, target: 0, scaling: 200}
  - {name: rc_z_front, evaluation: heave, channel: roll_centre_z_front, target: 60, scaling: 0.1}

ga:
  population: 60
  generations: 40
  selection: {type: ranked, ranks: 1}
  replacement: {type: steady_state, size: 30}
  crossover: {type: blx_voluminal, alpha: 2}
  mutation: {type: gaussian, rate: 0.05, sigma: 2}
  seed: 1
  threads: 2
