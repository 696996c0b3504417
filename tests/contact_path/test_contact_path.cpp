// contact_path end to end: the tool is run as a user runs it, and its output is checked against
// the paper's closed forms (Table 3 defaults, B = 4e-4 m) and the energy identity.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

const std::string paths = CONTACT_PATH_PATHS;
constexpr double kn = 6.2e8, ks = 6.2e8, mu = 0.3, rnb = 10410, rtb = 1e4, width = 4e-4;
constexpr double kr = kn * width * width / 12;  // Eq. 4
constexpr double compression = 1e-5;            // the overlap of the bundled paths that compress first
constexpr double fn_compressed = kn * compression;
const double sqrt3 = std::sqrt(3.0);
// The tool prints 10 significant digits.
constexpr double printed = 1e-9;

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::filesystem::path scratch() {
  static int count = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("contact_path_tests_" + std::to_string(getpid()) + "_" + std::to_string(count++));
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `contact_path args`, with `input` on stdin unless it is null.
Result run(const std::string& args, const std::string* input = nullptr) {
  const auto dir = scratch();
  std::string command = std::string("'") + CONTACT_PATH_EXE + "' " + args;
  if (input) {
    std::ofstream(dir / "in.csv") << *input;
    command += " < '" + (dir / "in.csv").string() + "'";
  }
  command += " > '" + (dir / "out").string() + "' 2> '" + (dir / "err").string() + "'";
  const int wait_status = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

Result run_path(const std::string& name, const std::string& options = "") {
  return run(options + " '" + paths + "/" + name + "'");
}

/// The tool's output CSV, by column name.
struct Table {
  std::map<std::string, std::vector<double>> numbers;
  std::vector<std::string> failure;
  std::string header;
  std::size_t size() const { return failure.size(); }
  const std::vector<double>& operator[](const std::string& name) const { return numbers.at(name); }
};

Table parse(const std::string& csv) {
  std::istringstream in(csv);
  Table t;
  std::getline(in, t.header);
  std::vector<std::string> names;
  std::istringstream h(t.header);
  for (std::string name; std::getline(h, name, ',');) names.push_back(name);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string field;
    for (const auto& name : names) {
      REQUIRE(std::getline(fields, field, ','));
      if (name == "failure") {
        t.failure.push_back(field);
      } else {
        t.numbers[name].push_back(std::stod(field));
      }
    }
  }
  return t;
}

Table run_table(const std::string& name, const std::string& options = "") {
  const Result r = run_path(name, options);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  return parse(r.out);
}

/// Index of the first row whose bond is broken (size() if none).
std::size_t first_broken(const Table& t) {
  std::size_t i = 0;
  while (i < t.size() && t["bonded"][i] == 1) ++i;
  return i;
}

/// Bad input: exit status 2, nothing on stdout, one line on stderr holding every fragment.
void expect_rejected(const Result& r, std::initializer_list<const char*> fragments) {
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Matchers::StartsWith("contact_path: "));
  for (const char* f : fragments) CHECK_THAT(r.err, Contains(f));
}

void expect_rejected_csv(const std::string& csv, std::initializer_list<const char*> fragments) {
  expect_rejected(run("-", &csv), fragments);
}

}  // namespace

TEST_CASE("contact_path: the output header is exactly the documented one", "[contact_path]") {
  const Result r = run_path("demo.csv");
  REQUIRE(r.status == 0);
  CHECK(r.out.substr(0, r.out.find('\n')) ==
        "un,us,theta,eps,fn,fs,m,rnb,bonded,failure,e_strain,e_slip,e_roll,e_bond,work");
  CHECK(parse(r.out).size() == 80);  // one row per input row
}

TEST_CASE("Eq. 1: tension_to_break: F_n = K_n u_n until -F_n > R_nb and then no tension ever again", "[contact_path]") {
  const auto [options, strength] = GENERATE(table<const char*, double>({{"", rnb}, {"--rnb 5000", 5000.0}}));
  INFO("options: " << options);
  const Table t = run_table("tension_to_break.csv", options);
  const std::size_t b = first_broken(t);
  REQUIRE(b > 0);
  REQUIRE(b < t.size());
  CHECK(-kn * t["un"][b - 1] <= strength);  // the break happens at the first row beyond R_nb
  CHECK(-kn * t["un"][b] > strength);
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t["rnb"][i] == strength);
    if (i < b) {
      CHECK_THAT(t["fn"][i], WithinRel(kn * t["un"][i], printed));
      CHECK(t.failure[i] == "none");
      CHECK_THAT(t["work"][i], WithinRel(0.5 * kn * t["un"][i] * t["un"][i], printed));
    } else {
      CHECK(t["fn"][i] == 0);
      CHECK(t["bonded"][i] == 0);
      CHECK(t.failure[i] == "tension");
      CHECK(t["e_strain"][i] == 0);
    }
  }
  // The bond energy is the normal spring's stored energy at the break (trial state).
  CHECK_THAT(t["e_bond"][b], WithinRel(0.5 * kn * t["un"][b] * t["un"][b], printed));
}

TEST_CASE("Eq. 1: --unbonded: the divider carries no tension from the first row", "[contact_path]") {
  const Table t = run_table("tension_to_break.csv", "--unbonded");
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t["fn"][i] == 0);
    CHECK(t["bonded"][i] == 0);
    CHECK(t.failure[i] == "none");
    CHECK(t["work"][i] == 0);
  }
}

TEST_CASE("Eq. 2: shear_to_break: F_s = K_s u_s until |F_s| > R_tb and then the Coulomb limit mu F_n",
          "[contact_path]") {
  const auto [options, friction, strength] =
      GENERATE(table<const char*, double, double>({{"", mu, rtb}, {"--mu 0.5 --rtb 8000", 0.5, 8000.0}}));
  INFO("options: " << options);
  const Table t = run_table("shear_to_break.csv", options);
  const std::size_t b = first_broken(t);
  REQUIRE(b < t.size());
  CHECK(t.failure[b] == "shear");
  CHECK(ks * t["us"][b - 1] <= strength);
  CHECK(ks * t["us"][b] > strength);
  const double limit = friction * fn_compressed;
  for (std::size_t i = 10; i < t.size(); ++i) {  // rows 1-10 compress
    CHECK_THAT(t["fn"][i], WithinRel(fn_compressed, printed));
    CHECK_THAT(t["fs"][i], WithinRel(i < b ? ks * t["us"][i] : limit, printed));
  }
  const double us_break = t["us"][b];
  CHECK_THAT(t["e_bond"][b], WithinRel(0.5 * ks * us_break * us_break - 0.5 * limit * limit / ks, printed));
  // Once broken every further increment slides at the limit: E_slip = mu F_n (u_s - u_s,break), Eq. 15.
  CHECK_THAT(t["e_slip"].back(), WithinRel(limit * (t["us"].back() - us_break), printed));
}

TEST_CASE("Eq. 11: rolling_to_break: M = K_r theta until M > (sqrt(3) R_nb + F_n) B / 6 and then F_n B / 6",
          "[contact_path]") {
  const Table t = run_table("rolling_to_break.csv");
  const std::size_t b = first_broken(t);
  REQUIRE(b < t.size());
  CHECK(t.failure[b] == "rolling");
  const double break_moment = (sqrt3 * rnb + fn_compressed) * width / 6;
  CHECK(kr * t["theta"][b - 1] <= break_moment);
  CHECK(kr * t["theta"][b] > break_moment);
  const double limit = fn_compressed * width / 6;  // Eq. 8, M_0^r
  std::size_t top = std::max_element(t["theta"].begin(), t["theta"].end()) - t["theta"].begin();
  for (std::size_t i = 10; i < t.size(); ++i) {
    const double theta = t["theta"][i];
    double expected = i < b ? kr * theta : limit;                                      // loading
    if (i > top) expected = std::max(-limit, limit - kr * (t["theta"][top] - theta));  // elastic, then plastic
    CHECK_THAT(t["m"][i], WithinRel(expected, printed) || WithinAbs(expected, 1e-12));
  }
  const double trial = kr * t["theta"][b];
  CHECK_THAT(t["e_bond"][b], WithinRel(0.5 * (trial * trial - limit * limit) / kr, printed));
  CHECK(t["e_roll"].back() > 0);
}

TEST_CASE("Eq. 11: --width sets B: with B = 2e-4 m the bond survives 0.3 rad and unloads elastically",
          "[contact_path]") {
  const double b = 2e-4, kr_b = kn * b * b / 12;
  REQUIRE(2 * (sqrt3 * rnb + fn_compressed) / (kn * b) > 0.3);  // theta_0' beyond the path
  const Table t = run_table("rolling_to_break.csv", "--width 2e-4");
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t["bonded"][i] == 1);
    CHECK_THAT(t["m"][i], WithinRel(kr_b * t["theta"][i], printed) || WithinAbs(0, 1e-12));
  }
  CHECK_THAT(t["work"].back(), WithinRel(0.5 * fn_compressed * compression, printed));  // all returned
}

TEST_CASE("Eq. 9: --rolling nonlinear follows Eq. 9 on loading and unloads along the secant", "[contact_path]") {
  const Table t = run_table("rolling_to_break.csv", "--rolling nonlinear");
  const double theta0 = 2 * (rnb + fn_compressed) / (kn * width);
  const double m0 = width * (rnb + fn_compressed) / 6, m0r = width * fn_compressed / 6;
  const auto eq9 = [&](double theta) {
    return theta < theta0 ? kr * theta : (m0 - m0r) * (theta0 / theta) * (theta0 / theta) + m0r;
  };
  REQUIRE(0.3 < 10 * theta0);  // the bond breaks only when (theta0 / theta_max)^2 < 0.01
  std::size_t top = std::max_element(t["theta"].begin(), t["theta"].end()) - t["theta"].begin();
  const double theta_max = t["theta"][top];
  for (std::size_t i = 10; i < t.size(); ++i) {
    CHECK(t["bonded"][i] == 1);
    const double theta = t["theta"][i];
    const double expected = i <= top ? eq9(theta) : eq9(theta_max) * theta / theta_max;
    CHECK_THAT(t["m"][i], WithinRel(expected, printed) || WithinAbs(expected, 1e-12));
  }
  // Softening is bond damage; secant unloading to zero returns all the rest.
  CHECK(t["e_bond"].back() > 0);
  CHECK(t["e_roll"].back() == 0);
  CHECK_THAT(t["e_strain"].back(), WithinRel(0.5 * fn_compressed * compression, printed));
}

TEST_CASE("Eqs. 4 and 8: --rolling plastic: M = K_r theta up to F_n B / 6 and the bond stays", "[contact_path]") {
  const Table t = run_table("rolling_to_break.csv", "--rolling plastic");
  const double limit = fn_compressed * width / 6;
  std::size_t top = std::max_element(t["theta"].begin(), t["theta"].end()) - t["theta"].begin();
  for (std::size_t i = 10; i <= top; ++i) {
    CHECK(t["bonded"][i] == 1);
    CHECK_THAT(t["m"][i], WithinRel(std::min(kr * t["theta"][i], limit), printed));
  }
  // Plastic rotation theta_max - limit / K_r at the limit moment, Eq. 16.
  CHECK_THAT(t["e_roll"][top], WithinRel(limit * (t["theta"][top] - limit / kr), printed));
  CHECK(t["e_bond"].back() == 0);
}

TEST_CASE("contact_path: --rolling none gives no moment", "[contact_path]") {
  const Table t = run_table("rolling_to_break.csv", "--rolling none");
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t["m"][i] == 0);
    CHECK(t["bonded"][i] == 1);
  }
}

TEST_CASE("Eq. 2 and Eq. 15: cyclic_shear: |F_s| <= mu F_n once broken and 4 mu F_n (A - mu F_n / K_s) per cycle",
          "[contact_path]") {
  const Table t = run_table("cyclic_shear.csv");
  const double amplitude = 2.5e-5, limit = mu * fn_compressed;
  const std::size_t b = first_broken(t);
  REQUIRE(b < t.size());
  CHECK(t.failure[b] == "shear");
  std::vector<std::size_t> peaks;  // rows at u_s = +A after the break
  for (std::size_t i = b; i < t.size(); ++i) {
    CHECK(std::abs(t["fs"][i]) <= limit * (1 + printed));
    if (std::abs(t["us"][i] - amplitude) < 1e-15) peaks.push_back(i);
  }
  REQUIRE(peaks.size() == 4);
  for (std::size_t k = 1; k < peaks.size(); ++k)
    CHECK_THAT(t["e_slip"][peaks[k]] - t["e_slip"][peaks[k - 1]],
               WithinRel(4 * limit * (amplitude - limit / ks), 1e-8));
}

TEST_CASE("Eq. 12: eq12_strain_sweep: R_nb(eps) as printed and the bond breaks where R_nb < -F_n", "[contact_path]") {
  const Table t = run_table("eq12_strain_sweep.csv", "--rnb eq12/printed");
  const double tension = kn * 5e-6;  // the path holds u_n = -5e-6 m
  // docs/paper.md, section 3, evaluated by hand (printed there to 5 significant digits).
  const std::map<int, double> by_hand{{0, 10410},     {20, 10466.5},  {50, 10671.3},  {66, 798.7},   {80, 12221.5},
                                      {100, 12869.3}, {120, 14133.5}, {130, 14829.0}, {150, 17134.6}};
  for (const auto& [row, value] : by_hand) {
    REQUIRE_THAT(t["eps"][row], WithinAbs(row / 1000.0, 1e-15));
    CHECK_THAT(t["rnb"][row], WithinRel(value, 1e-4));
  }
  for (double r : t["rnb"]) CHECK((r >= 0 && r <= 2 * rnb));  // clamped to [0, 2 R_nb(0)]
  const std::size_t b = first_broken(t);
  REQUIRE(b < t.size());
  CHECK(t.failure[b] == "tension");
  CHECK(t["rnb"][b] < tension);
  for (std::size_t i = 0; i < b; ++i) CHECK(t["rnb"][i] >= tension);
  CHECK_THAT(t["eps"][b], WithinAbs(0.066, 1e-12));

  SECTION("without --rnb eq12/printed the eps column is carried through and R_nb stays constant") {
    const Table c = run_table("eq12_strain_sweep.csv");
    CHECK(c["eps"] == t["eps"]);
    for (std::size_t i = 0; i < c.size(); ++i) CHECK(c["rnb"][i] == rnb);
    CHECK(first_broken(c) == c.size());
  }
}

TEST_CASE("Energy: work = e_strain + e_slip + e_roll + e_bond on every bundled path up to the break steps",
          "[contact_path]") {
  const auto path = GENERATE(as<std::string>{}, "demo.csv", "tension_to_break.csv", "shear_to_break.csv",
                             "rolling_to_break.csv", "cyclic_shear.csv", "eq12_strain_sweep.csv");
  const auto options = GENERATE(as<std::string>{}, "", "--rolling none", "--rolling plastic", "--rolling nonlinear",
                                "--rnb eq12/printed", "--unbonded");
  INFO(path << " " << options);
  const Table t = run_table(path, options);
  // The trapezoid rule is exact on elastic steps and on slip at a constant limit. A break step
  // integrates the force after the break instead of the trial force that did the work, so it
  // adds at most 1/2 sum |F_trial - F| |du| over the three springs (docs/contact_path.md).
  double bound = 0, un = 0, us = 0, theta = 0, fs = 0, m = 0;
  std::string failure = "none";
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double dun = t["un"][i] - un, dus = t["us"][i] - us, dtheta = t["theta"][i] - theta;
    if (t.failure[i] != failure)
      bound += 0.5 * (std::abs(kn * t["un"][i] - t["fn"][i]) * std::abs(dun) +
                      std::abs(fs + ks * dus - t["fs"][i]) * std::abs(dus) +
                      std::abs(m + kr * dtheta - t["m"][i]) * std::abs(dtheta));
    un = t["un"][i], us = t["us"][i], theta = t["theta"][i], fs = t["fs"][i], m = t["m"][i];
    failure = t.failure[i];
    const double balance = t["e_strain"][i] + t["e_slip"][i] + t["e_roll"][i] + t["e_bond"][i];
    INFO("row " << i + 2);
    CHECK(std::abs(t["work"][i] - balance) <= bound + 1e-8 * std::abs(t["work"][i]) + 1e-15);
  }
}

TEST_CASE("contact_path: '-' and no path read stdin with columns in any order and eps optional", "[contact_path]") {
  const std::string expected = run_path("demo.csv").out;
  const std::string demo = slurp(paths + "/demo.csv");
  CHECK(run("-", &demo).out == expected);
  CHECK(run("", &demo).out == expected);
  // The same path with the columns reordered, an eps column of zeros, CRLF line ends and a blank line.
  std::istringstream in(demo);
  std::string line, permuted = "theta, eps ,us,un\r\n\n";
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string un, us, theta;
    std::getline(fields, un, ',');
    std::getline(fields, us, ',');
    std::getline(fields, theta, ',');
    permuted += theta + ",0," + us + "," + un + "\r\n";
  }
  CHECK(run("-", &permuted).out == expected);
}

TEST_CASE("contact_path: bad options exit 2 with one message naming the option", "[contact_path][bad-input]") {
  const std::string demo = "'" + paths + "/demo.csv'";
  SECTION("the library's validation") {
    expect_rejected(run("--kn -5 " + demo), {"--kn: invalid parameter 'kn' = -5: must be finite and > 0"});
    expect_rejected(run("--ks 0 " + demo), {"--ks: invalid parameter 'ks' = 0"});
    expect_rejected(run("--mu -1 " + demo), {"--mu: invalid parameter 'mu' = -1"});
    expect_rejected(run("--rtb -1 " + demo), {"--rtb: invalid parameter 'rtb' = -1"});
    expect_rejected(run("--rnb -3 " + demo), {"--rnb: invalid parameter 'rnb' = -3"});
    expect_rejected(run("--width 0 " + demo), {"--width: invalid parameter 'width' = 0"});
    expect_rejected(run("--width 0 --rolling none " + demo),
                    {"--width: parameter 'width' is not read by the law normal=bonded tangential=bonded rolling=none "
                     "damping=none (it is read by rolling=plastic|simplified|nonlinear|softening)"});
    expect_rejected(run("--residual 0.5 " + demo),
                    {"--residual: parameter 'residual' is not read", "rolling=nonlinear"});
    expect_rejected(run("--residual 1 --rolling nonlinear " + demo),
                    {"--residual: invalid parameter 'residual' = 1: must be in (0, 1)"});
    expect_rejected(run("--kn inf " + demo), {"--kn: invalid parameter 'kn' = inf"});
    expect_rejected(run("--kn nan " + demo), {"--kn: invalid parameter 'kn' = nan"});
  }
  SECTION("unknown option, unknown choice, missing or non-numeric value") {
    expect_rejected(run("--bogus " + demo), {"unknown option '--bogus'"});
    expect_rejected(run("--rolling sideways " + demo), {"--rolling: 'sideways'"});
    expect_rejected(run(demo + " --kn"), {"--kn: missing value"});
    expect_rejected(run("--kn abc " + demo), {"--kn: 'abc' is not a number"});
    expect_rejected(run("--width 1e-4m " + demo), {"--width: '1e-4m' is not a number"});
    expect_rejected(run("--rnb eq13 " + demo),
                    {"--rnb: 'eq13' is none of a number (N), eq12/printed|cancelled|held, v_NAME"});
    expect_rejected(run("--rnb v_strength " + demo), {"--rnb: contact_path has no variables"});
    expect_rejected(run("--rolling none --rolling simplified " + demo), {"--rolling: given twice"});
    expect_rejected(run("--normal hertz " + demo), {"--normal: 'hertz' is not one of linear|bonded|softening"});
    expect_rejected(run("--gf_n 1 " + demo), {"--gf_n: parameter 'gf_n' is not read by the law normal=bonded",
                                              "(it is read by normal=softening)"});
    expect_rejected(run("--gf_s 0 --tangential softening " + demo), {"--gf_s: invalid parameter 'gf_s' = 0"});
    expect_rejected(run("--rnb eq12/bogus " + demo),
                    {"--rnb: 'bogus' is not a form of Eq. 12: printed|cancelled|held"});
    expect_rejected(run("--zeta_n 0.1 " + demo), {"unknown option '--zeta_n'"});
    expect_rejected(run("--mu 0.1 --mu 0.2 " + demo), {"--mu: given twice"});
  }
  SECTION("input files") {
    expect_rejected(run("'" + paths + "/no_such_path.csv'"), {"cannot open", "no_such_path.csv"});
    expect_rejected(run(demo + " " + demo), {"more than one input path"});
  }
}

TEST_CASE("contact_path: a huge bad field is echoed cut to 80 bytes, with its size", "[contact_path][bad-input]") {
  const std::string garbage(20000000, 'x');
  const std::string header = "un,us,theta" + garbage + "\n0,0,0\n", row = "un,us,theta\n" + garbage + ",0,0\n";
  for (const std::string* csv : {&header, &row}) {
    const Result r = run("-", csv);
    expect_rejected(r, {"xxxxxxxxxx...' (the first 80 of 200000", " bytes)"});
    CHECK(r.err.size() < 300);
  }
}

TEST_CASE("contact_path: after --, a path that starts with '-' is read as the path", "[contact_path]") {
  const std::string name = "-contact_path_dashed_" + std::to_string(getpid()) + ".csv";
  std::filesystem::copy_file(paths + "/demo.csv", name);
  const Result dashed = run("--rnb 10410 -- " + name), plain = run_path("demo.csv", "--rnb 10410");
  std::filesystem::remove(name);
  CHECK(dashed.status == 0);
  CHECK(dashed.err.empty());
  CHECK(dashed.out == plain.out);
  expect_rejected(run(name), {"unknown option '-contact_path_dashed_"});
  expect_rejected(run("-- " + name + " " + name), {"more than one input path"});
}

TEST_CASE("contact_path: bad CSV exits 2 with one message naming the line and column", "[contact_path][bad-input]") {
  SECTION("empty") {
    expect_rejected_csv("", {"<stdin>: empty input"});
    expect_rejected_csv("\n  \n", {"<stdin>: empty input"});
    expect_rejected_csv("un,us,theta\n", {"no data rows"});
  }
  SECTION("header") {
    expect_rejected_csv("un,us\n0,0\n", {"line 1", "missing column 'theta'"});
    expect_rejected_csv("un,theta,eps\n0,0,0\n", {"line 1", "missing column 'us'"});
    expect_rejected_csv("un,us,theta,esp\n0,0,0,0\n", {"line 1, column 4", "unknown column 'esp'"});
    expect_rejected_csv("un,us,un,theta\n0,0,0,0\n", {"line 1, column 3", "'un' appears twice"});
  }
  SECTION("rows") {
    expect_rejected_csv("un,us,theta\n0,0,0\n1e-6,0\n", {"line 3, column 3 (theta)", "missing value"});
    expect_rejected_csv("un,us,theta\n0,0,0,0\n", {"line 2, column 4", "extra field"});
    expect_rejected_csv("un,us,theta\n0,,0\n", {"line 2, column 2 (us)", "empty value"});
    expect_rejected_csv("un,us,theta\n0,abc,0\n", {"line 2, column 2 (us)", "'abc' is not a number"});
    expect_rejected_csv("un,us,theta\n0,0,0\n\n1,2,3x\n", {"line 4, column 3 (theta)", "'3x' is not a number"});
    expect_rejected_csv("un,us,theta\ninf,0,0\n", {"line 2, column 1 (un)", "'inf' is not finite"});
    expect_rejected_csv("un,us,theta\n0,0,nan\n", {"line 2, column 3 (theta)", "'nan' is not finite"});
    expect_rejected_csv("un,us,theta,eps\n0,0,0,1e999\n", {"line 2, column 4 (eps)", "not finite"});
  }
  SECTION("no partial result: a bad last row after many good ones prints nothing") {
    std::string csv = "un,us,theta\n";
    for (int i = 0; i < 200; ++i) csv += "1e-6,0,0\n";
    csv += "1e-6,0,oops\n";
    expect_rejected_csv(csv, {"line 202, column 3 (theta)"});
  }
}

TEST_CASE("contact_path: valid values whose derived stiffness or force overflows exit 2 naming the option or row",
          "[contact_path][bad-input]") {
  const std::string demo = "'" + paths + "/demo.csv'";
  SECTION("K_r = K_n B^2 / 12 or its inverse not finite and > 0") {
    expect_rejected(run("--width 1e-200 " + demo), {"--width: invalid parameter 'width' = 1e-200", "B^2 / 12"});
    expect_rejected(run("--width 1e200 " + demo), {"--width: invalid parameter 'width' = 1e+200", "B^2 / 12"});
    expect_rejected(run("--kn 1e-308 " + demo), {"--kn: invalid parameter 'kn' = 1e-308", "K_r = K_n B^2 / 12"});
  }
  SECTION("an increment or a spring force that overflows") {
    const std::string swing = "un,us,theta\n0,1e308,0\n0,-1e308,0\n";
    expect_rejected_csv(swing, {"<stdin>: line 2, column 2 (us): '1e308' makes the spring force K_s us"});
    // With K_s = 0.5 N/m the forces are finite; the increment -2e308 is not.
    expect_rejected(run("--ks 0.5 -", &swing),
                    {"<stdin>: line 3, column 2 (us): '-1e308' minus the previous row's value overflows"});
    expect_rejected_csv("un,us,theta\n1e308,0,0\n", {"line 2, column 1 (un): '1e308' makes the spring force K_n un"});
    expect_rejected_csv("theta,un,us\n1e308,0,0\n", {"line 2, column 1 (theta)", "K_r theta"});
  }
}

TEST_CASE("contact_path: a result that is not finite exits 3 with nothing on stdout", "[contact_path][bad-input]") {
  // K_n u_n = 6.2e307 is finite, its energy K_n u_n^2 / 2 is not.
  const std::string csv = "un,us,theta\n0,0,0\n1e299,0,0\n";
  const Result r = run("-", &csv);
  INFO("stderr: " << r.err);
  CHECK(r.status == 3);
  CHECK(r.out.empty());
  CHECK(r.err == "contact_path: <stdin>: line 3: the result e_strain = inf is not finite; nothing printed\n");
}

TEST_CASE("contact_path: a directory or an unreadable file is named with the cause, and control bytes are escaped",
          "[contact_path][bad-input]") {
  const std::string directory = "cannot read '" + paths + "': it is a directory";
  expect_rejected(run("'" + paths + "'"), {directory.c_str()});
  if (std::filesystem::exists("/proc/self/mem"))  // opens, but read() fails with EIO
    expect_rejected(run("/proc/self/mem"), {"/proc/self/mem: cannot read: Input/output error"});
  static const char nul_bytes[] = "un,us,theta\n0,a\0b,0\n";
  const std::string nul(nul_bytes, sizeof nul_bytes - 1);
  const Result r = run("-", &nul);
  expect_rejected(r, {"line 2, column 2 (us): 'a\\x00b' is not a number"});
  const std::string cr_bytes = "un,us,theta\n0,a\rb,0\n";
  const Result cr = run("-", &cr_bytes);
  expect_rejected(cr, {"'a\\x0db' is not a number"});
  CHECK(cr.err.find('\r') == std::string::npos);
  expect_rejected(run("--rolling \"$(printf 'a\\rb')\" '" + paths + "/demo.csv'"), {"--rolling: 'a\\x0db'"});
}

namespace {

/// The lines of the tool's output that the doc's example `$ contact_path OPTIONS PATHS/NAME | sed -n 'A,Bp'` shows.
void check_sed_example(const std::string& options, const std::string& name) {
  std::istringstream doc(slurp(CONTACT_PATH_DOC));
  const std::string command = "$ contact_path " + options + " examples/apps/contact_path/paths/" + name + " | sed -n '";
  std::string line;
  while (std::getline(doc, line) && line.rfind(command, 0) != 0) {
  }
  REQUIRE(line.rfind(command, 0) == 0);
  int first = 0, last = 0;
  REQUIRE(std::sscanf(line.c_str() + command.size(), "%d,%dp'", &first, &last) == 2);
  std::istringstream out(run_path(name, options).out);
  std::vector<std::string> output;
  for (std::string row; std::getline(out, row);) output.push_back(row);
  REQUIRE(last <= int(output.size()));
  for (int k = first; k <= last; ++k) {
    REQUIRE(std::getline(doc, line));
    CHECK(line == output[std::size_t(k - 1)]);
  }
}

}  // namespace

TEST_CASE("contact_path: the sed examples of docs/contact_path.md show the lines they name", "[contact_path][docs]") {
  check_sed_example("--rnb eq12/printed", "eq12_strain_sweep.csv");
  check_sed_example("--dimension 3", "twist_to_break.csv");
}

TEST_CASE("contact_path: --help prints the usage and exits 0 and an unwritable stdout exits 1", "[contact_path]") {
  const Result help = run("--help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Matchers::StartsWith("usage: contact_path"));
  if (std::filesystem::exists("/dev/full")) {
    const std::string command =
        std::string("'") + CONTACT_PATH_EXE + "' '" + paths + "/demo.csv' > /dev/full 2> /dev/null";
    const int wait_status = std::system(command.c_str());
    CHECK(WIFEXITED(wait_status));
    CHECK(WEXITSTATUS(wait_status) == 1);
  }
}

// --- 3D: contact_path --dimension 3, the laws on spheres with the normal along z (docs/laws/spatial.md) ---

namespace {

constexpr double radius = 2e-4;                   // bond_radius's default
constexpr double kr3 = kn * radius * radius / 4;  // K_r = K_n R^2 / 4
constexpr double kt = ks * radius * radius / 2;   // K_t = K_s R^2 / 2
constexpr double residual = 1e-4;                 // residual's default
const double sqrt2 = std::sqrt(2.0);
const std::vector<std::string> spatial_paths{"bend_oblique_to_break.csv", "shear_twist_to_break.csv",
                                             "twist_to_break.csv"};

Table run_spatial(const std::string& name, const std::string& options = "") {
  return run_table(name, "--dimension 3 " + options);
}

/// The compositions of a file of tests/contact_path/golden/spatial, each named normal/tangential/rolling/twisting.
std::vector<std::pair<std::string, Table>> golden_laws(const std::string& name) {
  std::istringstream in(slurp(std::string(CONTACT_PATH_GOLDEN) + "/" + name));
  std::string header, line;
  std::getline(in, header);
  REQUIRE(header.rfind("law,", 0) == 0);
  std::vector<std::pair<std::string, std::string>> csv;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma > 0) csv.emplace_back(line.substr(0, comma), header.substr(4) + "\n");
    REQUIRE(!csv.empty());
    csv.back().second += line.substr(comma + 1) + "\n";
  }
  std::vector<std::pair<std::string, Table>> laws;
  for (const auto& [law, text] : csv) laws.emplace_back(law, parse(text));
  return laws;
}

/// One spring of a 3D law as the path drives it: its columns, its load's columns, its stiffness, and its
/// unbonded limit at the normal force fn.
struct Spring3 {
  std::vector<const char*> path, load;
  double k;
  double (*limit)(double fn);
};

double norm(const Table& t, const std::vector<const char*>& columns, std::size_t row) {
  double sum = 0;
  for (const char* c : columns) sum += t[c][row] * t[c][row];
  return std::sqrt(sum);
}

}  // namespace

TEST_CASE("3D: the output header is exactly the documented one", "[contact_path][3d]") {
  const Result r = run_path("twist_to_break.csv", "--dimension 3");
  REQUIRE(r.status == 0);
  CHECK(r.out.substr(0, r.out.find('\n')) ==
        "un,us_x,us_y,theta_x,theta_y,theta_z,eps,fn,fs_x,fs_y,m_x,m_y,m_z,rnb,bonded,failure,e_strain,e_slip,e_roll,"
        "e_twist,e_bond,e_exchange,work");
  CHECK(parse(r.out).size() == 37);
}

TEST_CASE(
    "3D golden: every composition breaks where docs/laws/spatial.md says, is elastic or at its limit, and "
    "work + exchange = stored + ledger per row",
    "[contact_path][3d][golden]") {
  const std::string path = GENERATE_REF(from_range(spatial_paths));
  const auto laws = golden_laws(path);
  CHECK(laws.size() == 84);  // 3 normal x (2 tangential x 4 rolling x 3 twisting + 4 rolling without twisting)
  for (const auto& [law, t] : laws) {
    INFO(path << " " << law);
    std::istringstream names(law);
    std::string normal, tangential, rolling, twisting;
    std::getline(names, normal, '/'), std::getline(names, tangential, '/'), std::getline(names, rolling, '/');
    std::getline(names, twisting, '/');
    const Spring3 springs[] = {
        {{"us_x", "us_y"}, {"fs_x", "fs_y"}, tangential == "none" ? 0 : ks, [](double fn) { return mu * fn; }},
        {{"theta_x", "theta_y"},
         {"m_x", "m_y"},
         rolling == "none" ? 0 : kr3,
         [](double fn) { return fn * radius / 4; }},
        {{"theta_z"}, {"m_z"}, twisting == "none" ? 0 : kt, [](double fn) { return 2.0 / 3 * mu * fn * radius; }}};
    const bool nonlinear = rolling == "nonlinear";
    const bool bonded_part[] = {tangential == "bonded", rolling == "simplified" || nonlinear, twisting == "bonded"};
    // The 3D Eq. 9 while bonded: the envelope at the largest bending theta_max, secant below it.
    const auto secant = [&](double theta_max, double fn, double strength) {
      const double theta0 = (strength + fn) / (kn * radius), m0 = (strength + fn) * radius / 4, m0r = fn * radius / 4;
      return theta_max <= theta0 ? kr3 : ((m0 - m0r) * std::pow(theta0 / theta_max, 3) + m0r) / theta_max;
    };
    const bool has_bond = normal != "linear" || bonded_part[0] || bonded_part[1] || bonded_part[2];
    // The break the docs give, from the elastic loads of the path: tension, the edge shear (named by its
    // larger share), rolling (the 3D Eq. 11, or Eq. 9's residual share).
    std::size_t b = t.size();
    std::string mode = "none";
    double theta_max = 0;
    for (std::size_t i = 0; i < t.size() && b == t.size(); ++i) {
      theta_max = std::max(theta_max, norm(t, springs[1].path, i));
      const double fn = kn * t["un"][i], fs = ks * norm(t, springs[0].path, i), mb = kr3 * norm(t, springs[1].path, i);
      const double shear = bonded_part[0] ? fs : 0,
                   twist = bonded_part[2] ? sqrt2 * kt * std::abs(t["theta_z"][i]) / radius : 0;
      if (normal != "linear" && -fn > rnb) {
        mode = "tension";
      } else if (shear + twist > rtb) {
        mode = shear >= twist ? "shear" : "twisting";
      } else if (nonlinear ? theta_max * std::cbrt(residual) > (t["rnb"][i] + fn) / (kn * radius)
                           : bonded_part[1] && mb > (sqrt2 * t["rnb"][i] + fn) * radius / 4) {
        mode = "rolling";
      }
      if (mode != "none") b = i;
    }
    CHECK((has_bond || b == t.size()));
    double bound = 0;
    theta_max = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      INFO("row " << i + 2);
      theta_max = std::max(theta_max, norm(t, springs[1].path, i));
      CHECK(t["bonded"][i] == (has_bond && i < b ? 1 : 0));
      CHECK(t.failure[i] == (i < b ? "none" : mode));
      const double fn = kn * t["un"][i];
      CHECK_THAT(t["fn"][i], WithinRel(fn, printed));
      for (std::size_t s = 0; s < 3; ++s) {
        const Spring3& spring = springs[s];
        const double limit = spring.limit(fn), load = norm(t, spring.load, i);
        const bool intact = bonded_part[s] && i < b;
        for (std::size_t c = 0; c < spring.path.size(); ++c) {
          const double q = t[spring.path[c]][i], dq = q - (i ? t[spring.path[c]][i - 1] : 0);
          const double f = t[spring.load[c]][i], before = i ? t[spring.load[c]][i - 1] : 0;
          if (intact) {
            const double k = s == 1 && nonlinear ? secant(theta_max, fn, t["rnb"][i]) : spring.k;
            CHECK_THAT(f, WithinRel(k * q, printed) || WithinAbs(0, 1e-12));
          } else if (i != b && load < limit * (1 - 1e-9)) {  // inside its limit: the step was elastic
            CHECK_THAT(f, WithinAbs(before + spring.k * dq, 1e-9 * std::max(limit, 1.0)));
          }
          if (i == b) bound += 0.5 * std::abs(before + spring.k * dq - f) * std::abs(dq);
        }
        if (!intact) CHECK(load <= limit * (1 + 1e-9) + 1e-15);
      }
      if (i == b) {
        bound += 0.5 * std::abs(fn - t["fn"][i]) * std::abs(t["un"][i] - (i ? t["un"][i - 1] : 0));
        const Spring3& broken = springs[mode == "shear" ? 0 : mode == "rolling" ? 1 : 2];
        CHECK_THAT(norm(t, broken.load, i), WithinRel(broken.limit(fn), printed));  // dropped onto its limit
      }
      const double balance =
          t["e_strain"][i] + t["e_slip"][i] + t["e_roll"][i] + t["e_twist"][i] + t["e_bond"][i] - t["e_exchange"][i];
      CHECK(std::abs(t["work"][i] - balance) <= bound + 1e-8 * std::abs(t["work"][i]) + 1e-15);
    }
  }
}

TEST_CASE("3D: the bundled paths break the bonded law where docs/laws/spatial.md says", "[contact_path][3d]") {
  const double fn = fn_compressed;
  SECTION("bend_oblique_to_break: rolling at |M_b| > (sqrt(2) R_nb + F_n) R / 4, then F_n R / 4 along the axis") {
    const Table t = run_spatial("bend_oblique_to_break.csv");
    const std::size_t b = first_broken(t);
    REQUIRE(b < t.size());
    CHECK(t.failure[b] == "rolling");
    const auto bending = [&](std::size_t i) { return std::hypot(t["theta_x"][i], t["theta_y"][i]); };
    const double strength = (sqrt2 * rnb + fn) * radius / 4;
    CHECK(kr3 * bending(b - 1) <= strength);
    CHECK(kr3 * bending(b) > strength);
    CHECK_THAT(t["m_x"][b], WithinRel(0.6 * fn * radius / 4, printed));
    CHECK_THAT(t["m_y"][b], WithinRel(0.8 * fn * radius / 4, printed));
  }
  SECTION("twist_to_break: twisting at |M_t| > R_tb R / sqrt(2), then (2/3) mu F_n R") {
    const Table t = run_spatial("twist_to_break.csv");
    const std::size_t b = first_broken(t);
    REQUIRE(b < t.size());
    CHECK(t.failure[b] == "twisting");
    CHECK(kt * t["theta_z"][b - 1] <= rtb * radius / sqrt2);
    CHECK(kt * t["theta_z"][b] > rtb * radius / sqrt2);
    CHECK_THAT(t["m_z"][b], WithinRel(2.0 / 3 * mu * fn * radius, printed));
    CHECK_THAT(t["e_bond"][b],
               WithinRel(0.5 * (std::pow(kt * t["theta_z"][b], 2) - std::pow(t["m_z"][b], 2)) / kt, printed));
  }
  SECTION("shear_twist_to_break: |F_s| + sqrt(2) |M_t| / R > R_tb, named shear by the larger share") {
    const Table t = run_spatial("shear_twist_to_break.csv");
    const std::size_t b = first_broken(t);
    REQUIRE(b < t.size());
    CHECK(t.failure[b] == "shear");
    const auto edge = [&](std::size_t i) {
      return ks * std::hypot(t["us_x"][i], t["us_y"][i]) + sqrt2 * kt * t["theta_z"][i] / radius;
    };
    CHECK(edge(b - 1) <= rtb);
    CHECK(edge(b) > rtb);
    CHECK_THAT(std::hypot(t["fs_x"][b], t["fs_y"][b]), WithinRel(mu * fn, printed));
  }
}

TEST_CASE("3D: --bond_radius, --rnb and --unbonded act as docs/laws/spatial.md says", "[contact_path][3d]") {
  SECTION("with R = 1e-4 m the bent bond survives 0.24 rad and unloads elastically with K_r = K_n R^2 / 4") {
    const double r = 1e-4, kr_r = kn * r * r / 4;
    REQUIRE((sqrt2 * rnb + fn_compressed) / (kn * r) > 0.24);
    const Table t = run_spatial("bend_oblique_to_break.csv", "--bond_radius 1e-4");
    for (std::size_t i = 0; i < t.size(); ++i) {
      CHECK(t["bonded"][i] == 1);
      CHECK_THAT(t["m_y"][i], WithinRel(kr_r * t["theta_y"][i], printed) || WithinAbs(0, 1e-12));
    }
    CHECK_THAT(t["work"].back(), WithinRel(0.5 * fn_compressed * compression, printed));  // all returned
  }
  SECTION("--rnb 5000 breaks the bent bond at (sqrt(2) 5000 + F_n) R / 4") {
    const Table t = run_spatial("bend_oblique_to_break.csv", "--rnb 5000");
    const std::size_t b = first_broken(t);
    REQUIRE(b < t.size());
    const double strength = (sqrt2 * 5000 + fn_compressed) * radius / 4;
    CHECK(kr3 * std::hypot(t["theta_x"][b - 1], t["theta_y"][b - 1]) <= strength);
    CHECK(kr3 * std::hypot(t["theta_x"][b], t["theta_y"][b]) > strength);
  }
  SECTION("--unbonded: M_t never exceeds (2/3) mu F_n R, and no bond is there to break") {
    const Table t = run_spatial("twist_to_break.csv", "--unbonded");
    for (std::size_t i = 0; i < t.size(); ++i) {
      CHECK(t["bonded"][i] == 0);
      CHECK(t.failure[i] == "none");
      CHECK(std::abs(t["m_z"][i]) <= 2.0 / 3 * mu * kn * t["un"][i] * radius * (1 + printed));
    }
  }
  SECTION("--tangential none: the twisting part is none by default, so no twisting moment") {
    const Table t = run_spatial("twist_to_break.csv", "--tangential none");
    for (std::size_t i = 0; i < t.size(); ++i) CHECK(t["m_z"][i] == 0);
  }
}

TEST_CASE("3D: a path on stdin with its columns in any order and an eps column gives the same output",
          "[contact_path][3d]") {
  const std::string expected = run_path("shear_twist_to_break.csv", "--dimension 3").out;
  std::istringstream in(slurp(paths + "/shear_twist_to_break.csv"));
  std::string line, permuted = "theta_z,us_y,eps,un,theta_x,us_x,theta_y\r\n";
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    REQUIRE(f.size() == 6);
    permuted += f[5] + "," + f[2] + ",0," + f[0] + "," + f[3] + "," + f[1] + "," + f[4] + "\r\n";
  }
  CHECK(run("--dimension 3 -", &permuted).out == expected);
}

TEST_CASE("3D: bad options and paths exit 2 with one message naming what and where", "[contact_path][3d][bad-input]") {
  const std::string twist = "'" + paths + "/twist_to_break.csv'", demo = "'" + paths + "/demo.csv'";
  SECTION("the dimension, and options of the other dimension") {
    expect_rejected(run("--dimension 4 " + twist), {"--dimension: '4' is not 2 or 3"});
    expect_rejected(run("--dimension " + twist + " 3"), {"is not 2 or 3"});
    expect_rejected(run(twist + " --dimension"), {"--dimension: missing value"});
    expect_rejected(run("--dimension 3 --dimension 2 " + twist), {"--dimension: given twice"});
    expect_rejected(run("--twisting bonded " + demo),
                    {"--twisting: the 2D laws have no twisting slot (give --dimension 3)"});
    expect_rejected(run("--bond_radius 1e-4 " + demo),
                    {"--bond_radius: parameter 'bond_radius' is read by 3D parts only (give --dimension 3)"});
    expect_rejected(run("--dimension 3 --width 4e-4 " + twist),
                    {"--width: parameter 'width' is read by 2D parts only, and this is --dimension 3"});
  }
  SECTION("parts: unknown, 2D only, a twisting part without a tangential part") {
    expect_rejected(run("--dimension 3 --twisting sideways " + twist),
                    {"--twisting: 'sideways' is not one of none|plastic|bonded"});
    expect_rejected(run("--dimension 3 --rolling softening " + twist),
                    {"--rolling: 'softening' is a 2D part; the 3D parts are none|plastic|simplified|nonlinear"});
    expect_rejected(run("--dimension 3 --tangential softening " + twist),
                    {"--tangential: 'softening' is a 2D part; the 3D parts are none|coulomb|bonded"});
    expect_rejected(run("--dimension 3 --normal hertz " + twist),
                    {"--normal: 'hertz' is not one of linear|bonded|softening"});
    expect_rejected(run("--dimension 3 --tangential none --twisting plastic " + twist),
                    {"--twisting: 'plastic' needs a tangential part (K_t = K_s R^2 / 2), and --tangential is 'none'"});
  }
  SECTION("parameters: read by no chosen part, out of range, or a derived quantity that is not finite") {
    expect_rejected(run("--dimension 3 --rolling none --twisting none --bond_radius 1e-4 " + twist),
                    {"--bond_radius: parameter 'bond_radius' is not read by the law normal=bonded tangential=bonded "
                     "rolling=none twisting=none damping=none (it is read by rolling=plastic|simplified|nonlinear, "
                     "twisting=plastic|bonded)"});
    expect_rejected(run("--dimension 3 --bond_radius 0 " + twist),
                    {"--bond_radius: invalid parameter 'bond_radius' = 0: must be finite and > 0"});
    expect_rejected(run("--dimension 3 --bond_radius 1e-200 " + twist),
                    {"--bond_radius: invalid parameter 'bond_radius' = 1e-200", "R^2 / 4"});
    expect_rejected(run("--dimension 3 --tangential coulomb --rolling plastic --twisting plastic --rtb 1 " + twist),
                    {"--rtb: parameter 'rtb' is not read", "(it is read by tangential=bonded, twisting=bonded)"});
  }
  SECTION("a 3D column in a 2D path, a 2D column in a 3D path, a missing or overflowing 3D column") {
    const std::string spatial = "un,us_x,us_y,theta_x,theta_y,theta_z\n0,0,0,0,0,0\n";
    expect_rejected(run("-", &spatial), {"<stdin>: line 1, column 2: unknown column 'us_x' (expected un, us, theta, "
                                         "eps; it is a column of a 3D path: give --dimension 3)"});
    expect_rejected(run("--dimension 3 " + demo),
                    {"demo.csv: line 1, column 2: unknown column 'us' (expected un, us_x, us_y, theta_x, theta_y, "
                     "theta_z, eps; it is a column of a 2D path, and this is --dimension 3)"});
    const std::string no_twist = "un,us_x,us_y,theta_x,theta_y\n0,0,0,0,0\n";
    expect_rejected(run("--dimension 3 -", &no_twist),
                    {"<stdin>: line 1: missing column 'theta_z' (the header needs un, us_x, us_y, theta_x, theta_y, "
                     "theta_z; eps is optional)"});
    const std::string empty;
    expect_rejected(run("--dimension 3 -", &empty),
                    {"<stdin>: empty input: expected a header line with un,us_x,us_y,theta_x,theta_y,theta_z[,eps]"});
    const std::string huge = "theta_z,un,us_x,us_y,theta_x,theta_y\n1e308,0,0,0,0,0\n";
    expect_rejected(run("--dimension 3 -", &huge),
                    {"<stdin>: line 2, column 1 (theta_z): '1e308' makes the spring force K_t theta_z"});
    const std::string bad = "un,us_x,us_y,theta_x,theta_y,theta_z\n0,0,0,0,x,0\n";
    expect_rejected(run("--dimension 3 -", &bad), {"<stdin>: line 2, column 5 (theta_y): 'x' is not a number"});
  }
}

TEST_CASE("3D: --help lists the 3D parts, twisting among them, and bond_radius", "[contact_path][3d]") {
  const Result help = run("--help");
  CHECK(help.status == 0);
  for (const char* line : {"  --twisting    none|plastic|bonded\n", "  --bond_radius R_b     m       default 0.0002",
                           "un,us_x,us_y,theta_x,theta_y,theta_z[,eps]"})
    CHECK_THAT(help.out, Contains(line));
}
