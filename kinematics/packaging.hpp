#pragma once
// The wheel and the links as solids (docs/model.md "Packaging"): the space the rim leaves the
// upright and the links inside it, and the least distance between two links, at every step of
// a sweep. The checks read the sweep's position columns (SweepOptions::positions with the
// columns() below), so they need nothing of the solver.
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kinematics/types.hpp"

namespace hardpoint {

struct Model;
struct ChannelLayout;
struct SweepResult;

// The model file's `packaging:` (the rim's width and offset are the wheel's: WheelSpec).
struct PackagingSpec {
  bool present = false;
  double rim_clearance = 10;  // mm: the upright's points and the links inside the rim, this far
  double link_distance = 0;   // mm between the centre lines of two links without a common joint; 0: none
};

// The least distance between the segments a0-a1 and b0-b1 (either may be a point).
double segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

// The space a rim leaves inside it: the barrel of `radius` about the spin axis through `centre`
// (`axis` unit, outward), from its inner edge at `inner` (mm along the axis from the wheel
// centre plane, negative) out to the mounting face at `face` (the offset, positive outboard).
struct Rim {
  Vec3 centre = Vec3::Zero(), axis = Vec3::UnitY();
  double radius = 0, inner = 0, face = 0;
};
// How far the segment p0-p1 (or a point, p0 = p1) reaches beyond that space less `clearance`
// (<= 0: it stays inside): beyond the mounting face, or, where it lies axially inside the rim
// (inboard of the face and outboard of the inner edge less the clearance), beyond the radius.
// Inboard of the rim the segment is free.
double rim_excess(const Rim& rim, double clearance, const Vec3& p0, const Vec3& p1);

// One check beyond its limit: which parts, at which step, by how much.
struct PackagingViolation {
  Corner corner{};
  std::string parts;                // "UPRI_TiePnt and the rim", "CHAS_TiePnt-UPRI_TiePnt and CHAS_LowFor-UPRI_LowPnt"
  std::optional<std::size_t> step;  // row of the sweep; none: at every step (a point the wheel carries)
  double by = 0;                    // mm beyond the limit
};

// The checks of a model with a packaging section, per corner: every point of the upright and
// every link (a drawn segment between two bodies) inside the rim, and every two links that
// share no point at least link_distance apart. Built from a model's layout; any model of the
// same layout (a design of a study) is checked with it.
class Packaging {
 public:
  explicit Packaging(const Model& model);
  bool empty() const { return corners_.empty(); }
  bool checks_links() const { return spec_.link_distance > 0; }
  const PackagingSpec& spec() const { return spec_; }
  // The position columns the checks read ("UPRI_LowPnt_fl_x", ...), for SweepOptions::columns,
  // and their indices in a layout (std::invalid_argument for one it lacks).
  const std::vector<std::string>& columns() const { return columns_; }
  std::vector<std::size_t> locate(const ChannelLayout& layout) const;

  // The largest excess (mm, <= 0: kept) of the rim checks and of the link distances over every
  // step and corner of a sweep of `model`; -infinity for a check not made. `at`: locate().
  struct Excess {
    double rim = -std::numeric_limits<double>::infinity(), links = -std::numeric_limits<double>::infinity();
  };
  Excess excess(const Model& model, const SweepResult& r, std::span<const std::size_t> at) const;
  // Each part or pair beyond its limit, at its worst step.
  std::vector<PackagingViolation> violations(const Model& model, const SweepResult& r) const;

 private:
  struct Link {
    Point a, b;
  };
  struct CornerChecks {
    Corner corner;
    std::vector<Point> upright;  // every point of the upright
    std::vector<Link> links;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;  // links sharing no point
    std::vector<Point> read;     // the points read per step: three that span the upright first
    std::size_t first_column = 0;  // of its read points in columns()
  };
  // Calls f(kind, corner checks, index, excess, step) for every check of every corner at every
  // step it applies to: kind 0 an upright point and the rim, 1 a link and the rim, 2 a pair.
  template <class F>
  void each(const Model& model, const SweepResult& r, std::span<const std::size_t> at, F&& f) const;

  PackagingSpec spec_;
  std::vector<CornerChecks> corners_;
  std::vector<std::string> columns_;
};

}  // namespace hardpoint
