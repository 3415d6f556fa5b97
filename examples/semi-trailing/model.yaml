# A rear-wheel-drive road car of the 1980s kind (made-up but typical numbers): MacPherson struts
# at the front, semi-trailing arms at the rear. Left side given, right side mirrored (y -> -y).
# mm, degrees, ISO 8855 axes, origin at the front axle on the ground. 195/65 R14 tyres: 608 mm
# diameter on a 355.6 mm rim. Each rear arm turns about the chassis axis through its two pivots,
# the outer one ahead of the inner one (the axis swept 19 deg from the car's Y axis in plan
# view) and higher (3 deg in the rear view): the wheel gains negative camber as it rises, the
# front-view instant centre lies where the axis meets the wheel's front-view plane (docs/model.md,
# "semi_trailing_arm").
name: Semi-trailing arm road car
vehicle:
  mass: 1200
  front_mass_fraction: 0.52
  cg_height: 500
  brake_front_fraction: 0.70
  drive_front_fraction: 0.0
front:
  type: macpherson
  hardpoints:
    CHAS_LowFor: [50.0, 370.0, 190.0]     # lower arm, front pivot
    CHAS_LowAft: [-300.0, 380.0, 200.0]   # lower arm, rear pivot
    UPRI_LowPnt: [0.0, 700.0, 150.0]      # lower ball joint
    CHAS_TiePnt: [-140.0, 360.0, 255.0]   # inner tie-rod joint, on the rack behind the axle
    UPRI_TiePnt: [-140.0, 690.0, 230.0]   # outer tie-rod joint
    UPRI_StrPnt: [-10.0, 620.0, 400.0]    # strut tube, lower mount on the upright
    CHAS_StrPnt: [-30.0, 560.0, 750.0]    # strut top mount
  wheel:
    half_track: 705
    rim_diameter: 355.6
    tire_diameter: 608
    tire_width: 195
  steering:
    type: rack
    c_factor: 50
  spring_rate: 25
rear:
  type: semi_trailing_arm
  hardpoints:
    CHAS_ArmFor: [-2250.0, 560.0, 310.0]  # outer pivot, the front one
    CHAS_ArmAft: [-2370.0, 210.0, 290.0]  # inner pivot, behind it
    NSMA_AttPnt: [-2450.0, 520.0, 240.0]  # coil-over, lower end on the arm
    CHAS_AttPnt: [-2460.0, 500.0, 540.0]  # coil-over, chassis end
  wheel:
    half_track: 710
    longitudinal_offset: -2565
    rim_diameter: 355.6
    tire_diameter: 608
    tire_width: 195
  steering:
    type: fixed
  spring_rate: 30
  # Compliance for the K&C rig (docs/model.md, "Compliance"): rubber pivot bushings, each with
  # its x axis along the pivot axis (soft there and in torsion, stiff radially), and the tyre.
  tire: {vertical_stiffness: 220, lateral_stiffness: 150}
  bushings:
    CHAS_ArmFor: {stiffness: [800, 4000, 4000], rotational: [5, 60, 60], x_axis: [-120, -350, -20], z_axis: [0, -20, 350]}
    CHAS_ArmAft: {stiffness: [800, 4000, 4000], rotational: [5, 60, 60], x_axis: [-120, -350, -20], z_axis: [0, -20, 350]}
