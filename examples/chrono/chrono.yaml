# Chrono's generic DoubleWishbone.json (BSD-3, tests/io/data/chrono) on both axles, imported with
#   hardpoint import tests/io/data/chrono/hardpoint_vehicle.json --tire tests/io/data/chrono/hardpoint_tire.json \
#       --template examples/gt3/gt3.yaml -o examples/chrono/chrono.yaml
# (vehicle data and rim from the GT3 model; numbers rounded to 6 decimals). docs/import.md.
name: Test vehicle - Double Wishbone
vehicle:
  mass: 1420
  front_mass_fraction: 0.46
  cg_height: 388
  brake_front_fraction: 0.6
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
    half_track: 1100
    longitudinal_offset: 0
    lateral_offset: 0
    vertical_offset: 0
    static_camber: 0
    static_toe: 0
    rim_diameter: 457.2
    tire_diameter: 620
    tire_width: 220
  steering:
    type: rack
    c_factor: 62.831853
rear:
  hardpoints:
    CHAS_LowFor: [-2261, 479, 130]
    CHAS_LowAft: [-2739, 539, 136]
    CHAS_UppFor: [-2300, 539, 579]
    CHAS_UppAft: [-2799, 587, 585]
    UPRI_LowPnt: [-2500, 898, 71]
    UPRI_UppPnt: [-2548, 808, 579]
    CHAS_TiePnt: [-2739, 479, 310]
    UPRI_TiePnt: [-2680, 898, 310]
    NSMA_AttPnt: [-2500, 718, 130]
    CHAS_AttPnt: [-2524, 659, 430]
  wheel:
    half_track: 1100
    longitudinal_offset: -2500
    lateral_offset: 0
    vertical_offset: 0
    static_camber: 0
    static_toe: 0
    rim_diameter: 457.2
    tire_diameter: 620
    tire_width: 220
  steering:
    type: fixed
