fragdem_module(measure fragments.cpp shielding_layout.cpp grain_stress.cpp psd.cpp
               breakage_indices.cpp particle_shape.cpp)
target_link_libraries(fragdem_measure PUBLIC fragdem_world)

# CGAL (header-only, Debian libcgal-dev) for the minimum-volume bounding box in
# particle_shape.cpp.  PRIVATE, so its -frounding-math (needed by the exact-predicates kernel)
# stays off the engine's hot loops; the static library still passes GMP/MPFR on to the linker.
# CGAL_EIGEN3_ENABLED selects CGAL's Eigen-based traits for oriented_bounding_box; Eigen itself
# comes through fragdem_core.
find_package(CGAL REQUIRED)
target_link_libraries(fragdem_measure PRIVATE CGAL::CGAL)
target_compile_definitions(fragdem_measure PRIVATE CGAL_EIGEN3_ENABLED)
# The bounding-box search runs a few times per run, never per step, while CGAL's templates make
# this one file take minutes to compile at -O3: -O1 halves that (CI builds it three times).
fragdem_cgal_source(particle_shape.cpp)
