#include "json_writer.hpp"

#include <cmath>
#include <iomanip>

#include "io/atomic_file.hpp"

namespace aero::fluid::io {

void write_json_numbers(const std::string& path, const std::vector<std::pair<std::string, double>>& values) {
  ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
    o << "{" << std::setprecision(12);
    for (std::size_t q = 0; q < values.size(); ++q) {
      o << (q ? ", " : "") << '"' << values[q].first << "\": ";
      if (std::isfinite(values[q].second)) o << values[q].second;
      else o << "null";
    }
    o << "}\n";
  });
}

}  // namespace aero::fluid::io
