/// @brief The docs' quotes of a value the code declares: in prose, the value between two HTML comments,
/// `KIND:NAME` before it and `/KIND` after it, on one line (docs/README.md, "One place for each value"); the tests
/// that check the quotes against the code read them with doc_quotes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace formats {

/// One quote: its kind ("default", "range", "option"), the name it quotes, the text quoted and where; `closed` is
/// false for a marker its line does not close (the text is then empty).
struct DocQuote {
  std::string kind, name, text;
  bool closed = true;
};

/// The quotes of one of `kinds` on `line`, in order.
inline std::vector<DocQuote> doc_quotes(std::string_view line, const std::vector<std::string>& kinds) {
  std::vector<DocQuote> quotes;
  for (std::size_t at = line.find("<!-- "); at != std::string_view::npos; at = line.find("<!-- ", at + 1)) {
    const std::size_t colon = line.find(':', at), head_end = line.find(" -->", at);
    if (colon == std::string_view::npos || head_end == std::string_view::npos || colon > head_end) continue;
    DocQuote q{std::string(line.substr(at + 5, colon - at - 5)),
               std::string(line.substr(colon + 1, head_end - colon - 1)), "", true};
    bool wanted = false;
    for (const std::string& k : kinds) wanted = wanted || k == q.kind;
    if (!wanted) continue;
    const std::size_t text_end = line.find("<!-- /" + q.kind + " -->", head_end);
    q.closed = text_end != std::string_view::npos;
    if (q.closed) q.text = std::string(line.substr(head_end + 4, text_end - head_end - 4));
    quotes.push_back(q);
  }
  return quotes;
}

}  // namespace formats
