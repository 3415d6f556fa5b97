# A truck's front double A-arm steered by a Pitman arm and an idler arm (recirculating-ball box):
# the HMMWV's front suspension and Pitman-arm steering of Chrono's vehicle data
# (data/vehicle/hmmwv: HMMWV_DoubleWishboneFront.json, HMMWV_PitmanArm.json; BSD-3), converted to
# mm with the steering subsystem placed so that its tie-rod points are the suspension's
# (x -445 mm, z +19 mm from the axle). The coil-over is on the upright here (Chrono's sits on the
# lower arm), the box ratio (16) and the vehicle data are assumed. docs/model.md, "Pitman-arm steering".
name: HMMWV-like front, Pitman arm
vehicle:
  mass: 2700
  front_mass_fraction: 0.55
  cg_height: 700
  brake_front_fraction: 0.6
  drive_front_fraction: 0.5
  wheelbase: 3300
front:
  hardpoints:
    CHAS_LowFor: [223, 307, 0]
    CHAS_LowAft: [-223, 307, 0]
    CHAS_UppFor: [-48, 446, 245]
    CHAS_UppAft: [-268, 478, 196]
    UPRI_LowPnt: [-36, 787, -118]
    UPRI_UppPnt: [-53, 716, 215]
    CHAS_TiePnt: [-250, 448, 54]     # on the steering link (pitman_arm below)
    UPRI_TiePnt: [-176, 821, -16]
    NSMA_AttPnt: [0, 690, -80]
    CHAS_AttPnt: [0, 560, 323]
  wheel:
    half_track: 910
    longitudinal_offset: -40  # the spindle 40 mm behind the axle line
    vertical_offset: -493
    rim_diameter: 419
    tire_diameter: 935
    tire_width: 318
  steering:
    type: pitman_arm
    box_ratio: 16            # steering-wheel deg per Pitman-arm deg
    hardpoints:              # the axle's one linkage, both sides (not mirrored)
      CHAS_PitAx1: [-445, 249, 19]    # the box's output shaft: the Pitman arm's axis
      CHAS_PitAx2: [-445, 249, 119]
      PITM_LnkPnt: [-316, 249, 19]    # the Pitman arm's end: universal joint to the steering link
      CHAS_IdlAx1: [-445, -325, 19]   # the idler arm's axis
      CHAS_IdlAx2: [-445, -325, 119]
      IDLR_LnkPnt: [-316, -325, 19]   # the idler arm's end: ball joint on the steering link
