# The FSAE car of model.yaml with the springs of a modern single-seater: at the front a torsion
# bar on each rocker axis (the rocker's spring), a separate damper where the coil-over was and a
# third (heave) spring between the two rockers; at the rear the coil-over and damper of
# model.yaml and a third spring between its rockers. A third spring shortens as both wheels rise
# and keeps its length, to first order, in roll: it stiffens heave (and pitch) without adding
# roll stiffness (docs/model.md, "Third spring"). Made-up but typical numbers, not a real car.
name: FSAE car with torsion bars and third springs
vehicle:
  mass: 300                    # kg, with the driver
  front_mass_fraction: 0.47
  cg_height: 290
  brake_front_fraction: 0.65
  drive_front_fraction: 0.0    # rear-wheel drive
front:
  torsion_bar_rate: 3.0        # N m per deg of twist (the rocker angle)
  third_spring: {on: rockers, rate: 60}   # N/mm along it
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
    spring: torsion_bar        # on the rocker axis: no spring points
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
    ROCK_DmpPnt: [0.0, 170.0, 450.0]      # damper on the rocker...
    CHAS_DmpPnt: [0.0, 10.0, 420.0]       # ...to the chassis (across the car)
    ROCK_3rdPnt: [0.0, 180.0, 430.0]      # third spring, to the right rocker's mirror point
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
  third_spring: {on: rockers, rate: 50}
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
    ROCK_3rdPnt: [-1550.0, 250.0, 105.0]  # third spring, to the right rocker's mirror point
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
