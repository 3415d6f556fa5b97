# GT3 baseline of the thesis's case study (Appendix C, Figure 79; Table 13 for the vehicle).
# Left side given, right side mirrored (y -> -y). mm, degrees, ISO 8855 axes with the origin
# at the front axle on the ground.
name: GT3 baseline (thesis Appendix C)
vehicle:
  mass: 1420                  # kg (Table 13)
  front_mass_fraction: 0.46   # Table 13
  cg_height: 388              # mm (Table 13)
  # The thesis gives no torque split. Assumed: rear-wheel drive, and a 60 % front brake
  # torque share, a typical GT3 brake balance. Only the anti-dive/lift/squat channels use them.
  brake_front_fraction: 0.60
  drive_front_fraction: 0.0
front:
  hardpoints:
    CHAS_LowFor: [137.456, 416.950, 110.042]
    CHAS_LowAft: [-249.314, 415.522, 146.651]
    CHAS_UppFor: [82.217, 553.218, 452.594]
    CHAS_UppAft: [-120.324, 560.309, 365.183]
    UPRI_LowPnt: [-1.973, 820.133, 145.399]
    UPRI_UppPnt: [-66.624, 752.534, 445.662]
    CHAS_TiePnt: [64.998, 472.384, 240.045]
    UPRI_TiePnt: [110.913, 786.942, 287.943]
    NSMA_AttPnt: [-23.454, 716.320, 207.556]
    CHAS_AttPnt: [-35.285, 520.874, 496.428]
  wheel:
    half_track: 868.517
    longitudinal_offset: 0.0
    lateral_offset: 0.0
    vertical_offset: 0.0
    static_camber: 0.0
    static_toe: 0.0
    rim_diameter: 457.2
    tire_diameter: 663.0
    tire_width: 300.0
    rim_width: 317.5          # 12.5 in x 18 in; the thesis gives no rim width or offset: assumed,
    rim_offset: 20.0          # as for the rear (docs/model.md, "Packaging")
  steering:
    type: rack
    c_factor: 60.4            # mm of rack per steering-wheel revolution ("Steering Ratio" in Figure 79)
rear:
  hardpoints:
    CHAS_LowFor: [-2454.305, 437.806, 194.573]
    CHAS_LowAft: [-2827.300, 431.400, 125.552]
    CHAS_UppFor: [-2451.692, 546.461, 389.424]
    CHAS_UppAft: [-2761.554, 541.538, 445.610]
    UPRI_LowPnt: [-2573.089, 792.640, 183.284]
    UPRI_UppPnt: [-2592.375, 768.562, 454.090]
    CHAS_TiePnt: [-2816.500, 435.000, 248.852]
    UPRI_TiePnt: [-2780.000, 810.131, 270.854]
    NSMA_AttPnt: [-2562.000, 707.000, 222.352]
    CHAS_AttPnt: [-2636.998, 505.822, 661.113]
  wheel:
    half_track: 847.043
    longitudinal_offset: -2630.0
    lateral_offset: 0.0
    vertical_offset: 0.0
    static_camber: 0.0
    static_toe: 0.0
    rim_diameter: 457.2
    tire_diameter: 690.6
    tire_width: 310.0
    rim_width: 330.2          # 13 in x 18 in
    rim_offset: 20.0          # mm: the mounting face outboard of the rim's centre plane (ET)
  steering:
    type: fixed               # toe link to a fixed chassis point
packaging:                    # the wheel and the links as solids (docs/model.md, "Packaging")
  rim_clearance: 10           # mm: every upright point and link inside the rim's barrel and inboard of its face
  link_distance: 15           # mm between the centre lines of links without a common joint
