#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "behaviour.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
std::vector<biaxial::Row> curve(double (*stress)(double), double end) {
  std::vector<biaxial::Row> rows;
  for (int k = 0; k * 0.001 <= end + 1e-12; ++k) {
    biaxial::Row r;
    r.axial_strain = k * 0.001;
    r.deviatoric_stress_mpa = stress(r.axial_strain);
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

TEST_CASE("curve shape: a linear rise to a peak at 5 %, then a linear fall to half of it at 15 %", "[behaviour]") {
  const auto rows = curve([](double e) { return e <= 0.05 ? 100 * e : 5 - 25 * (e - 0.05); }, 0.15);
  const biaxial::CurveShape c = biaxial::curve_shape(rows);
  CHECK_THAT(rows[c.peak].axial_strain, WithinAbs(0.05, 1e-12));
  // Over 12-15 % the stress falls from 3.25 to 2.5 MPa: its mean is 2.875, 0.575 of the peak.
  CHECK_THAT(c.residual_share, WithinRel(0.575, 1e-9));
  // Within any 1 % of strain after the peak it falls by 0.25 MPa: 5 % of the peak.
  CHECK_THAT(c.largest_drop, WithinRel(0.05, 1e-9));
}

TEST_CASE("curve shape: a snap-through is the largest drop within 1 %, and a short run has no residual",
          "[behaviour]") {
  // Peak 10 MPa at 3 %, down to 2 MPa at 3.5 %, flat after it.
  const auto rows =
      curve([](double e) { return e <= 0.03    ? e / 0.003
                                  : e <= 0.035 ? 10 - 1600 * (e - 0.03)
                                               : 2.0; }, 0.10);
  const biaxial::CurveShape c = biaxial::curve_shape(rows);
  CHECK_THAT(c.largest_drop, WithinRel(0.8, 1e-9));
  CHECK_THAT(c.drop_at_strain, WithinAbs(0.03, 1e-12));
  CHECK(c.residual_share == -1);
}

TEST_CASE("densest band: points on a 30 degree line all lie in its band, uniform points in their share",
          "[behaviour]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(0, 0.04), y(0, 0.08), along(-0.04, 0.04);
  std::vector<biaxial::Point2> disks(20000), cracks;
  for (auto& p : disks) p = {x(rng), y(rng)};
  const double a = 30 * 3.14159265358979323846 / 180;
  for (int k = 0; k < 400; ++k) {
    const double t = along(rng);
    cracks.push_back({0.02 + t * std::cos(a), 0.04 + t * std::sin(a)});
  }
  const double width = 0.002;
  const biaxial::Band band = biaxial::densest_band(cracks, disks, width);
  CHECK(band.share == 1.0);
  CHECK_THAT(band.angle_deg, WithinAbs(30, 1.0));
  // A band 2 mm wide through the centre of the 40 x 80 mm box at 30 degrees: 2 mm x 80 mm of it
  // (the box's chord at 30 degrees is 40 / cos 30 = 46.2 mm) / 3200 mm^2 = 2.9 % of uniform points.
  CHECK_THAT(band.reference_share, WithinAbs(2 * 40 / std::cos(a) / 3200, 0.004));
  // Cracks spread like the disks: their densest band (the widest chord, about vertical: 2 / 40 = 5 %
  // of them, more by chance) holds about the disks' share of the same band.
  std::vector<biaxial::Point2> spread_cracks(2000);
  for (auto& p : spread_cracks) p = {x(rng), y(rng)};
  const biaxial::Band spread = biaxial::densest_band(spread_cracks, disks, width);
  CHECK_THAT(spread.reference_share, WithinAbs(0.05, 0.01));
  CHECK(spread.share / spread.reference_share < 1.6);
}

TEST_CASE("occupied area: cells holding a centre, so a void wider than a cell is not counted", "[behaviour]") {
  std::vector<biaxial::Point2> grid;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) grid.push_back({(i + 0.5) * 1e-3, (j + 0.5) * 1e-3});
  CHECK_THAT(biaxial::occupied_area(grid, 1e-3), WithinRel(1e-4, 1e-12));
  // The same disks in two blocks 5 mm apart: the area of the material is unchanged.
  for (auto& p : grid)
    if (p.x > 5e-3) p.x += 5e-3;
  CHECK_THAT(biaxial::occupied_area(grid, 1e-3), WithinRel(1e-4, 1e-12));
}
