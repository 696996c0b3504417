/// @brief pair_style microcontact: the contact laws of An et al. (2018) for 2D disks, and their 3D counterparts on
/// spheres (microcontact::spatial), in LAMMPS (docs/lammps.md).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "law_loop.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairMicrocontact : public Pair {
 public:
  explicit PairMicrocontact(LAMMPS* lmp);
  ~PairMicrocontact() override;
  static Pair* creator(LAMMPS* lmp) { return new PairMicrocontact(lmp); }

  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;
  double memory_usage() override;
  void modify_params(int narg, char** arg) override;
  void compute(int eflag, int vflag) override;

  /// The energies and bond counts of all processes, as compute microcontact gives them (docs/lammps.md): 12 values
  /// in 2D, 15 in 3D (twisting added).
  static constexpr int account_size(int dimension) { return dimension == 3 ? 15 : 12; }
  void account(double* out);

 private:
  double rnb();                       ///< R_nb of this step, N
  FixMicrocontactHistory* history();  ///< the history fix, made when missing
  microcontact::lammps::Frame frame();

  std::unique_ptr<microcontact::lammps::Loop> loop_;
  FixMicrocontactHistory* history_ = nullptr;
  bool lammps_slip_ = false;
  bool install_bonds_ = false;                            ///< at the next force computation
  bool ledger_ = true;                                    ///< book the energies: some compute microcontact is defined
  double rnb_ = 0.0;                                      ///< constant R_nb, N
  std::string rnb_variable_;                              ///< or an equal-style variable: R_nb, or Eq. 12's strain
  int rnb_index_ = -1;                                    ///< of that variable, found at init
  std::optional<microcontact::Eq12InForm<double>> eq12_;  ///< R_nb of the strain variable, or none
  double cutoff_ = 0.0;         ///< largest centre distance of a contact, m (0: a size-based list)
  double contact_reach_ = 0.0;  ///< the cutoff in use: cutoff_ or twice the largest radius at init, m
  int partners_ = 16;
};

}  // namespace LAMMPS_NS
