#pragma once
// A ParaView data collection (.pvd, VTK XML "Collection"): the files of one time series with the
// physical time of each, so that ParaView opens the whole series as one animation with the right
// time axis. Format: VTK File Formats, "Parallel File Formats / ParaView data (PVD)"
//   <VTKFile type="Collection" version="0.1"><Collection>
//     <DataSet timestep="T" group="" part="0" file="NAME"/> ...
// The files of a series are named <prefix><step, 6 digits><extension> in one folder (e.g.
// flow_step_000050.vts); the time of step n is n dt.
#include <string>
#include <vector>

namespace aero::vtk {

struct CollectionEntry {
  double time_s = 0.0;  ///< physical time [s]
  std::string file;     ///< relative to the .pvd's folder
};

/// The .pvd text of the entries, in the order given.
std::string collection_text(const std::vector<CollectionEntry>& entries);

/// The files `dir`/<prefix>NNNNNN<extension> with 0 <= NNNNNN <= last_step, sorted by step, with
/// time step * dt_s. (A restart overwrites the later files as it goes; those of a step after the
/// current one belong to the run before it and are left out.)
std::vector<CollectionEntry> scan_series(const std::string& dir, const std::string& prefix, const std::string& extension,
                                         long last_step, double dt_s);

}  // namespace aero::vtk
