#pragma once
// The command line of every executable of the tool (the nodes through node_main.hpp, and the
// tools postprocess and run_summary): CLI11 parses, this file gives its errors in the tool's
// words, and converts values strictly (the whole word is the number: "5abc", " 5", "0x10" and
// "inf" are refused, with the flag and the word in the message).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/config/config_reader.hpp"

namespace CLI {
class App;
}

namespace aero::cli {

/// Thrown for a bad command line; every main prints it (with the usage) and exits 2
/// (ExitCode::usage, docs/exit_codes.md).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses argv[1..argc) into `app` (a CLI11 application whose options were added by the caller;
/// give it allow_extras() so that unknown flags reach the hints below). Throws UsageError for:
///  - CLI11's own errors, reworded: "--cycles needs a value", "--window needs 2 values",
///    "--help takes no value";
///  - a value that is itself a flag of `app` ("--run-dir --config x": the flag before it lost its
///    value): "--run-dir needs a value (got the flag --config)", or is empty ("--mach ''"), except
///    for the flags named in `may_be_empty` (e.g. run_summary's --log-suffix "");
///  - an unknown flag, with the closest known one: "unknown flag --cycels (did you mean --cycles?)";
///  - a stray word CLI11 did not take: "unexpected argument 'x' (flags start with --)".
void parse_command_line(CLI::App& app, int argc, const char* const* argv,
                        const std::vector<std::string>& may_be_empty = {});

/// "usage: " + `usage` (e.g. "postprocess RUN_DIR [options]"), then CLI11's list of the options
/// of `app` (without CLI11's own generic usage line).
[[nodiscard]] std::string help_text(const CLI::App& app, const std::string& usage);

/// The whole of `text` as a double (std::from_chars: no leading space, no trailing characters);
/// nullopt otherwise. "inf" and "nan" parse (check finiteness where it matters).
[[nodiscard]] std::optional<double> whole_double(const std::string& text);

/// `text`, the value of `flag` (given with its dashes, e.g. "--cycles"), as an int; UsageError
/// "--cycles 5abc: not an integer" or "...: integer out of range" otherwise.
[[nodiscard]] int integer_value(const std::string& flag, const std::string& text);

/// `text`, the value of `flag`, as one finite number in `range`; UsageError
/// "--mach 0.5,0.9: not a number (give one number, e.g. 0.8 or 1e-3)",
/// "--mach inf: not a finite number: give a number in [0.05, 10)" otherwise.
[[nodiscard]] double number_value(const std::string& flag, const std::string& text,
                                  const config::Range& range = config::Range::any());

}  // namespace aero::cli
