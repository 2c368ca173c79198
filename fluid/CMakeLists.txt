# fluid/: the ALE Navier-Stokes fluid solver (physics/: what every fluid
# shares, the turbulence closure and the distance to the sheet; grid/: the
# elliptic C-grid; flow/: the finite-volume flow solver, its wall conditions
# and loads, and the `fluid` executable; tools/: the cgrid and sphere_wake
# tools) and the fluid-side stub.
add_subdirectory(physics)
add_subdirectory(stubs)
add_subdirectory(grid)
add_subdirectory(flow)
add_subdirectory(tools)
