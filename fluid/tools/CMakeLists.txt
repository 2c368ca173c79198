# fluid/tools/: the fluid's command-line tools, built into build/bin/ (their
# names and place are interfaces: scripts and the validation tests call them).
#   cgrid        the C-grid of each frame of a shape sequence, with a quality report
#   sphere_wake  drag and wake length from a fluid.h5 (the validation cases' checks)
add_executable(cgrid cgrid.cpp)
target_link_libraries(cgrid PRIVATE cosim_grid cosim_common)

add_executable(sphere_wake sphere_wake.cpp)
target_link_libraries(sphere_wake PRIVATE cosim_common)
