#pragma once
// docs/configuration.md's key tables, generated from the sections' key tables
// (config/key_table.hpp), so that the documentation of a key is written once, where it is
// declared. In the file, each generated table stands between
//     <!-- generated from common/config/<section>_section.cpp: do not edit (build/bin/config_doc --update FILE) -->
//     <!-- end of the generated [<section>] table -->
// build/bin/config_doc --update FILE rewrites them; config_doc --check FILE exits 1 naming the
// section whose table is stale (ctest ConfigurationDocIsGenerated).
#include <string>
#include <vector>

#include "common/config/case_config.hpp"
#include "common/config/key_table.hpp"

namespace aero::config {

/// The Markdown table of `keys`: key, type, default, range, restart, [steady flow,] meaning [unit]
/// (the steady-flow column where a key of the section enters that hash).
std::string markdown_table(const std::vector<KeyDoc>& keys);

/// `doc` with every generated table rewritten from `sections` (config::declared_sections());
/// `stale` gets the sections whose table differed. Throws ConfigError when a section's markers
/// are missing or out of order.
std::string with_generated_tables(const std::string& doc, const std::vector<DeclaredSection>& sections,
                                  std::vector<std::string>* stale = nullptr);

}  // namespace aero::config
