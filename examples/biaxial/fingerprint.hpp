/// @brief The effective parameters of a run (every field of Options, after defaults) as text, kept in its
/// checkpoint: a resumed run whose command line now gives other values (edited, or a default changed in
/// a later build) is refused (checkpoint.hpp, docs/biaxial.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "options.hpp"

namespace biaxial {

// The count below initialises Options from fewer initialisers than it has fields, on purpose.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
namespace detail {
/// Converts to any field's type: counts the members of an aggregate by how many it takes.
struct any_field {
  template <class T>
  operator T() const;
};
template <class T, class... A>
auto takes(int) -> decltype(void(T{std::declval<A>()...}), std::true_type{});
template <class T, class... A>
std::false_type takes(...);
template <class T, class... A>
constexpr std::size_t field_count() {
  if constexpr (decltype(takes<T, A..., any_field>(0))::value)
    return field_count<T, A..., any_field>();
  else
    return sizeof...(A);
}

inline std::string field_text(double v) { return shortest(v); }  // the shortest form that reads back as v
inline std::string field_text(const std::string& v) { return v; }
inline std::string field_text(bool v) { return v ? "true" : "false"; }
inline std::string field_text(int v) { return std::to_string(v); }
inline std::string field_text(std::uint64_t v) { return std::to_string(v); }
template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
std::string field_text(E v) {
  return to_string(v);
}
}  // namespace detail

/// Every field of Options that sets what the run computes, named as in the struct. Not here: the
/// ones a resumed run may change or takes from elsewhere (out, resume, checkpoint_every, command_line,
/// help, export_lammps, which a resumed run does not write). A field added to Options must be added here
/// (or to the list of those left out) and the count below raised: the build stops until it is.
template <class F>
void for_each_parameter(const Options& o, F f) {
  f("model", detail::field_text(o.model));
  f("eta", detail::field_text(o.eta));
  f("mu", detail::field_text(o.mu));
  f("rolling", detail::field_text(o.rolling));
  f("particles", detail::field_text(o.particles));
  f("seed", detail::field_text(o.seed));
  f("strain_end", detail::field_text(o.strain_end));
  f("quick", detail::field_text(o.quick));
  f("scalar", detail::field_text(o.scalar));
  f("ledger", detail::field_text(o.ledger));
  f("dt_fraction", detail::field_text(o.dt_fraction));
  f("prepare_dt_fraction", detail::field_text(o.prepare_dt_fraction));
  f("eq12", detail::field_text(o.eq12));
  f("stiffness", detail::field_text(o.stiffness));
  f("eta_holds", detail::field_text(o.eta_holds));
  f("width", detail::field_text(o.width));
  f("beta", detail::field_text(o.beta));
  f("inertial_number", detail::field_text(o.inertial_number));
  f("local_damping", detail::field_text(o.local_damping));
  f("confining_mpa", detail::field_text(o.confining_mpa));
  f("porosity", detail::field_text(o.porosity));
  f("compaction_friction", detail::field_text(o.compaction_friction));
  f("floaters", detail::field_text(o.floaters));
  f("confinement_steps", detail::field_text(o.confinement_steps));
  f("force", detail::field_text(o.force));
}
inline constexpr std::size_t fingerprinted_fields = 25, fields_left_out = 6;  // out ... export_lammps
static_assert(detail::field_count<Options>() == fingerprinted_fields + fields_left_out,
              "Options gained or lost a field: list it in for_each_parameter (examples/biaxial/fingerprint.hpp), "
              "or among those left out, and set the counts");
#pragma GCC diagnostic pop

/// The run's parameters, one `name = value` line each.
inline std::string fingerprint(const Options& o) {
  std::string text;
  for_each_parameter(o, [&](const char* name, const std::string& value) { text += name + (" = " + value) + "\n"; });
  return text;
}

/// The lines of `recorded` that `now` gives otherwise, as "mu = 0.3 (now 0.5)", comma-separated; "" if none.
inline std::string fingerprint_difference(const std::string& recorded, const std::string& now) {
  const auto lines = [](const std::string& t) {
    std::vector<std::pair<std::string, std::string>> v;
    for (std::size_t at = 0, end; at < t.size(); at = end + 1) {
      end = t.find('\n', at);
      if (end == std::string::npos) end = t.size();
      const std::string line = t.substr(at, end - at);
      const std::size_t eq = line.find(" = ");
      if (eq != std::string::npos) v.emplace_back(line.substr(0, eq), line.substr(eq + 3));
    }
    return v;
  };
  const auto was = lines(recorded), is = lines(now);
  std::string diff;
  const auto add = [&](const std::string& d) { diff += (diff.empty() ? "" : ", ") + d; };
  for (const auto& [name, value] : was) {
    std::string found;
    bool there = false;
    for (const auto& [n, v] : is)
      if (n == name) found = v, there = true;
    if (!there)
      add(name + " = " + value + " (not a parameter of this build)");
    else if (found != value)
      add(name + " = " + value + " (now " + found + ")");
  }
  for (const auto& [name, value] : is) {
    bool there = false;
    for (const auto& [n, v] : was) there = there || n == name;
    if (!there) add(name + " (new in this build, " + value + ")");
  }
  return diff;
}

}  // namespace biaxial
