# fluid_io: the fluid node's file formats (PLOT3D grids, VTK .vts, checkpoints), kept out of
# fluid_core.
add_library(fluid_io plot3d.cpp vtk_writer.cpp checkpoint.cpp)
target_link_libraries(fluid_io PUBLIC fluid_core aero_io)
