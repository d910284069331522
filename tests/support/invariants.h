// Invariant checks shared by the tests: what every closed part must satisfy.
#pragma once

#include <gtest/gtest.h>

#include "shardkit/model.h"

namespace shardkit::test {

// Every directed edge appears exactly once and its reverse exactly once: a closed,
// consistently oriented 2-manifold (vertex-pinched meshes pass; so do Mesh parts).
::testing::AssertionResult IsClosedOriented(const Mesh& mesh);

double signed_volume(const Mesh& mesh);
double surface_area(const Mesh& mesh);

}  // namespace shardkit::test
