// Parts through simulate(): rigid pieces against a floor, as a script runs them.
#include <cmath>

#include <gtest/gtest.h>

#include "rigid_body.h"
#include "shardkit/sim/simulate.h"

namespace shardkit::sim {
namespace {

// A box part of half-extents (a, b, c) centred at `at`, mass m, as fracture writes it.
Part box_part(const std::string& name, Vec3 at, double a, double b, double c, double m) {
  Part p;
  p.name = name;
  p.centre_of_mass = at;
  p.mass = m;
  p.volume = 8 * a * b * c;
  p.inertia = {m * (b * b + c * c) / 3, 0, 0, 0, m * (a * a + c * c) / 3, 0, 0, 0, m * (a * a + b * b) / 3};
  for (int i = 0; i < 8; ++i) p.mesh.positions.push_back({i & 1 ? a : -a, i & 2 ? b : -b, i & 4 ? c : -c});
  p.mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  p.mesh.triangle_material.assign(12, 0);
  p.closed = true;
  return p;
}

Track run(const std::string& text, const PartsScene& parts) {
  Result<Script> script = parse_script(text, "test.txt");
  EXPECT_TRUE(script.ok()) << (script.ok() ? "" : script.error().message);
  Result<Track> track = simulate(*script, &parts, {});
  EXPECT_TRUE(track.ok()) << (track.ok() ? "" : track.error().message);
  return track.ok() ? *track : Track{};
}

// The lowest corner of box piece `i` at frame f, above the plane y = 0.
double lowest_corner(const Track& t, const Part& part, std::size_t i, int f) {
  double lowest = 1e9;
  for (const Vec3& h : part.mesh.positions)
    lowest = std::min(lowest, (t.pieces[i].translation[f] + rotate_by_matrix(t.pieces[i].rotation[f], h)).y);
  return lowest;
}

const char* kFloorScript = R"(fps 30
duration 4
substeps 8
group pieces
  Gravity (0, -9.81, 0)
  Bounce friction=0.5 resilience=0.4 fric_min_vel=0.05 domain=Plane((0, 0, 0), (0, 1, 0))
  Move
end
)";

TEST(PiecesSimulate, ADroppedPieceStaysAboveTheFloorAndComesToRest) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 1.5, 0}, 0.5, 0.2, 0.4, 3));
  Track t = run(kFloorScript, parts);
  ASSERT_EQ(t.frames, 120);
  ASSERT_EQ(t.pieces.size(), 1u);
  for (int f = 0; f < t.frames; ++f) EXPECT_GE(lowest_corner(t, parts.parts[0], 0, f), -1e-9) << "frame " << f;
  // Free fall first: y = 1.5 - g t^2 / 2 until it lands (about 0.5 s).
  EXPECT_NEAR(t.pieces[0].translation[6].y, 1.5 - 0.5 * 9.81 * 0.2 * 0.2, 5e-3);
  // At rest on its large face at the end, and no longer moving.
  EXPECT_NEAR(t.pieces[0].translation[119].y, 0.2, 1e-3);
  EXPECT_EQ(t.pieces[0].translation[119], t.pieces[0].translation[110]);
}

TEST(PiecesSimulate, ATiltedPieceTipsOverAndSpins) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 1, 0}, 0.1, 0.6, 0.3, 1));  // tall and thin
  const std::string script = std::string(kFloorScript).replace(std::string(kFloorScript).find("group pieces\n"), 13,
                                                               "group pieces\n  at 0\n    RandomRotVelocity Point((0, 0, 2))\n  end\n");
  Track t = run(script, parts);
  ASSERT_EQ(t.frames, 120);
  for (int f = 0; f < t.frames; ++f) EXPECT_GE(lowest_corner(t, parts.parts[0], 0, f), -1e-9) << "frame " << f;
  // It ends lying down: its centre is lower than standing (0.6).
  EXPECT_LT(t.pieces[0].translation[119].y, 0.35);
  const Quat q = t.pieces[0].rotation[119];
  EXPECT_GT(std::abs(2 * std::acos(std::min(1.0, std::abs(q.w)))), 0.5);  // it turned
}

TEST(PiecesSimulate, SunkPiecesKeepTheirLastTransform) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 1, 0}, 0.1, 0.1, 0.1, 1));
  Track t = run("fps 10\nframes 20\ngroup pieces\n  Gravity (0, -9.81, 0)\n"
                "  Sink true Plane((0, 0, 0), (0, -1, 0))\n  Move\nend\n",
                parts);
  ASSERT_EQ(t.frames, 20);
  // Falls through y = 0; once wholly below, it stays where it was removed.
  EXPECT_LT(t.pieces[0].translation[19].y, 0);
  EXPECT_GT(t.pieces[0].translation[19].y, -0.1 - 0.6);  // within a step (about 0.5) of its top crossing 0
  EXPECT_EQ(t.pieces[0].translation[19], t.pieces[0].translation[15]);
}

// Defence in depth: simulate() itself refuses what its readers refuse, so a library
// caller's NaN or 3.4e38 never reaches CGAL's convex hull (GMP's mpq_set_d traps on
// non-finite numbers: the tester's SIGFPE) or the rigid bodies.
// `contacts 1`: the pieces collide (Bullet, contacts/contact_world.h). A box dropped
// onto another lands on it instead of passing through, and both end at rest on the
// floor, the lower one's bottom within 1% of its size of the floor.
TEST(PiecesSimulate, WithContactsAPieceLandsOnAnotherInsteadOfPassingThrough) {
  const std::string script = std::string("contacts 1\n") + kFloorScript;
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 0.2, 0}, 0.4, 0.2, 0.4, 3));
  parts.parts.push_back(box_part("part_001", {0.05, 1.2, 0}, 0.2, 0.2, 0.2, 1));
  for (bool contacts : {false, true}) {
    Track t = run(contacts ? script : std::string(kFloorScript), parts);
    ASSERT_EQ(t.pieces.size(), 2u);
    const int last = t.frames - 1;
    const double gap = lowest_corner(t, parts.parts[1], 1, last) - t.pieces[0].translation[last].y;
    if (contacts) {
      EXPECT_NEAR(gap, 0.2, 0.01) << "the small box rests on the big one's top";
      EXPECT_NEAR(lowest_corner(t, parts.parts[0], 0, last), 0, 0.008);
    } else {
      EXPECT_LT(gap, 0.0) << "without contacts the pieces pass through each other";
    }
  }
}

TEST(PiecesSimulate, ContactsTakeZeroOrOne) {
  Result<Script> script = parse_script("frames 1\ncontacts 2\n", "test.txt");
  ASSERT_FALSE(script.ok());
  EXPECT_EQ(script.error().message.substr(0, script.error().message.find('\n')),
            "test.txt:2:10: contacts must be a whole number from 0 to 1, got 2");
  Result<Script> on = parse_script(std::string("contacts 1\n") + kFloorScript, "test.txt");
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_TRUE(on->contacts);
}

TEST(PiecesSimulate, NonFiniteOrHugePartValuesAreInputErrors) {
  Result<Script> script = parse_script(kFloorScript, "test.txt");
  ASSERT_TRUE(script.ok());
  auto error_of = [&](const Part& part) {
    PartsScene parts;
    parts.parts.push_back(part);
    Result<Track> track = simulate(*script, &parts, {});
    EXPECT_FALSE(track.ok());
    if (track.ok()) return std::string();
    EXPECT_EQ(track.error().kind, ErrorKind::Input);
    return track.error().message;
  };
  const Part good = box_part("part_000", {0, 1.5, 0}, 0.5, 0.2, 0.4, 3);
  for (double bad : {std::nan(""), double(INFINITY)}) {
    Part p = good;
    p.mesh.positions[3].y = bad;
    EXPECT_EQ(error_of(p), "part 'part_000': vertex 3 has a non-finite coordinate (NaN or Inf)");
  }
  Part huge = good;
  huge.mesh.positions[5].z = 3.4e38;
  EXPECT_EQ(error_of(huge), "part 'part_000': vertex 5 has a coordinate beyond 1e18");
  Part mass = good;
  mass.mass = INFINITY;
  EXPECT_EQ(error_of(mass), "part 'part_000': mass, volume, area or inertia is NaN or infinite");
  Part centre = good;
  centre.centre_of_mass.x = 1e300;
  EXPECT_EQ(error_of(centre), "part 'part_000': centre of mass is NaN, infinite or beyond 1e18");
}

}  // namespace
}  // namespace shardkit::sim
