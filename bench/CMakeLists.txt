# Benchmarks: programs that print their numbers (not tests), all in build/bin/bench/.
# bench/c9_drop (a script) runs the whole coupled case through build/bin/cosim.
function(cosim_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
endfunction()

# One coupling round trip through Participant, beside raw libzmq.
cosim_bench(coupling_latency coupling_latency.cpp cosim_coupler)
# The C-9 structure as the implicit coupling drives it, every integrator.
cosim_bench(structure_step_bench structure_step.cpp cosim_structure_model)
# One C-grid update of the inflating C-9 (its shape sequence from the source tree).
cosim_bench(grid_update_bench grid_update.cpp cosim_grid cosim_common)
target_compile_definitions(grid_update_bench PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One fluid step of the rigid C-9 with its grid update, and each of its kernels alone.
cosim_bench(fluid_step_bench fluid_step.cpp cosim_flow cosim_grid)
cosim_bench(fluid_kernels_bench fluid_kernels.cpp cosim_flow cosim_grid)
target_compile_definitions(fluid_kernels_bench PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
