#pragma once
// A flat JSON object of numbers, written atomically: {"cl": 0.1, "iterations": 300, ...}.
#include <string>
#include <utility>
#include <vector>

namespace aero::fluid::io {

/// Writes {"key": value, ...} in the given order (non-finite values as null). Throws std::runtime_error.
void write_json_numbers(const std::string& path, const std::vector<std::pair<std::string, double>>& values);

}  // namespace aero::fluid::io
