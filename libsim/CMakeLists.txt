# The simulator: the action-list script and the particle system that runs it.
add_library(shardkit_sim STATIC
  src/catalogue.cpp
  src/arg_reader.cpp
  src/parse_script.cpp
  src/script_error.cpp
  src/script_lexer.cpp
  src/script_args.cpp
  src/bind_args.cpp
  src/check_ranges.cpp
  src/script_parser.cpp
  src/script_settings.cpp
  src/suggest.cpp
  # the particle engine
  src/particles.cpp
  src/domains.cpp
  src/action_params.cpp
  src/actions.cpp
  src/actions_particle.cpp
  src/actions_group.cpp
  src/simulation.cpp)
target_include_directories(shardkit_sim PUBLIC include PRIVATE src)
target_link_libraries(shardkit_sim PUBLIC shardkit_model)
target_link_libraries(shardkit_sim PRIVATE shardkit_parallel)  # the engine's chunks run on it
# The fused particle loops select between computed values; GCC if-converts (and so
# vectorises) them only when it may assume floating-point traps are off. Values are
# unchanged: every operation still rounds as IEEE says (only exception flags could differ).
set_source_files_properties(src/actions_particle.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")

# Rigid pieces (the lead's part). The convex hull is libsim's only CGAL code; it is an
# object library of its own so CGAL's -frounding-math stays off the particle loops.
add_library(shardkit_sim_hull OBJECT src/convex_hull.cpp)
target_include_directories(shardkit_sim_hull PRIVATE src)
target_link_libraries(shardkit_sim_hull PRIVATE shardkit_model CGAL::CGAL)
target_sources(shardkit_sim PRIVATE src/rigid_body.cpp src/pieces.cpp src/parts_backend.cpp src/crack_neighbours.cpp src/domain_mesh.cpp src/simulate.cpp
  $<TARGET_OBJECTS:shardkit_sim_hull>)
target_link_libraries(shardkit_sim PRIVATE gmp mpfr)  # CGAL's exact fallback

# Contacts between pieces (issue 11): Bullet 3.24 in double precision, behind
# src/contacts/contact_world.h. Debian's BulletConfig.cmake defines no targets, so
# pkg-config finds it (../shared/notes/dependencies.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# HACD (convex decomposition) comes with Bullet's extras (libbullet-extras-dev), which
# ship no pkg-config file.
find_library(HACD_LIBRARY NAMES HACD-float64 REQUIRED)
find_path(HACD_INCLUDE_DIR hacdHACD.h PATH_SUFFIXES bullet/HACD REQUIRED)
add_library(shardkit_sim_contacts OBJECT src/contacts/contact_world.cpp src/contacts/statics.cpp
  src/contacts/glue.cpp src/contacts/resting.cpp src/contacts/convex_parts.cpp src/contacts/parallel_dispatch.cpp)
target_include_directories(shardkit_sim_contacts PRIVATE src)
target_include_directories(shardkit_sim_contacts SYSTEM PRIVATE ${HACD_INCLUDE_DIR})
target_compile_definitions(shardkit_sim_contacts PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(shardkit_sim_contacts PRIVATE shardkit_model shardkit_parallel PkgConfig::BULLET)
target_sources(shardkit_sim PRIVATE $<TARGET_OBJECTS:shardkit_sim_contacts>)
target_link_libraries(shardkit_sim PRIVATE PkgConfig::BULLET ${HACD_LIBRARY})
