#include <catch2/catch.hpp>
#include <random>

#include "grading.hpp"
#include "placement.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// Fujian standard sand, An et al. (2018) Table 1.
constexpr double fujian_cu = 1.543, fujian_cc = 1.014;

TEST_CASE("Table 1: the fitted grading curve has C_u = 1.543 and C_c = 1.014 exactly", "[grading]") {
  const auto g = biaxial::Grading::fit(fujian_cu, fujian_cc);
  const double d10 = g.diameter_at(0.1), d30 = g.diameter_at(0.3), d60 = g.diameter_at(0.6);
  CHECK_THAT(d60 / d10, WithinRel(fujian_cu, 1e-9));
  CHECK_THAT(d30 * d30 / (d10 * d60), WithinRel(fujian_cc, 1e-9));
  CHECK_THAT(g.diameter_at(0.0), WithinRel(g.d_min, 1e-12));
  CHECK_THAT(g.diameter_at(1.0), WithinRel(g.d_max, 1e-12));
}

TEST_CASE("Table 1: a sample of disks drawn from the grading has C_u and C_c within 1 %", "[grading]") {
  const auto g = biaxial::Grading::fit(fujian_cu, fujian_cc);
  for (int n : {800, 1000, 6000}) {
    for (std::uint64_t seed : {1u, 7u, 42u}) {
      std::mt19937_64 rng(seed);
      auto d = g.sample(n, rng);
      // Scaling changes the sizes, never the ratios.
      biaxial::scale_to_area(d, 0.0391 * 0.080, 0.82);
      const auto c = biaxial::grading_coefficients(d);
      INFO("n = " << n << ", seed = " << seed);
      CHECK_THAT(c.uniformity, WithinRel(fujian_cu, 0.01));
      CHECK_THAT(c.curvature, WithinRel(fujian_cc, 0.01));
      double area = 0;
      for (double x : d) area += 3.141592653589793 * x * x / 4;
      CHECK_THAT(area, WithinRel(0.82 * 0.0391 * 0.080, 1e-12));
    }
  }
}

TEST_CASE("passing_diameter: interpolated by cumulative area", "[grading]") {
  // Four disks of diameter 1 and one of diameter 2 (area of four): each disk's area is centred on
  // its diameter, so the cumulative midpoints are 1/16, 3/16, 5/16, 7/16 (d = 1) and 3/4 (d = 2);
  // 50 % lies a fifth of the way from 7/16 to 3/4, at d = 1.2.
  std::vector<double> d(4, 1.0);
  d.push_back(2.0);
  CHECK_THAT(biaxial::passing_diameter(d, 0.5), WithinAbs(1.2, 1e-12));
  CHECK_THAT(biaxial::passing_diameter(d, 0.0625), WithinAbs(1.0, 1e-12));
  CHECK_THROWS(biaxial::passing_diameter({}, 0.5));
}

TEST_CASE("Grading::fit rejects C_c outside the family's range", "[grading]") {
  CHECK_THROWS(biaxial::Grading::fit(1.0, 1.0));
  CHECK_THROWS(biaxial::Grading::fit(1.5, 0.9));
  CHECK_THROWS(biaxial::Grading::fit(1.5, 1.3));
}

TEST_CASE("place_disks: no two disks overlap and all lie inside the box", "[placement]") {
  const auto g = biaxial::Grading::fit(fujian_cu, fujian_cc);
  std::mt19937_64 rng(3);
  auto d = g.sample(2000, rng);
  const double w = 0.0391, h = 0.080;
  biaxial::scale_to_area(d, w * h, 0.45);
  std::vector<double> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = d[i] / 2;
  const auto p = biaxial::place_disks(r, w, h, rng);
  REQUIRE(p.size() == r.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p[i].x >= r[i]);
    CHECK(p[i].x <= w - r[i]);
    CHECK(p[i].y >= r[i]);
    CHECK(p[i].y <= h - r[i]);
  }
  std::size_t overlaps = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p[i].x - p[j].x, dy = p[i].y - p[j].y;
      if (std::sqrt(dx * dx + dy * dy) < r[i] + r[j]) ++overlaps;
    }
  CHECK(overlaps == 0);
}
