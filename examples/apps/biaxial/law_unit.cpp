/// @brief One translation unit of the biaxial runs: the laws whose number is MICROCONTACT_LAW_UNIT modulo
/// MICROCONTACT_LAW_UNITS (laws.hpp; CMakeLists.txt compiles it once per unit).
#include "laws.hpp"
#include "run.hpp"

#ifndef MICROCONTACT_LAW_UNIT
#error "MICROCONTACT_LAW_UNIT: which unit this is, 0 to MICROCONTACT_LAW_UNITS - 1 (CMakeLists.txt)"
#endif

namespace biaxial {

template <std::size_t Unit>
int run_in_unit(std::size_t number, const Options& o) {
  return OfferedLaws::visit<law_units, Unit>(number, [&](auto rolling, auto normal) {
    using Normal = decltype(normal);
    using Law = BondedWith<Normal::template part, BondTangential<Normal::template part>::template part,
                           decltype(rolling)::template part>;
    return o.scalar == Scalar::float32 ? with_ledger<Law::template law, float>(o)
                                       : with_ledger<Law::template law, double>(o);
  });
}

template int run_in_unit<MICROCONTACT_LAW_UNIT>(std::size_t, const Options&);

}  // namespace biaxial
