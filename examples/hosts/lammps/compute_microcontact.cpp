#include "compute_microcontact.h"

#include <string>

#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair_microcontact.h"
#include "update.h"

namespace LAMMPS_NS {

ComputeMicrocontact::ComputeMicrocontact(LAMMPS* lmp, int narg, char** arg) : Compute(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "Illegal compute microcontact command: compute ID group microcontact");
  if (igroup != 0)
    error->all(FLERR, std::string("compute microcontact: group ") + arg[1] + " is not all: its totals are over every " +
                          "contact (the energies are booked per contact, not per atom); give compute ID all " +
                          "microcontact");
  vector_flag = 1;
  size_vector = PairMicrocontact::account_size(domain->dimension);
  extvector = 1;
  vector = new double[size_vector]();
}

ComputeMicrocontact::~ComputeMicrocontact() { delete[] vector; }

void ComputeMicrocontact::init() {
  pair_ = dynamic_cast<PairMicrocontact*>(force->pair_match("microcontact", 1));
  if (!pair_) error->all(FLERR, "compute microcontact needs pair_style microcontact");
}

void ComputeMicrocontact::compute_vector() {
  invoked_vector = update->ntimestep;
  pair_->account(vector);
}

}  // namespace LAMMPS_NS
