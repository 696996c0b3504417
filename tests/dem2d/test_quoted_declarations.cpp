// Every value of a declaration the docs quote is the declaration's (docs/README.md, "One place for each
// value"): the declared parameters of the library's offered parts and the integrator's alpha. Checked: the rows
// of the pages' parameter tables (a row "| `NAME` | SYMBOL | unit | default | [range |] ...", or one naming
// `Parameters::NAME` with its unit and default among its cells), and the prose markers
// <!-- default:NAME -->TEXT<!-- /default --> and <!-- range:NAME -->TEXT<!-- /range -->.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "dem2d/local_damping.hpp"
#include "doc_quotes.hpp"
#include "microcontact/part_list.hpp"

namespace {

namespace mc = microcontact;

std::vector<const mc::ParameterDeclaration*> declarations() {
  static constexpr mc::ParameterList offered = mc::offered_parameters();
  std::vector<const mc::ParameterDeclaration*> all(offered.begin(), offered.end());
  all.push_back(&dem2d::parameters::local_damping);
  return all;
}

const mc::ParameterDeclaration* named(const std::string& name) {
  for (const mc::ParameterDeclaration* d : declarations())
    if (name == d->name) return d;
  return nullptr;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> c;
  for (std::size_t at = 2, end; at < row.size(); at = end + 3) {
    end = row.find(" | ", at);
    if (end == std::string::npos) end = row.size() - 2;
    c.push_back(row.substr(at, end - at));
  }
  return c;
}

/// The number a cell starts with ("4e-4 (the paper gives none)" -> 4e-4); NaN if none.
double leading_number(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() ? std::nan("") : v;
}

bool looks_like_range(const std::string& cell) {
  return cell.rfind("finite and", 0) == 0 || cell.rfind("in (", 0) == 0 || cell.rfind("in [", 0) == 0;
}

/// The problems of one page, each naming the page, the line and the declaration.
std::vector<std::string> misquotes(const std::filesystem::path& page) {
  std::vector<std::string> problems;
  std::ifstream in(page);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = page.string() + ":" + std::to_string(number) + ": ";
    for (const formats::DocQuote& q : formats::doc_quotes(line, {"default", "range"})) {
      const mc::ParameterDeclaration* d = named(q.name);
      if (!q.closed)
        problems.push_back(where + "marker " + q.kind + ":" + q.name + " is not closed by <!-- /" + q.kind +
                           " --> on its line");
      else if (!d)
        problems.push_back(where + "no declaration named '" + q.name + "'");
      else if (q.kind == "default" ? leading_number(q.text) != d->default_value : q.text != mc::range_text(d->range))
        problems.push_back(where + d->name + "'s " + q.kind + " is quoted as '" + q.text + "'");
    }
    if (line.rfind("| ", 0) != 0) continue;
    const std::vector<std::string> c = cells(line);
    const mc::ParameterDeclaration* d = nullptr;
    const std::size_t qualified = line.find("`Parameters::");
    if (c.size() >= 5 && c[0].size() > 2 && c[0].front() == '`' && c[0].back() == '`') {
      d = named(c[0].substr(1, c[0].size() - 2));
      if (d && c[1] != d->symbol) d = nullptr;  // another `name` of a table of its own (parts.md's Coupling)
    } else if (qualified != std::string::npos) {
      const std::size_t from = qualified + 13, to = line.find('`', from);
      const std::string name = line.substr(from, to - from);
      d = named(name);
      if (!d && name != "damping_no_tension") problems.push_back(where + "no declaration named '" + name + "'");
    }
    if (!d) continue;
    bool unit = false, value = false;
    for (const std::string& cell : c) {
      unit = unit || cell == d->unit;
      value = value || leading_number(cell) == d->default_value;
      if (looks_like_range(cell) && cell != mc::range_text(d->range))
        problems.push_back(where + d->name + "'s range is quoted as '" + cell + "'");
    }
    if (!unit) problems.push_back(where + d->name + "'s row lacks its unit '" + d->unit + "'");
    if (!value)
      problems.push_back(where + d->name + "'s row lacks its default " + mc::detail::shortest(d->default_value));
  }
  return problems;
}

}  // namespace

TEST_CASE("Docs: every quoted default and range of a declared parameter is its declaration's", "[docs]") {
  int pages = 0;
  std::vector<std::string> problems;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(MICROCONTACT_DOCS_DIR))
    if (entry.path().extension() == ".md") {
      const auto found = misquotes(entry.path());
      problems.insert(problems.end(), found.begin(), found.end());
      ++pages;
    }
  CHECK(pages > 10);
  for (const std::string& p : problems) FAIL_CHECK(p);
}

TEST_CASE("Docs: the quote check finds a wrong default, a wrong range and an unknown name", "[docs]") {
  const std::filesystem::path page = std::filesystem::temp_directory_path() / "microcontact_misquoted.md";
  std::ofstream(page) << "alpha <!-- default:damping -->0.5<!-- /default --> in "
                         "<!-- range:damping -->in [0, 1]<!-- /range -->, <!-- default:kx -->1<!-- /default -->\n"
                         "| mu | `Parameters::mu` | friction | 1 | 0.25 |\n"
                         "| `gf_n` | G_f^n | J | 2 | finite and >= 0 | fracture energy |\n"
                         "| `kn` | the normal tangent stiffness | N/m | after the normal part |\n"
                         "| K_s | `Parameters::ks` | tangential stiffness | N/m | 6.2e8 |\n";
  const std::vector<std::string> found = misquotes(page);
  std::filesystem::remove(page);
  REQUIRE(found.size() == 6);
  CHECK_THAT(found[0], Catch::Contains(":1: damping's default is quoted as '0.5'"));
  CHECK_THAT(found[1], Catch::Contains(":1: damping's range is quoted as 'in [0, 1]'"));
  CHECK_THAT(found[2], Catch::Contains(":1: no declaration named 'kx'"));
  CHECK_THAT(found[3], Catch::Contains(":2: mu's row lacks its default 0.3"));
  CHECK_THAT(found[4], Catch::Contains(":3: gf_n's range is quoted as 'finite and >= 0'"));
  CHECK_THAT(found[5], Catch::Contains(":3: gf_n's row lacks its default 1"));
}

// The full table of docs/laws/README.md: every offered parameter's row, with the parts that read it and its meaning.
TEST_CASE("Parameters: the docs' table is the declarations'", "[parameters][docs]") {
  std::ifstream page(MICROCONTACT_DOCS_DIR "/laws/README.md");
  REQUIRE(page);
  std::set<std::string> rows;
  for (std::string line; std::getline(page, line);)
    if (line.rfind("| `", 0) == 0) rows.insert(line);
  const auto readers = [](const mc::ParameterDeclaration& p) {
    std::string all;
    const auto add = [&](const char* slot, const std::string& names) {
      if (names.empty()) return;
      std::string listed = names;
      for (std::size_t at; (at = listed.find('|')) != std::string::npos;) listed.replace(at, 1, ", ");
      all += (all.empty() ? "" : "; ") + std::string(slot) + ": " + listed;
    };
    add("normal", mc::NormalParts::readers(p));
    add("tangential", mc::TangentialParts::readers(p));
    add("rolling", mc::RollingParts::readers(p));
    add("damping", mc::DampingParts::readers(p));
    return all;
  };
  for (const mc::ParameterDeclaration* declared : mc::offered_parameters()) {
    const mc::ParameterDeclaration& d = *declared;
    CAPTURE(d.name);
    std::vector<std::string> row;
    for (const auto& r : rows)
      if (cells(r).at(0) == std::string("`") + d.name + "`") row = cells(r);
    REQUIRE(row.size() == 7);
    CHECK(row[1] == d.symbol);
    CHECK(row[2] == d.unit);
    CHECK(std::stod(row[3]) == d.default_value);
    CHECK(row[4] == mc::range_text(d.range));
    std::string read_by = readers(d);
    if (read_by == "normal: linear, bonded, softening") read_by = "normal: every part";
    CHECK(row[5] == read_by);
    CHECK(row[6].rfind(d.meaning, 0) == 0);
  }
}
