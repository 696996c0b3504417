// biaxial: the biaxial test of An et al. (2018), section 2.4, end to end (docs/biaxial.md).
//
// The run itself is run.hpp, compiled for each law --bond and --rolling offer in the units of law_unit.cpp
// (laws.hpp). Built on the reference integrator examples/hosts/dem2d (dem2d::World). What this program adds on
// top of it, in its own headers: the Fujian-sand grading (grading.hpp), random placement
// (placement.hpp), the box and its measurements (sample_box.hpp), the stages (preparation.hpp,
// shearing.hpp), the outputs (report.hpp, pictures.hpp; the SVG writer and line plots of examples/tools/plot),
// progress, and what keeps a run whole when it is stopped (result_set.hpp, checkpoint.hpp, interruption.hpp).
//
// What the integrator could add for this program (worked around here):
// - The laws are fixed when a World is made, so the frictionless radius expansion runs in a second
//   World and the disks are copied into the run's World afterwards (preparation.hpp).
#include <fcntl.h>

#include <cstdio>
#include <exception>

#include "checkpoint.hpp"
#include "interruption.hpp"
#include "laws.hpp"
#include "microcontact/error.hpp"
#include "options.hpp"
#include "preparation.hpp"
#include "result_set.hpp"

int main(int argc, char** argv) {
  // A closed standard stream (2>&-) is opened on /dev/null, so that no file the run opens takes its
  // number and receives its text.
  for (int fd = 0; fd <= 2; ++fd)
    if (fcntl(fd, F_GETFD) < 0 && open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY) != fd) return 1;
  biaxial::Options o;
  try {
    o = biaxial::parse_options(argc, argv);
  } catch (const biaxial::usage_error& e) {
    std::fprintf(stderr, "biaxial: %s\n%s", e.what(), biaxial::usage_text().c_str());
    return 2;
  }
  try {
    if (!o.resume.empty() && !o.help) o = biaxial::resumed_options(o);
  } catch (const std::exception& e) {  // resume_error, or the usage_error of a path option
    std::fprintf(stderr, "biaxial: %s\n", e.what());
    return 2;
  }
  if (o.help) {
    std::fputs(biaxial::usage_text().c_str(), stdout);
    return 0;
  }
  try {
    return biaxial::run_law(o);
  } catch (const biaxial::usage_error& e) {
    std::fprintf(stderr, "biaxial: %s\n", e.what());
    return 2;
  } catch (const microcontact::invalid_parameter& e) {
    std::fprintf(stderr, "biaxial: %s\n", e.what());
    return 2;
  } catch (const biaxial::busy_error& e) {
    std::fprintf(stderr, "biaxial: %s\n", e.what());
    return 4;
  } catch (const biaxial::interrupted& e) {
    std::fprintf(stderr, "biaxial: %s\n", e.what());
    return 128 + e.signal;
  } catch (const biaxial::preparation_error& e) {
    std::fprintf(stderr, "biaxial: preparation failed, nothing sheared: %s\n", e.what());
    return 5;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "biaxial: error: %s\n", e.what());
    return 1;
  }
}
