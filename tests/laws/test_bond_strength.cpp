// Eq. 12, the strain-dependent normal bond strength: the printed fit, its sign changes and poles,
// the pole policy (clamp into [floor, ceiling], |eps| held at 0.15), user coefficients, callables.
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "law_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;

namespace {
const Eq12Strength<double> eq12;

/// The pole of Eq. 12 inside (lo, hi), where raw() changes sign through infinity: bisection
/// down to adjacent doubles.
std::pair<double, double> pole(double lo, double hi) {
  const bool lo_sign = eq12.raw(lo) > 0;
  while (std::nextafter(lo, hi) < hi) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    ((eq12.raw(mid) > 0) == lo_sign ? lo : hi) = mid;
  }
  return {lo, hi};
}

bool within_clamp(double r) { return std::isfinite(r) && r >= 0.0 && r <= 2 * 10410.0; }
}  // namespace

TEST_CASE("Eq. 12: raw() reproduces the hand-evaluated table of docs/paper.md section 3 to the printed digits",
          "[eq12][rnb]") {
  // strain, R_nb (N) as printed, half a unit of the last printed digit
  const struct {
    double strain, value, half_digit;
  } table[] = {{0.0, 10410, 0.5},     {0.02, 10466.5, 0.05}, {0.05, 10671.3, 0.05}, {0.064, 9193, 0.5},
               {0.066, 798.7, 0.05},  {0.068, 14995, 0.5},   {0.08, 12221.5, 0.05}, {0.10, 12869.3, 0.05},
               {0.12, 14133.5, 0.05}, {0.13, 14829.0, 0.05}, {0.15, 17134.6, 0.05}};
  for (const auto& row : table) {
    CAPTURE(row.strain);
    CHECK_THAT(eq12.raw(row.strain), WithinAbs(row.value, row.half_digit));
    CHECK(eq12(row.strain) == eq12.raw(row.strain));  // inside [floor, ceiling]: no clamping
    CHECK(eq12(-row.strain) == eq12(row.strain));     // even in eps
  }
}

TEST_CASE("Eq. 12: raw() is negative on (0.06604, 0.06650) and (0.12413, 0.12415), positive just outside",
          "[eq12][rnb][poles]") {
  for (double e : {0.06605, 0.0662, 0.0664, 0.06649, 0.12413, 0.12414, 0.124145}) {
    CAPTURE(e);
    CHECK(eq12.raw(e) < 0);
    CHECK(eq12(e) == 0.0);  // clamped to the floor
  }
  for (double e : {0.06603, 0.06651, 0.12412, 0.12415}) {
    CAPTURE(e);
    CHECK(eq12.raw(e) > 0);
  }
}

TEST_CASE("Eq. 12: huge next to the poles near 0.06650 and 0.12413, the law gets a finite value in [floor, ceiling]",
          "[eq12][rnb][poles]") {
  for (const auto& bracket : {pole(0.06649, 0.06651), pole(0.12412, 0.124135)}) {
    const double p = bracket.first;
    CAPTURE(p);
    CHECK(std::abs(eq12.raw(bracket.first)) > 1e12);
    CHECK(std::abs(eq12.raw(bracket.second)) > 1e12);
    CHECK((eq12.raw(bracket.first) > 0) != (eq12.raw(bracket.second) > 0));
    for (double offset : {0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-4}) {
      for (double e : {p - offset, p + offset, bracket.second + offset}) {
        CAPTURE(e);
        CHECK(within_clamp(eq12(e)));
        CHECK(within_clamp(Eq12Strength<float>()(float(e))));
      }
    }
  }
  CHECK(eq12(pole(0.06649, 0.06651).second) == 2 * 10410.0);  // +huge -> the ceiling
  CHECK(eq12(pole(0.06649, 0.06651).first) == 0.0);           // -huge -> the floor
}

TEST_CASE("Eq. 12: a fit for 0 <= eps <= 0.15 only, |eps| beyond is held at 0.15", "[eq12][rnb]") {
  for (double e : {0.1500001, 0.2, 0.25, 0.3, 1.0, -0.4, 1e300}) CHECK(eq12(e) == eq12.raw(0.15));
  CHECK(eq12.raw(0.25) < 0);  // the third pole lies between 0.2 and 0.3: what the hold avoids
  CHECK(eq12(std::nan("")) == 0.0);
}

TEST_CASE("Eq. 12: dense sweep of [0, 0.15], every value handed to a law is finite and in [floor, ceiling]",
          "[eq12][rnb][poles]") {
  for (int k = 0; k <= 150000; ++k) CHECK(within_clamp(eq12(0.15 * k / 150000)));
}

TEST_CASE("Eq. 12: user coefficients, floor and ceiling", "[eq12][rnb]") {
  Eq12Strength<double>::Coefficients c;
  c.numerator = {2.0, 1.0, 0.0};  // R = (2 + eps^2) / 4
  c.denominator = {4.0, 0.0, 0.0, 0.0};
  const Eq12Strength<double> user(c);
  CHECK(user.raw(0.1) == (2 + 0.1 * 0.1) / 4);
  CHECK(user.ceiling() == 1.0);  // default ceiling: 2 R(0) = 2 a0 / b0
  CHECK(user.floor() == 0.0);
  const Eq12Strength<double> narrow(c, 0.5025, 0.505);
  CHECK(narrow(0.0) == 0.5025);  // 0.5 clamped up to the floor
  CHECK(narrow(0.1) == 0.5025);
  CHECK(narrow(0.15) == 0.505);  // 0.505625 clamped down to the ceiling
  const Eq12Strength<double> limited(c, 0.0, -1.0, 0.05);
  CHECK(limited(0.1) == limited.raw(0.05));
}

TEST_CASE("Bond strength: ConstantStrength and CallableStrength with the same clamping", "[rnb]") {
  CHECK(ConstantStrength<double>(1e4)(0.3) == 1e4);
  CHECK(ConstantStrength<double>(0)() == 0.0);
  const auto s = make_strength([](double x) { return 100 * x; }, 1.0, 50.0);
  CHECK(s(0.2) == 20.0);
  CHECK(s(-1.0) == 1.0);
  CHECK(s(1.0) == 50.0);
  const auto wild = make_strength([](double x) { return x; }, 0.0, 10.0);
  CHECK(wild(std::nan("")) == 0.0);
  CHECK(wild(INFINITY) == 10.0);
  CHECK(wild(-INFINITY) == 0.0);
}

TEST_CASE("Eq. 12 drives a bonded contact: R_nb evaluated once a step, a tension break where it drops below -F_n",
          "[eq12][eq1][rnb]") {
  law_test::DrivenContact<BondedContactd> c;
  const double tension = -5000 / 6.2e8;  // F_n = -5 kN: below R_nb(eps) until eps nears the first pole
  double strain = 0;
  for (int k = 0; k <= 700 && c.law.bonded(c.state); ++k) {
    strain = k * 1e-4;
    c.step.rnb = eq12(strain);
    c.move_to({tension, 0, 0});
  }
  CHECK(c.law.failure(c.state) == Failure::tension);
  CHECK(eq12(strain) < 5000);
  CHECK(eq12(strain - 1e-4) >= 5000);
}

TEST_CASE("Eq. 12 cancelled: y3 is a root of the printed denominator, beyond the fit's range",
          "[eq12][rnb][cancelled]") {
  const auto c = Eq12Strength<double>::cancelled_coefficients();
  const double y3 = -1 / c.denominator[1];  // the cancelled denominator is 1 - x / y3, x = eps^2
  const auto& b = Eq12Strength<double>::Coefficients{}.denominator;
  const auto den = [&b](double x) { return b[0] + x * (b[1] + x * (b[2] + x * b[3])); };
  const double dx = 1e-12 * y3;
  CHECK(den(y3 - dx) * den(y3 + dx) <= 0);  // D changes sign within 1e-12 y3 of it
  CHECK_THAT(std::sqrt(y3), WithinAbs(0.2426, 5e-4));
  // The closed form a2 / (b3 (x - y3)), evaluated directly.
  CHECK_THAT(c.numerator[0], Catch::Matchers::WithinRel(154887270.0 / (249375.0 * y3), 1e-14));
  CHECK(c.numerator[1] == 0.0);
  CHECK(c.numerator[2] == 0.0);
}

TEST_CASE("Eq. 12 cancelled: no sign change and no pole on [0, 0.15], monotone, in [floor, ceiling]",
          "[eq12][rnb][cancelled]") {
  const auto cancelled = Eq12Strength<double>::cancelled();
  double previous = cancelled.raw(0.0);
  for (int k = 1; k <= 15000; ++k) {
    const double e = 0.15 * k / 15000;
    const double r = cancelled.raw(e);
    CAPTURE(e);
    CHECK(r > previous);  // rises: a pole or a sign change would break the rise
    CHECK(r < 2 * previous);
    CHECK(cancelled(e) == r);  // never clamped
    previous = r;
  }
  CHECK(cancelled.ceiling() == 2 * cancelled.raw(0.0));
}

TEST_CASE("Eq. 12 cancelled: within 5 % of the printed form at the table strains away from the poles",
          "[eq12][rnb][cancelled]") {
  const auto cancelled = Eq12Strength<double>::cancelled();
  for (double e : {0.0, 0.02, 0.05, 0.08, 0.10, 0.13, 0.15}) {  // 0.064-0.068, 0.12: within 0.005 of a pole
    CAPTURE(e);
    CHECK_THAT(cancelled.raw(e), Catch::Matchers::WithinRel(eq12.raw(e), 0.05));
  }
}

TEST_CASE("Eq. 12 held: two windows, each around one pole of the printed form, edged at the departure",
          "[eq12][rnb][held]") {
  const HeldEq12Strength<double> held;
  const auto cancelled = Eq12Strength<double>::cancelled();
  REQUIRE(held.windows().size() == 2);
  const std::pair<double, double> poles[2] = {pole(0.0655, 0.0670), pole(0.1240, 0.1243)};
  for (int w = 0; w < 2; ++w) {
    const auto [from, to] = held.windows()[std::size_t(w)];
    CAPTURE(w, from, to);
    CHECK(from < poles[w].first);
    CHECK(to > poles[w].second);
    // The edges lie within one scan step (1e-6) of where |printed / cancelled - 1| crosses 10 %.
    for (const double edge : {from, to}) {
      const auto departure = [&](double e) { return std::abs(eq12.raw(e) / cancelled.raw(e) - 1); };
      const double inside = edge == from ? edge : edge - 1e-6, outside = edge == from ? edge - 1e-6 : edge;
      CHECK(departure(inside) > 0.1);
      CHECK(departure(outside) <= 0.1);
    }
  }
  CHECK_THAT(held.windows()[0].first, WithinAbs(0.0617, 5e-4));
  CHECK_THAT(held.windows()[0].second, WithinAbs(0.0710, 5e-4));
}

TEST_CASE("Eq. 12 held: R_nb(0) inside the windows, the printed form (clamped) outside, |eps| held at 0.15",
          "[eq12][rnb][held]") {
  const HeldEq12Strength<double> held;
  for (int k = 0; k <= 3000; ++k) {
    const double e = 0.16 * k / 3000;
    CAPTURE(e);
    bool inside = false;
    for (const auto& [from, to] : held.windows())
      inside = inside || (std::min(e, 0.15) >= from && std::min(e, 0.15) <= to);
    CHECK(held(e) == (inside ? 10410.0 : eq12(e)));
    CHECK(held(-e) == held(e));
    CHECK(within_clamp(held(e)));
  }
  CHECK_THROWS_AS(HeldEq12Strength<double>(0.0), invalid_parameter);
  CHECK_THROWS_AS(HeldEq12Strength<double>(-0.1), invalid_parameter);
}
