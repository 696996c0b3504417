/// @brief What the parts of one contact see of each other during an update (docs/laws/parts.md).
#pragma once

namespace microcontact {

/// Filled by ContactLaw in the order normal, tangential, rolling: a part reads the normal
/// force and stiffness of this step from here, never from Parameters, so that a new normal
/// part (say Hertz) carries the rolling spring and the dashpots with it.
template <class T>
struct Coupling {
  T fn = T(0);              ///< normal spring force of this step, N (positive = compression; < 0 only while bonded)
  T fn_compressive = T(0);  ///< max(fn, 0), N: what the unbonded limits (slider, roller) see
  T kn = T(0);              ///< normal tangent stiffness dF_n/du_n at this step, N/m
  T kn_inverse = T(0);      ///< 1 / kn, m/N (the normal part's compliance)
  T rnb = T(0);             ///< R_nb of this step, N (StepContext::rnb)
  bool bonded = false;      ///< the contact's bond is intact at the start of the step
  bool tension = false;     ///< the normal part may carry tension now (bonded, and a bonded normal part)
};

}  // namespace microcontact
