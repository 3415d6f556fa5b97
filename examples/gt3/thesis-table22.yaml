# The thesis's optimized GT3 design (Table 22): the baseline (gt3.yaml) with the eight varied
# points of each axle as Table 22 gives them (0.1 mm; its names CHAS_lower_aft_l ... are
# CHAS_LowAft ...). The coil-over points, the wheels, the steering and the packaging section
# are the baseline's. docs/study.md ("The constrained case study") lists its violations.
name: GT3 thesis optimized design (Table 22)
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
    CHAS_LowFor: [143.3, 222.9, 82.3]
    CHAS_LowAft: [-250.9, 455.3, 136.9]
    CHAS_UppFor: [100.5, 366.3, 256.3]
    CHAS_UppAft: [-120.3, 417.2, 270.4]
    UPRI_LowPnt: [-11.8, 790.9, 210.5]
    UPRI_UppPnt: [-60.4, 705.9, 475.4]
    CHAS_TiePnt: [-195.9, 374.2, 163.6]
    UPRI_TiePnt: [-170.5, 676.5, 297.6]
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
    CHAS_LowFor: [-2443.7, 374.6, 193.0]
    CHAS_LowAft: [-2837.6, 343.1, 110.8]
    CHAS_UppFor: [-2427.8, 432.5, 328.0]
    CHAS_UppAft: [-2809.8, 431.2, 367.1]
    UPRI_LowPnt: [-2598.0, 803.9, 207.6]
    UPRI_UppPnt: [-2556.7, 747.2, 480.9]
    CHAS_TiePnt: [-2720.0, 308.0, 178.9]
    UPRI_TiePnt: [-2688.0, 714.1, 242.3]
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
