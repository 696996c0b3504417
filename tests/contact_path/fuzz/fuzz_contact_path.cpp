// libFuzzer target (docs/robustness.md): bytes as contact_path's CSV input, read by its reader, and the
// rows it accepts driven through the paper's laws (Eqs. 9 and 11). The reader must refuse with
// input_error or return finite rows; the laws must keep no tension without a bond. AddressSanitizer and
// UBSan catch the rest. Built with -DMICROCONTACT_FUZZ=ON under clang; CTest runs it for seconds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "microcontact/microcontact.hpp"
#include "path_csv.hpp"

namespace {

using namespace microcontact;

template <class Law>
void drive(const std::vector<contact_path::PathRow>& rows) {
  const Law law;
  typename Law::State s{};
  Law::install_bond(s);
  EnergyLedger<double> ledger;
  contact_path::PathRow previous;
  for (const auto& row : rows) {
    Increment<double> in;
    in.overlap = row.un;
    in.d_shear = row.us - previous.us;
    in.d_rotation = row.theta - previous.theta;
    const Response<double> r = law.update(s, in, StepContext<double>{1e-7, Eq12Strength<double>{}(row.eps)}, ledger);
    if (!Law::bonded(s) && r.fn < 0) std::abort();  // Eq. 1's divider
    previous = row;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  const BondedContactd law;
  std::vector<contact_path::PathRow> rows;
  try {
    rows =
        contact_path::read_path(in, "<fuzz>", {law.normal_stiffness(), law.shear_stiffness(), law.rolling_stiffness()});
  } catch (const contact_path::input_error&) {
    return 0;
  }
  int line = 1;
  for (const auto& row : rows) {
    if (!(std::isfinite(row.un) && std::isfinite(row.us) && std::isfinite(row.theta) && std::isfinite(row.eps)))
      std::abort();
    if (!(row.line > line)) std::abort();  // lines named in messages increase
    line = row.line;
  }
  drive<BondedContactd>(rows);
  drive<BondedNonlinearContactd>(rows);
  return 0;
}
