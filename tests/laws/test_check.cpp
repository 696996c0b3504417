// Built with -DMICROCONTACT_CHECK into its own executable, once more with -ffast-math (one program must not compile the
// same inline functions two ways). Each case runs one update in a child process and checks that it aborts with the
// message naming the quantity, the law and the contact, or that a valid update passes.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "microcontact/microcontact.hpp"

namespace {

using namespace microcontact;
using Catch::Matchers::Contains;

struct Outcome {
  bool aborted = false;
  int status = -1;
  std::string err;
};

/// Runs `body` in a child with stderr into a pipe: how it ended and what it wrote.
template <class Body>
Outcome in_child(Body body) {
  int pipe_ends[2];
  REQUIRE(pipe(pipe_ends) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGABRT, SIG_DFL);  // not Catch's handler: the child just dies of it
    dup2(pipe_ends[1], STDERR_FILENO);
    close(pipe_ends[0]);
    body();
    _exit(0);
  }
  close(pipe_ends[1]);
  Outcome o;
  char buffer[512];
  for (ssize_t n; (n = read(pipe_ends[0], buffer, sizeof buffer)) > 0;) o.err.append(buffer, std::size_t(n));
  close(pipe_ends[0]);
  int wait_status = 0;
  waitpid(child, &wait_status, 0);
  o.aborted = WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGABRT;
  o.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  return o;
}

/// From the bits: under -ffast-math std::isnan may be folded to false.
bool finite_by_bits(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;
}

std::string address(const void* p) {
  char text[32];
  std::snprintf(text, sizeof text, "%p", p);
  return text;
}

using DampedBonded = ContactLaw<double, BondedNormal, BondedTangential, SimplifiedRolling, ViscousDamping>;

}  // namespace

TEST_CASE("Check mode: MICROCONTACT_CHECK is on in this build", "[check]") { STATIC_REQUIRE(checked); }

TEST_CASE("Check mode: a NaN increment aborts naming the quantity, the law and the contact's State", "[check]") {
  const BondedContactd law;
  BondedContactd::State s{};
  law.install_bond(s);
  Increment<double> in;
  in.d_shear = std::nan("");
  const Outcome o = in_child([&] { law.update(s, in, StepContext<double>{1e-7, 1e4}); });
  CHECK(o.aborted);
  CHECK(o.err == "microcontact: MICROCONTACT_CHECK: d_shear = nan in ContactLaw::update of the contact with State at " +
                     address(&s) + " (" + BondedContactd::name() + ")\n");
}

TEST_CASE("Check mode: disks left at the default mass 0 give a dashpot effective_mass = 0/0, caught", "[check]") {
  const DampedBonded law;
  DampedBonded::State s{};
  Disk<double> a, b;  // mass not set
  a.radius = b.radius = 1e-3;
  b.position.x() = 2e-3 - 1e-6;
  const ContactGeometry<double> g = disk_disk(a, b, 1e-7);
  CHECK_FALSE(finite_by_bits(g.increment.effective_mass));
  const Outcome o = in_child([&] { law.update(s, g.increment, StepContext<double>{1e-7, 1e4}); });
  CHECK(o.aborted);
  // 0/0 is a NaN of either sign (-ffast-math under clang gives -nan).
  CHECK_THAT(o.err, Contains("effective_mass = nan") || Contains("effective_mass = -nan"));
}

TEST_CASE("Check mode: a finite increment whose force overflows is caught in the response", "[check]") {
  const FrictionalContactd law;  // F_n = K_n u_n = 6.2e8 x 1e300 = inf
  FrictionalContactd::State s{};
  Increment<double> in;
  in.overlap = 1e300;
  const Outcome o = in_child([&] { law.update(s, in, StepContext<double>{1e-7, 1e4}); });
  CHECK(o.aborted);
  CHECK_THAT(o.err, Contains("fn = inf"));
}

TEST_CASE("Check mode: a negative bond strength or time step is caught, and a valid update passes", "[check]") {
  const DampedBonded law;
  DampedBonded::State s{};
  Increment<double> in;
  in.overlap = 1e-6;
  in.effective_mass = 1e-3;
  CHECK_THAT(in_child([&] { law.update(s, in, StepContext<double>{1e-7, -1.0}); }).err, Contains("rnb = -1"));
  CHECK_THAT(in_child([&] { law.update(s, in, StepContext<double>{-1e-7, 1e4}); }).err, Contains("dt = -1e-07"));
  const Outcome valid = in_child([&] { law.update(s, in, StepContext<double>{1e-7, 1e4}); });
  CHECK_FALSE(valid.aborted);
  CHECK(valid.status == 0);
  CHECK(valid.err.empty());
}

TEST_CASE("Check mode: an infinite ledger total is caught, though every force is finite", "[check]") {
  const BondedContactd law;  // u_n = -1e160: F_n = -6.2e168 breaks the bond, whose energy F_n^2 / 2 K_n is inf
  BondedContactd::State s{};
  law.install_bond(s);
  Increment<double> in;
  in.overlap = -1e160;
  const Outcome o = in_child([&] {
    EnergyLedger<double> ledger;
    law.update(s, in, StepContext<double>{1e-7, 1e4}, ledger);
  });
  CHECK(o.aborted);
  CHECK_THAT(o.err, Contains("the ledger's total = inf"));
}

TEST_CASE("Check mode: Eq. 12 at a NaN or infinite strain aborts, naming it, rather than break bonds", "[check]") {
  const Eq12Strength<double> eq12;
  const HeldEq12Strength<double> held;
  const std::pair<double, const char*> strains[] = {{std::nan(""), "nan"},
                                                    {std::numeric_limits<double>::infinity(), "inf"}};
  for (const auto& entry : strains) {
    const double strain = entry.first;  // not a structured binding: a lambda captures it below
    const char* text = entry.second;
    const Outcome a = in_child([&] { (void)eq12(strain); });
    CHECK(a.aborted);
    CHECK_THAT(a.err, Contains("strain = " + std::string(text) + " handed to Eq12Strength"));
    const Outcome b = in_child([&] { (void)held(strain); });
    CHECK(b.aborted);
    CHECK_THAT(b.err, Contains("handed to HeldEq12Strength"));
  }
  CHECK_FALSE(in_child([&] { (void)eq12(0.01); }).aborted);
}
