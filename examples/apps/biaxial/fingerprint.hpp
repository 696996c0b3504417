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

// field_count initialises Options from fewer initialisers than it has fields, on purpose.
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
}  // namespace detail
#pragma GCC diagnostic pop

/// The fields of Options that no option sets: the command line itself. Every other field has its
/// declaration in declare_options (tests/biaxial/test_options.cpp counts them), `parts` one per parameter.
inline constexpr std::size_t fields_without_option = 1;
inline std::size_t option_count() {
  return detail::field_count<Options>() - fields_without_option - 1 + part_parameters().size();
}

/// Calls f(key, text) for every option that sets what the run computes (Option::sets_the_run): not
/// --out, --resume, --checkpoint-every, --export-lammps or --help, which a resumed run may change or
/// does not use.
template <class F>
void for_each_parameter(const Options& o, F f) {
  detail::each_field(o, [&](const Option& option, const auto& field) {
    if (option.sets_the_run) f(option.key(), detail::text(field));
  });
}

/// The run's parameters, one `name = value` line each.
inline std::string fingerprint(const Options& o) {
  std::string text;
  for_each_parameter(o,
                     [&](const std::string& name, const std::string& value) { text += name + " = " + value + "\n"; });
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
