// Keeps caps from growing when planes cut across earlier caps.
//
// A plane that crosses an earlier cap splits every one of that cap's long triangles
// and leaves a point on the seam where the two caps meet. Those points lie on the
// line where the two planes meet, and only the two caps use them, so they carry no
// shape. Left in, each later plane crosses more and more of them: 40 planes through
// a 100k-triangle statue made 8.3 million triangles. Here they are taken out of
// both caps, which are triangulated again.
#pragma once

#include <vector>

#include "shardkit/fracture/fracture.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

// Cap triangles carry material cap_base + the index of their plane. Returns how many
// vertices were removed. The result stays closed: both caps along a seam lose the
// same points. A cap whose new triangulation would need new points stays as it was.
std::size_t simplify_caps(WorkMesh& mesh, std::uint32_t cap_base, const std::vector<Plane>& planes);

}  // namespace shardkit::fracture::detail
