# Cutting, caps, Voronoi cells, components, mass properties. CGAL lives only in the
# translation units that need it (exact_predicates, cap_triangulation and cells/*):
# it is the build's biggest cost.
add_library(shardkit_fracture STATIC
  src/exact_predicates.cpp
  src/cap_triangulation.cpp
  src/plane_cut.cpp
  src/components.cpp
  src/mass_properties.cpp
  src/mesh_topology.cpp
  src/weld.cpp
  src/work_mesh.cpp
  src/normals.cpp
  src/cap_attributes.cpp
  src/cap_simplify.cpp
  src/adjacency.cpp
  src/slice_planes.cpp
  src/cells/voronoi_complex.cpp
  src/cells/cell_clip.cpp
  src/cells/cell_points.cpp
  src/cells/cell_caps.cpp
  src/cells/voronoi_cut.cpp
  src/cells/seed_sampling.cpp
  src/fracture.cpp)
target_include_directories(shardkit_fracture PUBLIC include PRIVATE src)
target_link_libraries(shardkit_fracture PUBLIC shardkit_model PRIVATE shardkit_parallel CGAL::CGAL)
