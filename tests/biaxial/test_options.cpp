// The options of examples/apps/biaxial, each declared once (options.hpp): the parser, --help, the fingerprint and
// summary.json's "parameters" all come from declare_options, and every field of Options has a declaration.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "doc_quotes.hpp"
#include "fingerprint.hpp"
#include "options.hpp"

namespace {

using namespace biaxial;

std::vector<Option> declarations() {
  std::vector<Option> all;
  const Options o;
  detail::each_field(o, [&](const Option& option, const auto&) { all.push_back(option); });
  return all;
}

Options parse(std::vector<std::string> args) {
  args.insert(args.begin(), "biaxial");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return parse_options(int(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("biaxial options: every field of Options but the command line has one declaration", "[biaxial][options]") {
  const std::vector<Option> all = declarations();
  CHECK(all.size() == option_count());
  std::set<std::string> names, keys;
  for (const Option& o : all) {
    CAPTURE(o.name);
    CHECK(names.insert(o.name).second);
    CHECK(keys.insert(o.key()).second);
    CHECK(o.name.rfind("--", 0) == 0);
    CHECK(usage_text().find("  " + o.name + " ") != std::string::npos);  // --help has a line for it
  }
}

TEST_CASE("biaxial options: the fingerprint holds exactly the options that set the run", "[biaxial][options]") {
  std::set<std::string> expected;
  for (const Option& o : declarations())
    if (o.sets_the_run) expected.insert(o.key());
  std::set<std::string> listed;
  std::istringstream lines(fingerprint(Options{}));
  for (std::string line; std::getline(lines, line);) listed.insert(line.substr(0, line.find(" = ")));
  CHECK(listed == expected);
  for (const char* left_out : {"out", "resume", "checkpoint_every", "export_lammps", "help"})
    CHECK(expected.count(left_out) == 0);
}

TEST_CASE("biaxial options: each option sets its own field, read back by the fingerprint", "[biaxial][options]") {
  const auto value_of = [](const Options& o, const std::string& key) {
    std::istringstream lines(fingerprint(o));
    for (std::string line; std::getline(lines, line);)
      if (line.rfind(key + " = ", 0) == 0) return line.substr(key.size() + 3);
    return std::string("(none)");
  };
  const std::vector<std::vector<std::string>> cases{{"--rnb", "10000", "rnb", "10000"},
                                                    {"--eta", "1.5", "eta", "1.5"},
                                                    {"--mu", "0.5", "mu", "0.5"},
                                                    {"--rolling", "nonlinear", "rolling", "nonlinear"},
                                                    {"--particles", "auto", "particles", "0"},
                                                    {"--seed", "18446744073709551615", "seed", "18446744073709551615"},
                                                    {"--strain-end", "0.02", "strain_end", "0.02"},
                                                    {"--scalar", "float", "scalar", "float"},
                                                    {"--ledger", "off", "ledger", "false"},
                                                    {"--bond", "softening", "bond", "softening"},
                                                    {"--width", "1e-4", "width", "0.0001"},
                                                    {"--damping", "0.7", "damping", "0.7"},
                                                    {"--confining", "0.5", "confining", "0.5"},
                                                    {"--floaters", "keep", "floaters", "keep"},
                                                    {"--confinement-steps", "5000", "confinement_steps", "5000"}};
  for (const auto& c : cases) {
    CAPTURE(c[0], c[1]);
    const Options o = parse({c[0], c[1]});
    CHECK(value_of(o, c[2]) == c[3]);
    CHECK(fingerprint_difference(fingerprint(Options{}), fingerprint(o)).find(c[2] + " = ") == 0);
  }
}

TEST_CASE("biaxial options: a law's parameter is checked as the library declares it", "[biaxial][options]") {
  CHECK_THROWS_WITH(parse({"--mu", "-1"}), "option --mu: invalid parameter 'mu' = -1: must be finite and >= 0");
  CHECK_THROWS_WITH(parse({"--width", "0"}), "option --width: invalid parameter 'width' = 0: must be finite and > 0");
  CHECK_THROWS_WITH(parse({"--rolling", "none", "--width", "1e-4"}),
                    "option --width: the contact width B is not read by --rolling none (it is read by --rolling "
                    "plastic|simplified|nonlinear|softening)");
  CHECK_THROWS_WITH(parse({"--beta", "2", "--rolling", "none"}), Catch::Contains("option --beta: the contact width B"));
  CHECK_NOTHROW(parse({"--rolling", "none"}));
  CHECK_THROWS_WITH(parse({"--gf_r", "2"}),
                    "option --gf_r: G_f^r is not read by --bond bonded --rolling simplified (it is read by "
                    "--rolling softening)");
  CHECK_THROWS_WITH(parse({"--rolling", "softening", "--gf_r", "0"}),
                    "option --gf_r: invalid parameter 'gf_r' = 0: must be finite and > 0");
  CHECK(parse({"--rolling", "softening", "--gf_r", "2"}).parts[microcontact::parameters::gf_r] == 2.0);
  CHECK_THROWS_WITH(parse({"--rnb", "eq12/bogus"}),
                    "option --rnb: 'eq12/bogus' must be one of a number >= 0 (N) or eq12/printed|cancelled|held");
  CHECK_THROWS_WITH(parse({"--rnb", "v_strength"}), Catch::Contains("option --rnb: 'v_strength' must be one of"));
  CHECK_NOTHROW(parse({"--rnb", "eq12/printed"}));
  CHECK_THROWS_WITH(parse({"--gf_n", "2"}),
                    "option --gf_n: G_f^n is not read by --bond bonded --rolling simplified (it is read by --bond "
                    "softening)");
  CHECK_THROWS_WITH(parse({"--rolling", "simplified", "--residual", "0.1"}),
                    "option --residual: r is not read by --bond bonded --rolling simplified (it is read by "
                    "--rolling nonlinear)");
  CHECK(parse({"--rolling", "nonlinear", "--residual", "0.1"}).parts[microcontact::parameters::residual] == 0.1);
  CHECK_NOTHROW(parse({"--bond", "softening", "--gf_n", "2", "--gf_s", "3"}));
  CHECK_THROWS_WITH(parse({"--ledger", "yes"}), "option --ledger: 'yes' must be one of on|off");
  CHECK_THROWS_WITH(parse({"-h", "--help"}), Catch::Contains("given twice"));
}

TEST_CASE("biaxial options: --damping is checked as the integrator declares alpha and defaults to the scene's choice",
          "[biaxial][options]") {
  const auto& alpha = dem2d::parameters::local_damping;
  CHECK_THROWS_WITH(parse({"--damping", "1"}), "option --damping: invalid parameter 'damping' = 1: must be in [0, 1)");
  CHECK_THROWS_WITH(parse({"--damping", "-0.1"}), Catch::Contains("option --damping: invalid parameter 'damping'"));
  CHECK(parse({"--damping", "0"}).damping == 0);
  CHECK(parse({}).damping == Options{}.damping);
  // The help line is the declaration's: its symbol, its meaning and its range, with why the scene's default differs.
  const std::string help = usage_text();
  const std::string line =
      help.substr(help.find("  --damping "), help.find('\n', help.find("  --damping ")) - help.find("  --damping "));
  CHECK_THAT(line, Catch::Contains(std::string(alpha.symbol) + ", " + alpha.meaning + ", in [0, 1)"));
  CHECK_THAT(line, Catch::Contains("default 0.3"));
  CHECK(Options{}.damping != alpha.default_value);  // a scene's choice, said in its help line
  CHECK_THAT(line, Catch::Contains("docs/search.md"));
}

// The lateral boundary: the paper's rigid side walls unless --side-walls segmented, which reads --side-segments;
// the boundary is in the fingerprint, so that a checkpoint of one cannot be continued as the other.
TEST_CASE("biaxial options: --side-walls and --side-segments", "[biaxial][options][side_walls]") {
  const Options defaults = parse({});
  CHECK(defaults.side_walls == SideWalls::rigid);
  CHECK(defaults.side_segments == 8);
  const Options segmented = parse({"--side-walls", "segmented", "--side-segments", "12"});
  CHECK(segmented.side_walls == SideWalls::segmented);
  CHECK(segmented.side_segments == 12);
  CHECK(fingerprint(segmented) != fingerprint(parse({"--side-walls", "segmented"})));
  CHECK(fingerprint(parse({"--side-walls", "segmented"})) != fingerprint(defaults));
  CHECK_THROWS_WITH(parse({"--side-segments", "12"}),
                    "option --side-segments: the segments are read by --side-walls segmented only");
  CHECK_THROWS_WITH(parse({"--side-walls", "segmented", "--side-segments", "0"}),
                    "option --side-segments: '0' must be an integer in [2, 40]");
}

// A default the docs' prose quotes (<!-- option:NAME -->TEXT<!-- /option -->, NAME the option without "--") is
// the one declare_options gives, as --help shows it (docs/README.md, "One place for each value").
TEST_CASE("biaxial options: every default the docs quote is the declared one", "[biaxial][options][docs]") {
  std::map<std::string, std::string> defaults;
  const Options o;
  detail::each_field(o, [&](const Option& option, const auto& field) {
    using F = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<F, bool>)
      defaults[option.name.substr(2)] = field ? "on" : "off";
    else
      defaults[option.name.substr(2)] = detail::text(field);
  });
  int quotes = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(MICROCONTACT_DOCS_DIR)) {
    if (entry.path().extension() != ".md") continue;
    std::ifstream page(entry.path());
    int number = 0;
    for (std::string line; std::getline(page, line);) {
      ++number;
      for (const formats::DocQuote& q : formats::doc_quotes(line, {"option"})) {
        CAPTURE(entry.path().string(), number, q.name);
        ++quotes;
        CHECK(q.closed);
        REQUIRE(defaults.count(q.name) == 1);  // an option of the program
        CHECK(q.text == defaults[q.name]);
      }
    }
  }
  CHECK(quotes >= 5);
}
