// examples/tools/formats/number.hpp: all of the text is one number, or it is not one.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "number.hpp"

TEST_CASE("parse_number reads a whole number in strtod syntax", "[formats][number]") {
  double v = 0;
  CHECK((formats::parse_number("6.2e8", v) && v == 6.2e8));
  CHECK((formats::parse_number("-0.25", v) && v == -0.25));
  CHECK((formats::parse_number("0x10", v) && v == 16));
  CHECK((formats::parse_number("1e999", v) && v == HUGE_VAL));  // overflow: +inf, for callers to refuse
  CHECK((formats::parse_number("nan", v) && std::isnan(v)));
}

TEST_CASE("parse_number refuses a text that is not all one number", "[formats][number]") {
  double v = 0;
  for (const std::string text : {"", "abc", "1e-4m", "3 ", "1,5", "--2"}) {
    INFO("text '" << text << "'");
    CHECK_FALSE(formats::parse_number(text, v));
  }
  // A NUL byte (a CSV field may hold one) ends no number early: "1\0" "2" is not the number 1.
  CHECK_FALSE(formats::parse_number(std::string("1\0"
                                                "2",
                                                3),
                                    v));
}
