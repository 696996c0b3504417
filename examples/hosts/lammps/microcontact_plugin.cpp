// The styles of styles.h as a LAMMPS plugin, for a LAMMPS built with the PLUGIN package (plugin load
// microcontactplugin.so; docs/lammps.md). Debian's LAMMPS 29 Sep 2021 has no PLUGIN: built only where lammpsplugin.h
// is found.
#include "lammpsplugin.h"
#include "styles.h"
#include "version.h"

namespace {
/// Registers each style with LAMMPS's plugin loader.
struct Registry {
  void* lmp;
  void* handle;
  lammpsplugin_regfunc add;
  void style(const char* kind, const char* name, lammpsplugin_t plugin) {
    plugin.version = LAMMPS_VERSION;
    plugin.style = kind;
    plugin.name = name;
    plugin.info = "microcontact: the bonded contact model with rolling resistance of An et al. (2018)";
    plugin.author = "microcontact";
    plugin.handle = handle;
    add(&plugin, lmp);
  }
  void pair(const char* name, LAMMPS_NS::Pair* (*creator)(LAMMPS_NS::LAMMPS*)) {
    lammpsplugin_t p{};
    p.creator.v1 = reinterpret_cast<lammpsplugin_factory1*>(creator);
    style("pair", name, p);
  }
  template <class Base>
  void styled(const char* kind, const char* name, Base* (*creator)(LAMMPS_NS::LAMMPS*, int, char**)) {
    lammpsplugin_t p{};
    p.creator.v2 = reinterpret_cast<lammpsplugin_factory2*>(creator);
    style(kind, name, p);
  }
  void fix(const char* name, LAMMPS_NS::Fix* (*creator)(LAMMPS_NS::LAMMPS*, int, char**)) {
    styled("fix", name, creator);
  }
  void compute(const char* name, LAMMPS_NS::Compute* (*creator)(LAMMPS_NS::LAMMPS*, int, char**)) {
    styled("compute", name, creator);
  }
};
}  // namespace

extern "C" void lammpsplugin_init(void* lmp, void* handle, void* regfunc) {
  microcontact::lammps::visit_styles(Registry{lmp, handle, reinterpret_cast<lammpsplugin_regfunc>(regfunc)});
}
