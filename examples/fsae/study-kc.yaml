# The FSAE car (model.yaml, with its bushings and tyres) with a limit on its lateral force
# compliance steer from the K&C rig: the front wheels may steer at most 0.15 deg per kN of
# cornering force at the contact patch (the baseline toes out by 0.19 deg/kN), while the bump
# steer of the front stays small. The design variables are the front tie rod's two ends.
# Made-up limits and regions; docs/study.md ("K&C channels") documents the `kc` evaluation.
name: FSAE lateral compliance steer
model: model.yaml
include_baseline: true

design:
  - {point: CHAS_TiePnt, axle: front, box: [[30, 230, 130], [90, 230, 190]]}
  - {point: UPRI_TiePnt, axle: front, sphere: {centre: [60, 555, 170], radius: 25}}

evaluations:
  heave: {motion: heave, range: [-25, 25, 5]}
  rig: {kc: {lateral: 500}}    # the K&C rig's summary, 500 N either side: here only its lateral event runs

objectives:
  - {name: bump_steer_front, evaluation: heave, channel: toe_fl, target: {static: 0}, scaling: 10}
  - {name: lateral_steer_front, evaluation: rig, channel: kc_lateral_steer_fl, target: 0, scaling: 1}

constraints:
  - {name: lateral_steer_limit, evaluation: rig, channel: kc_lateral_steer_fl, min: -0.15, max: 0.15, scale: 0.01}

ga:
  population: 24
  generations: 15
  selection: {type: tournament, size: 12, tournament: 2}
  replacement: {type: elitist, size: 4}
  crossover: {type: blx_voluminal, alpha: 0.5}
  mutation: {type: gaussian, rate: 0.2, sigma: 3}
  seed: 1
  threads: 2
