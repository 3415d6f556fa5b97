# The GT3 case study (case-study.yaml: the same design space, motions and 20 objectives) with
# the limits an engineer would state for this car (issue 21), and the model's packaging
# (gt3.yaml's packaging section: every upright point and link 10 mm inside the rim, links 15 mm
# apart) as hard constraints. docs/study.md ("The constrained case study") explains each limit
# and lists the thesis's Table 22 design's violations under them.
name: GT3 case study, constrained
model: gt3.yaml
include_baseline: true

design:   # symmetric: the left point varies, the right one mirrors it; hard boundaries
  # Front (Tables 15-16). The thesis's CHAS_TiePnt box has a fixed y (472.4).
  - {point: CHAS_TiePnt, axle: front, box: [[-215.0, 472.4, 110.0], [-105.0, 472.4, 310.0]]}
  - {point: CHAS_LowFor, axle: front, box: [[137.4, 216.9, 80.0], [157.4, 516.9, 210.0]]}
  - {point: CHAS_LowAft, axle: front, box: [[-269.3, 215.5, 86.6], [-249.3, 515.5, 246.6]]}
  - {point: CHAS_UppFor, axle: front, box: [[82.2, 373.2, 152.5], [42.2, 653.2, 552.5]]}
  - {point: CHAS_UppAft, axle: front, box: [[-140.3, 360.3, 115.1], [-120.3, 660.3, 465.1]]}
  - {point: UPRI_UppPnt, axle: front, sphere: {centre: [0, 650, 350], radius: 150}}
  - {point: UPRI_LowPnt, axle: front, sphere: {centre: [0, 700, 275], radius: 150}}
  - {point: UPRI_TiePnt, axle: front, sphere: {centre: [-200, 700, 300], radius: 100}}
  # The coil-over's mounts (not in the thesis's design space): an engineer who moves the arms
  # moves them too, or the arms cross it (docs/study.md). 50 mm about the baseline's.
  - {point: NSMA_AttPnt, axle: front, sphere: {centre: [-23.454, 716.320, 207.556], radius: 50}}
  - {point: CHAS_AttPnt, axle: front, sphere: {centre: [-35.285, 520.874, 496.428], radius: 50}}
  # Rear (Tables 17-18).
  - {point: CHAS_TiePnt, axle: rear, box: [[-2770, 235, 100], [-2920, 485, 300]]}
  - {point: CHAS_LowFor, axle: rear, box: [[-2474.3, 237.8, 94.0], [-2454.3, 537.8, 294.5]]}
  - {point: CHAS_LowAft, axle: rear, box: [[-2850, 280, 75], [-2830, 480, 175]]}
  - {point: CHAS_UppFor, axle: rear, box: [[-2450, 345, 240], [-2400, 495, 440]]}
  - {point: CHAS_UppAft, axle: rear, box: [[-2810, 340, 250], [-2760, 590.5, 500]]}
  - {point: UPRI_UppPnt, axle: rear, sphere: {centre: [-2630, 750, 400], radius: 150}}
  - {point: UPRI_LowPnt, axle: rear, sphere: {centre: [-2630, 800, 230], radius: 100}}
  - {point: UPRI_TiePnt, axle: rear, sphere: {centre: [-2780, 850, 250], radius: 100}}
  - {point: NSMA_AttPnt, axle: rear, sphere: {centre: [-2562.000, 707.000, 222.352], radius: 50}}
  - {point: CHAS_AttPnt, axle: rear, sphere: {centre: [-2636.998, 505.822, 661.113], radius: 50}}

evaluations:   # section 5.7: heave +-50 mm, roll +-1.5 deg about y = 0 on the ground, pitch +-1 deg, steering +-270 deg
  heave: {motion: heave, range: [-50, 50, 5]}
  roll: {motion: roll, range: [-1.5, 1.5, 0.25]}
  pitch: {motion: pitch, range: [-1, 1, 0.25]}
  steering: {motion: steer, range: [-270, 270, 10]}

objectives:
  # Heave (5.7.1)
  - {name: heave_rc_z_front, evaluation: heave, channel: roll_centre_z_front, target: 55, scaling: 0.1}
  - {name: heave_rc_z_rear, evaluation: heave, channel: roll_centre_z_rear, target: 85, scaling: 0.1}
  # 10 mm, weighted most near static; the falloff width (25 mm, half the travel) is our choice.
  - {name: heave_scrub_fl, evaluation: heave, channel: scrub_radius_fl, target: 10, weight: {falloff: 25}, scaling: 0.2}
  - {name: heave_scrub_rl, evaluation: heave, channel: scrub_radius_rl, target: 0, scaling: 0.1}
  - {name: heave_toe_fl, evaluation: heave, channel: toe_fl, target: 0, scaling: 200}
  - {name: heave_toe_rl, evaluation: heave, channel: toe_rl, target: 0, scaling: 200}
  - {name: heave_wheelbase, evaluation: heave, channel: wheelbase_left, target: {static: 0}, scaling: 0.1}
  # Pitch (5.7.3)
  - {name: pitch_anti_dive_fl, evaluation: pitch, channel: anti_dive_fl, target: 30, scaling: 0.1}
  - {name: pitch_anti_lift_rl, evaluation: pitch, channel: anti_lift_rl, target: {baseline_static: 0}, scaling: 0.1}
  - {name: pitch_anti_squat_rl, evaluation: pitch, channel: anti_squat_rl, target: 30, scaling: 0.1}
  - {name: pitch_wheelbase, evaluation: pitch, channel: wheelbase_left, target: {static: 0}, scaling: 0.1}
  # Roll (5.7.2)
  - {name: roll_camber_fl, evaluation: roll, channel: camber_fl, target: 0, scaling: 100}
  # Negative camber on the outside wheel: the rear left wheel is outside at negative roll.
  # Figure 71b only shows the target; chosen here: 1 deg of ground camber per deg of roll,
  # weighted most at 0.5-1 deg of roll, the angles most used on track (Figure 70).
  - name: roll_camber_rl
    evaluation: roll
    channel: camber_rl
    target: {table: [[-1.5, -1.5], [1.5, 1.5]]}
    weight: {table: [[-1.5, 0.5], [-1.0, 1.0], [-0.5, 1.0], [0.0, 0.5], [0.5, 1.0], [1.0, 1.0], [1.5, 0.5]]}
    scaling: 100
  - {name: roll_rc_y_front, evaluation: roll, channel: roll_centre_y_front, target: 0, scaling: 0.5}
  - {name: roll_rc_y_rear, evaluation: roll, channel: roll_centre_y_rear, target: 0, scaling: 0.5}
  # Steering (5.7.4): +6 deg pro-Ackerman at both ends of the rack, zero at the centre
  # (drawn by hand in the thesis; linear in between here).
  - {name: steer_ackerman, evaluation: steering, channel: ackerman_front, target: {table: [[-270, 6], [0, 0], [270, 6]]}, scaling: 100}
  - {name: steer_camber_fl, evaluation: steering, channel: camber_fl, target: {baseline: 0}, scaling: 10}
  - {name: steer_trail_fl, evaluation: steering, channel: mechanical_trail_fl, target: {baseline_static: 0}, scaling: 0.1}
  - {name: steer_ratio, evaluation: steering, channel: steering_ratio_front, target: {baseline: 0}, scaling: 1.0}
  # Section 5.7.1(b): the front roll centre never above the rear one, as a one-sided penalty
  # (not one of Table 21's 19; our addition so the requirement is enforced, not hoped for).
  - {name: heave_rc_front_below_rear, evaluation: heave, channel: roll_centre_z_front, target: {channel: roll_centre_z_rear}, penalty: above, scaling: 1}

constraints:
  # Roll centres within +-25 mm of their static targets (the objectives' 55 and 85 mm): the
  # mean of the objectives can otherwise give one up entirely (a rear roll centre at 342 mm).
  - {name: rc_z_front_static, evaluation: heave, channel: roll_centre_z_front, at: static, min: 30, max: 80, scale: 10}
  - {name: rc_z_rear_static, evaluation: heave, channel: roll_centre_z_rear, at: static, min: 60, max: 110, scale: 10}
  # Camber gain in heave at the static position, either way at most 0.05 deg/mm (2.5 deg over
  # 50 mm; the baseline: 0.037 front, 0.028 rear); bump steer at most 0.005 deg/mm (0.25 deg
  # over 50 mm; the baseline: -0.0032, -0.0020).
  - {name: camber_gain_fl, evaluation: heave, channel: camber_fl, statistic: slope, min: -0.05, max: 0.05, scale: 0.01}
  - {name: camber_gain_rl, evaluation: heave, channel: camber_rl, statistic: slope, min: -0.05, max: 0.05, scale: 0.01}
  - {name: bump_steer_fl, evaluation: heave, channel: toe_fl, statistic: slope, min: -0.005, max: 0.005, scale: 0.001}
  - {name: bump_steer_rl, evaluation: heave, channel: toe_rl, statistic: slope, min: -0.005, max: 0.005, scale: 0.001}
  # Kingpin inclination at most 15 deg at every step of heave and steering.
  - {name: kpi_fl_heave, evaluation: heave, channel: kpi_fl, max: 15}
  - {name: kpi_rl_heave, evaluation: heave, channel: kpi_rl, max: 15}
  - {name: kpi_fl_steering, evaluation: steering, channel: kpi_fl, max: 15}
  # Mechanical trail between 10 and 60 mm at the static position (the baseline: 29.3 mm).
  - {name: trail_fl_static, evaluation: heave, channel: mechanical_trail_fl, at: static, min: 10, max: 60, scale: 10}
  # The spring and damper were chosen for the baseline's motion ratio (0.769 front, 0.798
  # rear): moving the coil-over's mounts may change it by at most about 0.08 (the wheel rate by
  # about 20 %).
  - {name: motion_ratio_fl, evaluation: heave, channel: motion_ratio_fl, at: static, min: 0.69, max: 0.85, scale: 0.01}
  - {name: motion_ratio_rl, evaluation: heave, channel: motion_ratio_rl, at: static, min: 0.72, max: 0.88, scale: 0.01}

ga:   # the fast set-up of bench/study/time-to-fitness (80,000 evaluations with the polish), but
  # for the selection: binary tournaments by Deb's rules, the pairing his rules were made for.
  # The ranked selection's rank 1 is the least infeasible design alone while no design is
  # feasible (docs/study.md), and 4 seeds of 5 found none.
  # Four independent starts of 4,000 evaluations, the best continued to the 30,000: the seeds
  # end in separate basins, and the best of four starts picks the better one (docs/study.md).
  population: 100
  evaluations: 30000
  restarts: {count: 4, evaluations: 4000}
  selection: {type: tournament, size: 50, tournament: 2}
  replacement: {type: steady_state, size: 50}
  crossover: {type: blx_voluminal, alpha: 2}
  mutation: {type: gaussian, rate: 0.05, sigma: 2}
  seed: 1
  threads: 2

polish: {evaluations: 50000}   # COBYLA from the GA's best feasible design (docs/study.md, "Polish")
