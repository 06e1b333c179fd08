// libFuzzer target: the case-file reader (TOML parse, every section's typed keys, the resolved
// configuration and its hash). A ConfigError is the expected answer to bad input; any other
// exception, a crash or a sanitizer report is a finding.
#include "common/config/case_config.hpp"
#include "tests/fuzz/fuzz_targets/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = aero::fuzz::input_file(data, size, ".toml");
  try {
    (void)aero::config::load_case_config(path, {});
  } catch (const aero::config::ConfigError&) {
  }
  return 0;
}
