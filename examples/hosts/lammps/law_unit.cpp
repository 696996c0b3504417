/// @brief One translation unit of pair_style microcontact's loops: the 2D and 3D compositions whose number is
/// MICROCONTACT_LAW_UNIT modulo MICROCONTACT_LAW_UNITS (law_loop.h; CMakeLists.txt compiles it once per unit).
#include "law_loop.h"

#ifndef MICROCONTACT_LAW_UNIT
#error "MICROCONTACT_LAW_UNIT: which unit this is, 0 to MICROCONTACT_LAW_UNITS - 1 (CMakeLists.txt)"
#endif

namespace microcontact::lammps {

template <int Dimension, std::size_t Unit>
std::unique_ptr<Loop> make_unit_loop(std::size_t number, const Parameters<double>& p) {
  if constexpr (Dimension == 2) {
    return OfferedLaws::visit<law_units, Unit>(number, [&](auto n, auto t, auto r, auto d) -> std::unique_ptr<Loop> {
      using Law = ContactLaw<double, decltype(n)::template part, decltype(t)::template part, decltype(r)::template part,
                             decltype(d)::template part>;
      return std::make_unique<LawLoop<Law, Planar>>(p);
    });
  } else {
    return OfferedLaws3d::visit<law_units, Unit>(
        number, [&](auto n, auto t, auto r, auto w, auto d) -> std::unique_ptr<Loop> {
          using Law =
              spatial::ContactLaw<double, decltype(n)::template part, decltype(t)::template part,
                                  decltype(r)::template part, decltype(w)::template part, decltype(d)::template part>;
          return std::make_unique<LawLoop<Law, Spatial>>(p);
        });
  }
}

template std::unique_ptr<Loop> make_unit_loop<2, MICROCONTACT_LAW_UNIT>(std::size_t, const Parameters<double>&);
template std::unique_ptr<Loop> make_unit_loop<3, MICROCONTACT_LAW_UNIT>(std::size_t, const Parameters<double>&);

}  // namespace microcontact::lammps
