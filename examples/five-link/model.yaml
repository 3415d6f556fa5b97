# A road car with a five-link rear: Chrono's generic MultiLink.json (BSD-3, tests/io/data/chrono)
# at the rear and its DoubleWishbone.json in front, imported with
#   cd tests/io/data && hardpoint import chrono/hardpoint_multilink_vehicle.json --tire chrono/hardpoint_tire.json \
#       --template ../../../examples/gt3/gt3.yaml -o ../../../examples/five-link/model.yaml
# (vehicle data and rim from the GT3 model; numbers rounded to 6 decimals). The MultiLink's
# upper A-arm is two of the five links meeting at one upright point (UPRI_UppFor = UPRI_UppAft),
# its trailing link CHAS_LowFor-UPRI_LowFor, its lateral link CHAS_LowAft-UPRI_LowAft, its tie
# rod the toe link; docs/model.md, "five_link".
name: Road car with a five-link rear (Chrono generic MultiLink)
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
  spring_rate: 369.1          # N/mm: Chrono's "Spring Coefficient" (the import does not carry it)
rear:
  type: five_link
  hardpoints:
    CHAS_LowFor: [-1737, 599, 238]
    UPRI_LowFor: [-2460, 864, 154]
    CHAS_LowAft: [-2424, 338, 177]
    UPRI_LowAft: [-2431, 842, 217]
    CHAS_UppFor: [-2400, 547, 392]
    UPRI_UppFor: [-2404, 864, 461]
    CHAS_UppAft: [-2617, 508, 372]
    UPRI_UppAft: [-2404, 864, 461]
    CHAS_TiePnt: [-2717, 320, 194]
    UPRI_TiePnt: [-2604, 862, 254]
    NSMA_AttPnt: [-2279, 669, 146]
    CHAS_AttPnt: [-2279, 641, 420]
  wheel:
    half_track: 950
    longitudinal_offset: -2460
    lateral_offset: 0
    vertical_offset: 0
    static_camber: 0
    static_toe: 0
    rim_diameter: 457.2
    tire_diameter: 620
    tire_width: 220
  steering:
    type: fixed
  spring_rate: 167.1          # N/mm: Chrono's "Spring Coefficient"
  tire: {vertical_stiffness: 250, lateral_stiffness: 180}   # assumed: the K&C rig's tyre (docs/model.md, Compliance)
  bushings:                   # assumed: rubber at the links' chassis ends (Chrono's are rigid joints)
    CHAS_LowFor: {stiffness: [1500, 4000, 4000]}
    CHAS_LowAft: {stiffness: [4000, 3000, 4000]}
