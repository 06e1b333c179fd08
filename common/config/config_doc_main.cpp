// config_doc: docs/configuration.md's key tables from the declarations of the keys
// (config/config_doc.hpp).
//   config_doc                 prints every generated table
//   config_doc --check FILE    exit 0 when FILE's tables are the generated ones, else 1 naming them
//   config_doc --update FILE   rewrites FILE's tables (atomically)
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "common/config/config_doc.hpp"
#include "common/io/atomic_file.hpp"

int main(int argc, char** argv) {
  using namespace aero::config;
  try {
    const auto sections = declared_sections();
    const std::string mode = argc > 1 ? argv[1] : "";
    if (argc == 1) {
      for (const auto& s : sections) std::printf("## [%s]\n\n%s\n", s.section.c_str(), markdown_table(s.keys).c_str());
      return 0;
    }
    if (argc != 3 || (mode != "--check" && mode != "--update")) {
      std::fputs("usage: config_doc [--check FILE | --update FILE]\n", stderr);
      return 2;
    }
    const std::string path = argv[2];
    std::ifstream f(path);
    if (!f) {
      std::fprintf(stderr, "config_doc: cannot read %s\n", path.c_str());
      return 3;
    }
    std::stringstream text;
    text << f.rdbuf();
    std::vector<std::string> stale;
    const std::string updated = with_generated_tables(text.str(), sections, &stale);
    if (mode == "--update") {
      if (!stale.empty()) aero::io::write_file_atomic(path, updated);
      std::printf("config_doc: %s: %zu table(s) rewritten\n", path.c_str(), stale.size());
      return 0;
    }
    if (stale.empty()) return 0;
    for (const auto& s : stale)
      std::fprintf(stderr,
                   "config_doc: %s: the [%s] table is not the one its keys declare (common/config/%s_section.cpp): "
                   "run build/bin/config_doc --update %s\n",
                   path.c_str(), s.c_str(), s.c_str(), path.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "config_doc: %s\n", e.what());
    return 1;
  }
}
