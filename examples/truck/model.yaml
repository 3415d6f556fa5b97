# A pickup truck: double wishbone front (the five-link example's front on truck wheels), and a
# solid rear axle on a four-link with a Panhard rod (docs/model.md, "solid_axle"). The four
# links are parallel in side view (upper and lower of different lengths: the pinion angle
# changes in heave), the Panhard rod runs across the car behind the axle, its chassis end on the
# left; the coil springs sit on the axle tube.
name: Pickup truck, four-link rear with a Panhard rod
vehicle:
  mass: 2600
  front_mass_fraction: 0.55
  cg_height: 750
  brake_front_fraction: 0.65
  drive_front_fraction: 0
front:
  hardpoints:
    CHAS_LowFor: [239, 479, 130]
    CHAS_LowAft: [-239, 539, 136]
    CHAS_UppFor: [200, 539, 579]
    CHAS_UppAft: [-299, 587, 585]
    UPRI_LowPnt: [0, 898, 71]
    UPRI_UppPnt: [-48, 808, 579]
    CHAS_TiePnt: [-239, 479, 310]
    UPRI_TiePnt: [-180, 898, 310]
    NSMA_AttPnt: [0, 718, 130]
    CHAS_AttPnt: [-24, 659, 430]
  wheel:
    half_track: 1000
    longitudinal_offset: 0
    lateral_offset: 0
    vertical_offset: 0
    static_camber: 0
    static_toe: 0
    rim_diameter: 431.8
    tire_diameter: 800
    tire_width: 265
  steering:
    type: rack
    c_factor: 62.831853
  spring_rate: 120
rear:
  type: solid_axle
  links: four_link            # or three_link (one upper link, given once)
  lateral: panhard            # or watt, or none (links angled in plan view locate the axle)
  hardpoints:                 # left side; the links and the spring are mirrored, the Panhard rod given once
    AXLE_LowLnk: [-3350, 520, 250]
    CHAS_LowLnk: [-2750, 520, 330]
    AXLE_UppLnk: [-3380, 430, 560]
    CHAS_UppLnk: [-2930, 430, 620]
    AXLE_SprPnt: [-3400, 600, 420]
    CHAS_SprPnt: [-3420, 590, 700]
    AXLE_PanPnt: [-3300, -650, 420]
    CHAS_PanPnt: [-3300, 600, 470]
  wheel:
    half_track: 850
    longitudinal_offset: -3400
    lateral_offset: 0
    vertical_offset: 0
    static_camber: 0
    static_toe: 0
    rim_diameter: 431.8
    tire_diameter: 800
    tire_width: 265
  spring_rate: 150
