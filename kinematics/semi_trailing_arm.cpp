// The semi-trailing arm: one rigid arm carrying the wheel, turning about a chassis axis through
// its two pivots CHAS_ArmFor and CHAS_ArmAft (a rotation about that axis: 5 rows), plus the tyre
// on the ground: 6 rows for the arm's 6 unknowns, one degree of freedom. No tie rod: toe and
// camber follow the arm's rotation; the pivot axis is its instant axis (docs/model.md,
// "semi_trailing_arm").
#include "kinematics/suspension.hpp"

namespace hardpoint {

namespace {

using P = Point;

constexpr TypePoint kPoints[] = {{P::CHAS_ArmFor, kChassis, "CHAS_ArmFor"},
                                 {P::CHAS_ArmAft, kChassis, "CHAS_ArmAft"},
                                 {P::NSMA_AttPnt, kUpright, "NSMA_AttPnt"},
                                 {P::CHAS_AttPnt, kChassis, "CHAS_AttPnt"}};
constexpr std::pair<P, P> kDistinct[] = {{P::CHAS_ArmFor, P::CHAS_ArmAft}, {P::NSMA_AttPnt, P::CHAS_AttPnt}};
// The arm as the triangle of its pivots and its spring seat, and the coil-over.
constexpr std::pair<P, P> kDrawn[] = {{P::CHAS_ArmFor, P::CHAS_ArmAft},
                                      {P::CHAS_ArmFor, P::NSMA_AttPnt},
                                      {P::CHAS_ArmAft, P::NSMA_AttPnt},
                                      {P::NSMA_AttPnt, P::CHAS_AttPnt}};

}  // namespace

extern const SuspensionTypeInfo kSemiTrailingArmType{
    .type = SuspensionType::SemiTrailingArm,
    .name = "semi_trailing_arm",
    .points = kPoints,
    .distinct = kDistinct,
    .off_axis = {},
    .kingpin_low = P::CHAS_ArmFor,  // not read: no steering axis
    .kingpin_high = P::CHAS_ArmAft,
    .element_moving = P::NSMA_AttPnt,
    .element_chassis = P::CHAS_AttPnt,
    .instant = {},
    .links = kDrawn,
    .element_only_spring = true,
    .upright_links = {},
    .link_axes = false,
    .pivot = std::pair{P::CHAS_ArmFor, P::CHAS_ArmAft}};

}  // namespace hardpoint
