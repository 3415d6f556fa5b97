// Built against an installed hardpoint (tests/consumer/run.cmake): one call into each library,
// checked against values worked out by hand, and the GT3 model file (argv[1]) read and built.
// Exit 0 when all hold.
#include <cmath>
#include <cstdio>
#include <vector>

#include "genetic/fitness.hpp"
#include "io/model_file.hpp"
#include "kinematics/channels.hpp"
#include "tire/load_transfer.hpp"

namespace {
int failures = 0;
void expect_near(const char* what, double got, double expected) {
  if (std::abs(got - expected) > 1e-9 * std::max(1.0, std::abs(expected))) {
    std::printf("%s: got %.12g, expected %.12g\n", what, got, expected);
    ++failures;
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::printf("usage: consumer examples/gt3/gt3.yaml\n");
    return 2;
  }
  // 1000 kg, half on each axle, CG 500 mm high, 1500 mm tracks, 1 G: W = 9810 N,
  // lateral transfer W * 1 * 0.5 / 1.5 = 3270 N, half of it per axle with LLTD 0.5,
  // so a front tire carries 9810 / 4 -+ 1635 = 817.5 or 4087.5 N.
  hardpoint::tire::Vehicle car{1000, 0.5, 500, 1500, 1500, 2700};
  hardpoint::tire::Manoeuvre turn;
  turn.lateral_g = 1;
  turn.lltd_front = 0.5;
  const auto loads = hardpoint::tire::steady_state_loads(car, turn);
  expect_near("lateral transfer", loads.lateral_transfer, 3270);
  expect_near("front-left load", loads.tire[0], 817.5);
  expect_near("front-right load", loads.tire[1], 4087.5);

  // Road-wheel angle from the toes (docs/channels.md): left toe -1.5 deg (turned left 1.5),
  // right toe +2.5 deg (turned left 2.5): the mean, 2 deg to the left.
  expect_near("steer angle", hardpoint::average_steer_deg(-1.5, 2.5), 2);

  // Eq. 30: a constant error of 2 on every step, weight 0.5, scaling 3 gives 2 * 0.5 * 3.
  const std::vector<double> out{3, 4, 5}, target{1, 2, 3}, weight{0.5, 0.5, 0.5};
  expect_near("objective fitness", genetic::objective_fitness(out, target, weight, 3), 3);

  // The model file: the front axle's CHAS_LowFor as gt3.yaml writes it (left side, mm), the right
  // side its mirror in y (docs/conventions.md), the total mass of its vehicle section.
  const hardpoint::Model gt3 = hardpoint::io::load_model(argv[1]);
  const hardpoint::Hardpoints& front = gt3.spec.axle(hardpoint::Axle::Front).left;
  const hardpoint::Vec3 low_for = hardpoint::at(front, "CHAS_LowFor");
  expect_near("CHAS_LowFor front x", low_for.x(), 137.456);
  expect_near("CHAS_LowFor front y", low_for.y(), 416.950);
  expect_near("CHAS_LowFor front z", low_for.z(), 110.042);
  expect_near("vehicle mass", gt3.spec.vehicle.mass, 1420);

  if (failures == 0) std::printf("consumer: installed hardpoint works\n");
  return failures == 0 ? 0 : 1;
}
