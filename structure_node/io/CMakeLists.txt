# structure_io: file and mesh-generator I/O of the structure node (VTK .vtu output, Gmsh .msh
# reading and writing, Gmsh C++ API meshing). Kept out of structure_core.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)

add_library(structure_io vtu_writer.cpp msh_reader.cpp gmsh_wing_mesher.cpp)
target_include_directories(structure_io PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(structure_io PUBLIC structure_core aero_io PRIVATE ${GMSH_LIBRARY})
