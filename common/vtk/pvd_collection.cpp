#include "common/vtk/pvd_collection.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace aero::vtk {

std::string collection_text(const std::vector<CollectionEntry>& entries) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "  <Collection>\n";
  char buf[64];
  for (const auto& e : entries) {
    std::snprintf(buf, sizeof buf, "%.12g", e.time_s);
    s += "    <DataSet timestep=\"" + std::string(buf) + "\" group=\"\" part=\"0\" file=\"" + e.file + "\"/>\n";
  }
  return s + "  </Collection>\n</VTKFile>\n";
}

std::vector<CollectionEntry> scan_series(const std::string& dir, const std::string& prefix, const std::string& extension,
                                         long last_step, double dt_s) {
  std::vector<std::pair<long, std::string>> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() != prefix.size() + 6 + extension.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), 6);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long step = std::stol(digits);
    if (step <= last_step) found.emplace_back(step, name);
  }
  std::sort(found.begin(), found.end());
  std::vector<CollectionEntry> out;
  for (const auto& [step, name] : found) out.push_back({static_cast<double>(step) * dt_s, name});
  return out;
}

}  // namespace aero::vtk
