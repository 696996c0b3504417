/// @brief The parameter set of a contact law, with the paper's Table 3 as defaults (docs/laws/).
#pragma once

namespace microcontact {

/// One flat parameter set shared by all parts; each part reads and validates only
/// the fields it uses, once, when the law is constructed. Defaults: An et al. (2018),
/// Table 3. The normal bond strength R_nb is not here: it is a scene quantity,
/// passed each step in StepContext (see bond_strength.hpp).
template <class T>
struct Parameters {
  T kn = T(6.2e8);            ///< K_n, normal stiffness, N/m (Eq. 1)
  T ks = T(6.2e8);            ///< K_s, tangential stiffness, N/m (Eq. 2)
  T mu = T(0.3);              ///< friction coefficient, 1
  T shear_strength = T(1e4);  ///< R_tb, tangential bond strength, N (Eq. 2)
  T width = T(4e-4);          ///< B, contact (bond) width, m (Eqs. 3-11)
  T residual = T(1e-4);       ///< Eq. 9: the bond breaks when its share of M_0 falls to this fraction (Eq. 10 to 0.7 %)
  T damping_normal = T(0);    ///< zeta_n, normal damping ratio, 1
  T damping_shear = T(0);     ///< zeta_s, tangential damping ratio, 1
  bool damping_no_tension = true;  ///< unbonded: total normal force (spring + dashpot) >= 0
};

}  // namespace microcontact
