# Load cases for `hardpoint forces examples/gt3/gt3.yaml --case examples/gt3/load-cases.yaml`
# (docs/forces.md): per case, every corner's load from the road on the tyre, ground frame (ISO
# 8855: X forward, Y left, Z up), N and N*m at the contact patch; wheel_centre: a force at the
# wheel centre (traction through the driveshaft). Made-up but plausible numbers for the GT3 car.
cases:
  braking:          # 1.4 G with outboard brakes, 60 % front
    fl: {Fx: -5700, Fz: 5300}
    fr: {Fx: -5700, Fz: 5300}
    rl: {Fx: -3800, Fz: 2900}
    rr: {Fx: -3800, Fz: 2900}
  left_turn:        # 1.6 G, the right side outside
    fl: {Fy: 2400, Fz: 1500, Mz: 60}
    fr: {Fy: 7900, Fz: 4900, Mz: 180}
    rl: {Fy: 3500, Fz: 2200, Mz: 80}
    rr: {Fy: 8600, Fz: 5400, Mz: 200}
  traction:         # 0.5 G out of a corner, rear-wheel drive
    fl: {Fz: 2800}
    fr: {Fz: 3600}
    rl: {Fz: 4100, wheel_centre: {Fx: 3500}}
    rr: {Fz: 4500, wheel_centre: {Fx: 3500}}
