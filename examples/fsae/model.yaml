# A Formula SAE car (made-up but typical numbers, not a real car): push rods to rockers at
# the front, pull rods to rockers at the rear (a separate damper there), a U-bar on each axle
# (front: on the rockers, rear: on the lower A-arms). Left side given, right side mirrored
# (y -> -y). mm, degrees, ISO 8855 axes, origin at the front axle on the ground. Front and
# rear track 1200 / 1180 mm, wheelbase 1550 mm, 13-inch wheels (20.5x7.0-13 tyres, 255 mm
# loaded radius). docs/model.md describes every point.
name: FSAE push/pull rod car
vehicle:
  mass: 300                    # kg, with the driver
  front_mass_fraction: 0.47
  cg_height: 290
  brake_front_fraction: 0.65
  drive_front_fraction: 0.0    # rear-wheel drive
front:
  spring_rate: 35.0            # N/mm (200 lb/in)
  # Compliance, for the K&C rig (hardpoint kc, docs/model.md): the tyre, and the chassis tabs
  # of the wishbones and tie rod (N/mm along x, y, z); the kinematics takes them as rigid.
  tire: {vertical_stiffness: 110, lateral_stiffness: 90}
  bushings:
    CHAS_LowFor: {stiffness: [6000, 4000, 6000]}
    CHAS_LowAft: {stiffness: [6000, 4000, 6000]}
    CHAS_UppFor: {stiffness: [6000, 3000, 6000]}
    CHAS_UppAft: {stiffness: [6000, 3000, 6000]}
    CHAS_TiePnt: {stiffness: [8000, 2500, 8000]}
  actuation:
    type: push_rod             # rod from the lower A-arm up to the rocker
  anti_roll_bar:
    type: u_bar
    on: rocker
    stiffness: 2.0             # N m/deg of twist
  hardpoints:
    CHAS_LowFor: [120.0, 220.0, 125.0]
    CHAS_LowAft: [-120.0, 230.0, 125.0]
    CHAS_UppFor: [110.0, 260.0, 300.0]
    CHAS_UppAft: [-110.0, 270.0, 295.0]
    UPRI_LowPnt: [0.0, 560.0, 130.0]
    UPRI_UppPnt: [-10.0, 535.0, 330.0]
    CHAS_TiePnt: [60.0, 230.0, 160.0]     # on the rack, ahead of the axle
    UPRI_TiePnt: [60.0, 555.0, 170.0]
    LOWA_RodPnt: [0.0, 530.0, 140.0]      # push rod, outer end on the lower A-arm
    CHAS_RocAx1: [20.0, 220.0, 400.0]     # rocker axis (along x)
    CHAS_RocAx2: [-20.0, 220.0, 400.0]
    ROCK_RodPnt: [0.0, 250.0, 460.0]      # push rod, inner end on the rocker
    ROCK_SprPnt: [0.0, 170.0, 450.0]      # coil-over on the rocker...
    CHAS_SprPnt: [0.0, 10.0, 420.0]       # ...to the chassis (across the car)
    CHAS_BarPnt: [-70.0, 160.0, 330.0]    # bar tube bearing; the tube runs across to the right's
    BARA_LnkPnt: [0.0, 160.0, 330.0]      # bar arm end (70 mm lever)
    ROCK_BarPnt: [0.0, 160.0, 400.0]      # drop link, upper end on the rocker
  wheel:
    half_track: 600
    rim_diameter: 330.2
    tire_diameter: 510
    tire_width: 178
    static_camber: -1.0
  steering:
    type: rack
    c_factor: 90
rear:
  spring_rate: 43.8            # N/mm (250 lb/in)
  tire: {vertical_stiffness: 110, lateral_stiffness: 90}
  bushings:
    CHAS_LowFor: {stiffness: [6000, 4000, 6000]}
    CHAS_LowAft: {stiffness: [6000, 4000, 6000]}
    CHAS_UppFor: {stiffness: [6000, 3000, 6000]}
    CHAS_UppAft: {stiffness: [6000, 3000, 6000]}
    CHAS_TiePnt: {stiffness: [8000, 2500, 8000]}
  actuation:
    type: pull_rod             # rod from the upper A-arm down to the rocker
  anti_roll_bar:
    type: u_bar
    on: lower_arm
    stiffness: 1.5
  hardpoints:
    CHAS_LowFor: [-1430.0, 250.0, 115.0]
    CHAS_LowAft: [-1650.0, 250.0, 115.0]
    CHAS_UppFor: [-1440.0, 270.0, 290.0]
    CHAS_UppAft: [-1640.0, 270.0, 290.0]
    UPRI_LowPnt: [-1550.0, 550.0, 125.0]
    UPRI_UppPnt: [-1560.0, 530.0, 320.0]
    CHAS_TiePnt: [-1640.0, 255.0, 140.0]  # toe link
    UPRI_TiePnt: [-1620.0, 545.0, 150.0]
    UPPA_RodPnt: [-1555.0, 500.0, 315.0]  # pull rod, outer end on the upper A-arm
    CHAS_RocAx1: [-1530.0, 282.0, 130.0]  # rocker axis (along x)
    CHAS_RocAx2: [-1570.0, 282.0, 130.0]
    ROCK_RodPnt: [-1550.0, 265.0, 155.0]  # pull rod, inner end on the rocker
    ROCK_SprPnt: [-1550.0, 282.0, 85.0]  # spring on the rocker...
    CHAS_SprPnt: [-1550.0, 90.0, 85.0]   # ...to the chassis
    ROCK_DmpPnt: [-1550.0, 262.0, 95.0]  # a separate damper
    CHAS_DmpPnt: [-1550.0, 80.0, 120.0]
    CHAS_BarPnt: [-1650.0, 380.0, 160.0]  # bar tube bearing
    BARA_LnkPnt: [-1570.0, 380.0, 160.0]  # bar arm end (80 mm lever)
    LOWA_BarPnt: [-1570.0, 380.0, 119.5]  # drop link, lower end on the lower A-arm
  wheel:
    half_track: 590
    longitudinal_offset: -1550
    rim_diameter: 330.2
    tire_diameter: 510
    tire_width: 178
    static_camber: -1.0
  steering:
    type: fixed
