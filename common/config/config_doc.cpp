#include "common/config/config_doc.hpp"

#include "common/config/config_error.hpp"

namespace aero::config {

namespace {

std::string begin_marker(const std::string& section) {
  return "<!-- generated from common/config/" + section +
         "_section.cpp: do not edit (build/bin/config_doc --update FILE) -->";
}
std::string end_marker(const std::string& section) { return "<!-- end of the generated [" + section + "] table -->"; }

}  // namespace

std::string markdown_table(const std::vector<KeyDoc>& keys) {
  // The steady-flow column only where a key of the section defines the steady flow ([case], [fluid]).
  bool steady_column = false;
  for (const KeyDoc& k : keys) steady_column = steady_column || k.steady_flow == SteadyFlow::defines;
  std::string t = steady_column ? "| key | type | default | range | restart | steady flow | meaning |\n"
                                  "|---|---|---|---|---|---|---|\n"
                                : "| key | type | default | range | restart | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyDoc& k : keys) {
    std::string meaning = k.doc;
    if (!k.unit.empty()) meaning += " [" + k.unit + "]";
    t += "| `" + k.name + "` | " + k.type + " | " + k.default_text + " | " + k.range_text + " | " +
         (k.restart == Restart::may_change                   ? "may change"
          : k.restart == Restart::fixed_default_as_before    ? "fixed (default as before)"
          : k.restart == Restart::may_change_on_continuation ? "fixed; may change on a continuation"
                                                             : "fixed") +
         " | ";
    if (steady_column) t += std::string(k.steady_flow == SteadyFlow::defines ? "yes" : "no") + " | ";
    t += meaning + " |\n";
  }
  return t;
}

std::string with_generated_tables(const std::string& doc, const std::vector<DeclaredSection>& sections,
                                  std::vector<std::string>* stale) {
  std::string out = doc;
  for (const auto& s : sections) {
    const std::string b = begin_marker(s.section), e = end_marker(s.section);
    const auto at_b = out.find(b), at_e = out.find(e);
    if (at_b == std::string::npos || at_e == std::string::npos || at_e < at_b)
      throw ConfigError("the [" + s.section + "] table's markers are missing: the file needs the lines\n" + b + "\n" + e);
    const std::size_t from = at_b + b.size() + 1;  // after the marker's line break
    const std::string table = markdown_table(s.keys);
    if (out.compare(from, at_e - from, table) != 0) {
      if (stale) stale->push_back(s.section);
      out.replace(from, at_e - from, table);
    }
  }
  return out;
}

}  // namespace aero::config
