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

std::string first_line(const std::string& message) { return message.substr(0, message.find('\n')); }

std::string parse_error(const std::string& text) {
  Result<Script> script = parse_script(text, "test.txt");
  EXPECT_FALSE(script.ok()) << text;
  return script.ok() ? std::string() : first_line(script.error().message);
}

TEST(PiecesSimulate, ContactsTakeTheirSettingsByName) {
  Result<Script> on = parse_script("frames 1\ncontacts 1 friction=0.3 restitution=0.5 sleep=0 glue=1e4 crush=5e4\ngroup pieces\nend\n",
                                   "test.txt");
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_TRUE(on->contacts);
  EXPECT_EQ(on->contact.friction, 0.3);
  EXPECT_EQ(on->contact.restitution, 0.5);
  EXPECT_FALSE(on->contact.sleeping);
  EXPECT_EQ(on->contact.glue, 1e4);
  EXPECT_EQ(on->contact.crush, 5e4);
  Result<Script> plain = parse_script("frames 1\ncontacts 1 glue=1e4\ngroup pieces\nend\n", "test.txt");
  ASSERT_TRUE(plain.ok());
  EXPECT_LT(plain->contact.crush, 0) << "unset: 10 x glue, resolved by the contact world";
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 restitution=2\n"),
            "test.txt:2:24: contacts: restitution must be from 0 to 1, got 2");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 glue=-1\n"), "test.txt:2:17: contacts: glue must be finite and >= 0, got -1");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 crush=-5\n"), "test.txt:2:18: contacts: crush must be finite and >= 0, got -5");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 glue=inf\n"), "test.txt:2:17: contacts: glue must be finite and >= 0, got inf");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 frction=1\n"),
            "test.txt:2:12: contacts: unknown setting 'frction'; did you mean 'friction'?");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1 sleep=2\n"),
            "test.txt:2:18: contacts: sleep must be a whole number from 0 to 1, got 2");
  EXPECT_EQ(parse_error("frames 1\ncontacts friction=1\n"),
            "test.txt:2:10: contacts takes 0 or 1, then friction=, restitution=, sleep=, glue= or crush= settings");
}

TEST(PiecesSimulate, SceneryNamesAFileForTheFrontEndToRead) {
  Result<Script> s = parse_script(
      "frames 1\ncontacts 1\nscenery floor.glb  # the floor\n  scenery \"my terrain #2.glb\"\ngroup pieces\nend\n", "test.txt");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->scenery.size(), 2u);
  EXPECT_EQ(s->scenery[0].path, "floor.glb");
  EXPECT_EQ(s->scenery[0].at.line, 3);
  EXPECT_EQ(s->scenery[0].at.column, 9);
  EXPECT_EQ(s->scenery[1].path, "my terrain #2.glb");
  EXPECT_EQ(parse_error("frames 1\nscenery floor.glb\ngroup pieces\nend\n"),
            "test.txt:2:1: scenery is what pieces land on through contacts; add 'contacts 1'");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1\nscenery\n"), "test.txt:3:8: scenery needs a file, e.g. 'scenery floor.glb'");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1\nscenery \"a b.glb\" c.glb\n"),
            "test.txt:3:19: scenery takes one file; put each on its own line");
  EXPECT_EQ(parse_error("frames 1\ncontacts 1\ngroup pieces\n  scenery a.glb\nend\n"),
            "test.txt:4:3: 'scenery' is a script setting; put it outside groups");
}

// A terrain: a height field of 60 x 60 cells over [-3, 3]^2, two gentle waves.
double terrain_height(double x, double z) { return 0.15 * std::sin(2 * x) + 0.1 * std::cos(3 * z); }

Scenery terrain() {
  Scenery t;
  t.name = "terrain";
  const int n = 60;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -3 + 6.0 * i / n, z = -3 + 6.0 * j / n;
      t.mesh.positions.push_back({x, terrain_height(x, z), z});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.mesh.triangles.push_back({a, c, b});
      t.mesh.triangles.push_back({b, c, d});
    }
  t.mesh.triangle_material.assign(t.mesh.triangles.size(), 0);
  t.materials.emplace_back();
  return t;
}

TEST(PiecesSimulate, PiecesDroppedOnATerrainMeshEndAtRestAboveIt) {
  PartsScene parts;
  for (int k = 0; k < 9; ++k) {
    const double x = -1.0 + (k % 3), z = -1.0 + (k / 3);
    parts.parts.push_back(box_part("part_00" + std::to_string(k), {x, terrain_height(x, z) + 0.4, z}, 0.1, 0.1, 0.1, 1));
  }
  parts.scenery.push_back(terrain());
  // Friction above the waves' steepest slope (0.42), or the boxes slide down it.
  Track t = run("fps 30\nduration 5\nsubsteps 8\ncontacts 1 friction=0.6\ngroup pieces\n  Gravity (0, -9.81, 0)\n  Move\nend\n", parts);
  ASSERT_EQ(t.pieces.size(), 9u);
  const int last = t.frames - 1;
  for (std::size_t i = 0; i < 9; ++i) {
    const Vec3 end = t.pieces[i].translation[last];
    // Every corner above the terrain under it, within 1% of the box's size (the mesh
    // itself is within 0.2% of the waves).
    for (const Vec3& h : parts.parts[i].mesh.positions) {
      const Vec3 corner = end + rotate_by_matrix(t.pieces[i].rotation[last], h);
      EXPECT_GT(corner.y, terrain_height(corner.x, corner.z) - 0.006) << "piece " << i << " sank into the terrain";
    }
    EXPECT_LT(end.y - terrain_height(end.x, end.z), 0.2) << "piece " << i << " rests on the terrain, not in the air";
    EXPECT_LT(length(end - t.pieces[i].translation[last - 1]), 1e-5) << "piece " << i << " is at rest";
  }
}

TEST(PiecesSimulate, TheBounceDomainsComeBackAsMeshesToShow) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 2, 0}, 0.1, 0.1, 0.1, 1));
  Result<Script> script = parse_script(
      "frames 3\ncontacts 1\ngroup pieces\n  Gravity (0, -9.81, 0)\n"
      "  Bounce friction=0.5 resilience=0.2 fric_min_vel=0 domain=Plane((0, -1, 0), (0, 1, 0))\n"
      "  Bounce friction=0.5 resilience=0.2 fric_min_vel=0 domain=Sphere((3, 0, 0), 0.5)\n  Move\nend\n",
      "test.txt");
  ASSERT_TRUE(script.ok()) << script.error().message;
  Result<Simulated> done = simulate_scene(*script, &parts, {});
  ASSERT_TRUE(done.ok()) << done.error().message;
  ASSERT_EQ(done->colliders.size(), 2u);
  const Scenery& floor = done->colliders[0];
  EXPECT_EQ(floor.name, "collider_000");
  ASSERT_EQ(floor.mesh.triangles.size(), 2u);
  double lo = 1e9, hi = -1e9;
  for (const Vec3& p : floor.mesh.positions) {
    EXPECT_EQ(p.y, -1);
    lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  }
  EXPECT_NEAR(hi - lo, 20 * std::sqrt(3 * 0.2 * 0.2), 1e-9) << "20 times the parts' bounding box diagonal";
  EXPECT_GT(dot(floor.mesh.corner_normals[0], Vec3{0, 1, 0}), 0.99) << "facing up, out of the solid side";
  const Scenery& ball = done->colliders[1];
  EXPECT_EQ(ball.name, "collider_001");
  for (const Vec3& p : ball.mesh.positions) EXPECT_NEAR(length(p - Vec3{3, 0, 0}), 0.5, 1e-9);
  EXPECT_FALSE(ball.materials.at(0).double_sided);
  EXPECT_TRUE(floor.materials.at(0).double_sided);
}

TEST(PiecesSimulate, WithContactsADomainWithoutSurfaceIsNoCollider) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 2, 0}, 0.1, 0.1, 0.1, 1));
  Result<Script> script = parse_script(
      "frames 3\ncontacts 1\ngroup pieces\n  Bounce friction=0.5 resilience=0.2 fric_min_vel=0 domain=Point((0, 0, 0))\n"
      "  Move\nend\n",
      "test.txt");
  ASSERT_TRUE(script.ok()) << script.error().message;
  Result<Track> track = simulate(*script, &parts, {});
  ASSERT_FALSE(track.ok());
  EXPECT_EQ(first_line(track.error().message),
            "test.txt:4:3: Bounce: pieces collide with Plane, Box, Sphere, Cylinder, Cone, Disc, Rectangle and "
            "Triangle domains; this one has no surface to land on");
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

// The smoke of the seed's shot: a Pieces source emits only on pieces faster than its
// min_speed. A box at rest and one flying at 4 units a second: every puff (born at
// rest, so it stays where it was born) lies on the flying box's path, none on the
// resting box.
TEST(PiecesSimulate, SmokeComesOnlyFromFlyingPieces) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {0, 0.2, 0}, 0.2, 0.2, 0.2, 1));
  parts.parts.push_back(box_part("part_001", {3, 1, 0}, 0.2, 0.2, 0.2, 1));
  // dt = 1/240: a Jet of 960 for one step is 4 units a second.
  Track t = run(R"(fps 30
duration 1
substeps 8
group pieces
  at 0
    Jet Box((2, 0, -1), (4, 2, 1)) Point((960, 0, 0))
  end
  Move
end
group smoke
  Source 2000 Pieces(1.0)
  Move
end
)", parts);
  ASSERT_EQ(t.groups.size(), 1u);
  const ParticleSnapshot& last = t.groups[0].frames.back();
  ASSERT_GT(last.position.size(), 1000u);
  for (const Vec3& p : last.position) {
    EXPECT_GT(length(p - Vec3{0, 0.2, 0}), 2.5) << "a puff on the resting box";
    EXPECT_NEAR(p.y, 1, 0.2 + 1e-6) << "a puff off the flying box's path";
  }
}

// Pieces(min_speed, false): only pieces that have broken loose smoke, not an unbroken
// glued cluster flying past (a ship before it is hit). Two glued boxes fly at 4 units
// a second; a blast beside one at 0.5 s breaks their bond: no smoke before it, smoke
// after. With intact=true (the default) they smoke from the start.
TEST(PiecesSimulate, AnUnbrokenClusterDoesNotSmokeUntilItBreaks) {
  PartsScene parts;
  parts.parts.push_back(box_part("part_000", {-0.2, 1, 0}, 0.2, 0.2, 0.2, 1));
  parts.parts.push_back(box_part("part_001", {0.2, 1, 0}, 0.2, 0.2, 0.2, 1));
  parts.parts[0].neighbours = {{1, 0.16}};
  parts.parts[1].neighbours = {{0, 0.16}};
  auto script = [](const char* intact) {
    return std::string(R"(fps 30
duration 1
substeps 8
contacts 1 glue=1
group pieces
  at 0
    Jet Box((-1, 0, -1), (1, 2, 1)) Point((0, 0, -960))
  end
  at 0.5
    Explosion center=(0.7, 1, -2) magnitude=1000 sigma=0.3
  end
  Move
end
group smoke
  Source 2000 Pieces(1.0, )") + intact + ")\n  Move\nend\n";
  };
  for (const char* intact : {"false", "true"}) {
    Track t = run(script(intact), parts);
    ASSERT_EQ(t.groups.size(), 1u);
    ASSERT_EQ(t.frames, 30);
    const std::size_t before = t.groups[0].frames[14].position.size();  // t = 0.467 s
    const std::size_t after = t.groups[0].frames.back().position.size();
    const double gap = length(t.pieces[1].translation.back() - t.pieces[0].translation.back());
    EXPECT_GT(gap, 0.6) << "the blast broke the bond";
    if (std::string(intact) == "false") {
      EXPECT_EQ(before, 0u) << "the unbroken pair smoked";
      EXPECT_GT(after, 500u) << "its broken pieces do smoke";
    } else {
      EXPECT_GT(before, 500u) << "intact=true: every fast piece smokes";
    }
  }
}

}  // namespace
}  // namespace shardkit::sim
