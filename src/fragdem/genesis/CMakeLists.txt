fragdem_module(genesis hcp_cluster.cpp flaws.cpp touching_pairs.cpp size_distribution.cpp random_fill.cpp
  # concrete aggregates (seed sec. 6.3.3): templates, grading, placement, labels, ITZ, voids
  convex_hull.cpp min_box.cpp aggregate_template.cpp synthetic_aggregates.cpp
  aggregate_grading.cpp aggregate_placement.cpp aggregate_labels.cpp
  itz_bonds.cpp void_spheres.cpp concrete_specimen.cpp)
target_link_libraries(fragdem_genesis PUBLIC fragdem_core)

# CGAL (header-only, Debian libcgal-dev) for the convex hull of aggregate templates, in
# convex_hull.cpp only.  PRIVATE, as in measure/: its -frounding-math stays off the hot loops.
# The hull runs once per template file, never per step, and CGAL's templates compile slowly:
# -O1 keeps that one file's compile time down (CI builds the project three times).
find_package(CGAL REQUIRED)
target_link_libraries(fragdem_genesis PRIVATE CGAL::CGAL)
# Uninstrumented under the sanitizers, like measure/particle_shape.cpp.
if(FRAGDEM_SANITIZE)
  set_source_files_properties(convex_hull.cpp PROPERTIES COMPILE_OPTIONS "-O1;-fno-sanitize=address,undefined")
else()
  set_source_files_properties(convex_hull.cpp PROPERTIES COMPILE_OPTIONS "-O1")
endif()
# Its own options, so never part of a unity batch (CMake leaves such files out anyway).
set_source_files_properties(convex_hull.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
