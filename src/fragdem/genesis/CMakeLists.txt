fragdem_module(genesis hcp_cluster.cpp flaws.cpp touching_pairs.cpp size_distribution.cpp random_fill.cpp
  # concrete aggregates (seed sec. 6.3.3): templates, grading, placement, labels, ITZ, voids
  convex_hull.cpp min_box.cpp aggregate_template.cpp synthetic_aggregates.cpp
  grading_curve.cpp aggregate_grading.cpp aggregate_placement.cpp aggregate_labels.cpp
  itz_bonds.cpp void_spheres.cpp concrete_specimen.cpp)
target_link_libraries(fragdem_genesis PUBLIC fragdem_core)

# CGAL (header-only, Debian libcgal-dev) for the convex hull of aggregate templates, in
# convex_hull.cpp only.  PRIVATE, as in measure/: its -frounding-math stays off the hot loops.
# The hull runs once per template file, never per step, and CGAL's templates compile slowly:
# -O1 keeps that one file's compile time down (CI builds the project three times).
find_package(CGAL REQUIRED)
target_link_libraries(fragdem_genesis PRIVATE CGAL::CGAL)
fragdem_cgal_source(convex_hull.cpp)
