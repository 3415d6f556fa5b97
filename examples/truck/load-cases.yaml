# Load cases for `hardpoint forces examples/truck/model.yaml --case examples/truck/load-cases.yaml`
# (docs/forces.md): per corner the road's load on the tyre, ground frame (ISO 8855: X forward,
# Y left, Z up), N and N*m at the contact patch; wheel_centre: a force at the wheel centre. The
# rear is a solid axle: rl and rr are its wheels. Made-up but plausible numbers for the 2600 kg
# truck (static: front 7000 N, rear 5700 N per wheel).
cases:
  braking:          # 0.8 G, 65 % front, outboard brakes
    fl: {Fx: -6600, Fz: 9200}
    fr: {Fx: -6600, Fz: 9200}
    rl: {Fx: -3600, Fz: 4500}
    rr: {Fx: -3600, Fz: 4500}
  left_turn:        # 0.7 G, the right side outside
    fl: {Fy: 2300, Fz: 4100}
    fr: {Fy: 7000, Fz: 9900}
    rl: {Fy: 1900, Fz: 3300}
    rr: {Fy: 5900, Fz: 8100}
  traction:         # 0.4 G, rear-wheel drive through the axle
    fl: {Fz: 6200}
    fr: {Fz: 6200}
    rl: {Fx: 5100, Fz: 6500}
    rr: {Fx: 5100, Fz: 6500}
