// Built with -ffast-math into its own executable (a header-only library takes its user's flags;
// mixing flags for one inline function in one program is an ODR violation). Checks that the Eq. 12
// pole policy still hands a law finite values in [floor, ceiling] for every finite strain.
// Finiteness is read from the bits: under -ffast-math std::isfinite may be folded to true.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>

#include "microcontact/bond_strength.hpp"

namespace {
bool finite_bits(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;
}
}  // namespace

TEST_CASE("Eq. 12 under -ffast-math: finite strains give finite strengths in [floor, ceiling], poles included",
          "[eq12][rnb][fast_math]") {
  const microcontact::Eq12Strength<double> eq12;
  int outside = 0;
  for (int k = 0; k <= 300000; ++k) {
    const double r = eq12(0.3 * k / 300000);  // past 0.15 too, where |eps| is held
    outside += !(finite_bits(r) && r >= 0.0 && r <= 20820.0);
  }
  for (double e : {0.0660354, 0.0665038, 0.1241274, 0.1241483}) {
    for (int k = -1000; k <= 1000; ++k) {
      const double r = eq12(e + k * 1e-10);
      outside += !(finite_bits(r) && r >= 0.0 && r <= 20820.0);
    }
  }
  CHECK(outside == 0);
}
