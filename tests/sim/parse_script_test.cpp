// The action-list script language: what parse_script() builds, and its messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "arg_reader.h"
#include "shardkit/sim/script.h"

namespace shardkit::sim {
namespace {

// The language's example: globals, the pieces group, a smoke group with a source
// state, and timed blocks.
const char* kExample = R"(# Shardkit action-list script.
fps 30
duration 3.0
substeps 4
seed 7

group pieces
  Gravity (0, -9.81, 0)
  Bounce 0.3 0.5 0.05 Plane((0,0,0), (0,1,0))
  Move
end

group smoke capacity=20000
  source velocity=Blob((0,1,0), 0.3) color=(0.6,0.6,0.6) alpha=0.8 size=0.05
  Source 200 Pieces(1.0)
  TargetColor (0.2,0.2,0.2) 0.0 0.5
  TargetSize (0.4,0.4,0.4) 0.3
  KillOld 2.5
  Move
end

group debris capacity=1000
  at 0.5                                  # once
    Explosion (0,0,0) magnitude=40 sigma=0.5 velocity=8
  end
  during 0.0 1.0
    Source rate=300 domain=Sphere((0,1,0), 0.2)
  end
  Move
end
)";

Script parse_ok(const std::string& text) {
  Result<Script> r = parse_script(text, "s.txt");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : Script{};
}

// A script with one group around `body`, for tests about actions.
std::string in_group(const std::string& body) { return "frames 10\ngroup g capacity=10\n" + body + "\nend\n"; }

// By value: callers pass the temporary that parse_ok() returns.
ActionCall only_action(const Script& s) {
  if (s.groups.empty() || s.groups[0].steps.empty()) return {};
  return std::get<ActionCall>(s.groups[0].steps[0]);
}

// A call's arguments by their catalogue names, as the engine reads them.
detail::ArgReader named(const ActionCall& call) { return detail::ArgReader(call); }
detail::ArgReader named(const DomainSpec& spec) { return detail::ArgReader(spec); }

std::string error_of(const std::string& text) {
  Result<Script> r = parse_script(text, "s.txt");
  if (r.ok()) return "(parsed without error)";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().message;
}

TEST(ParseScript, ExampleGlobals) {
  Script s = parse_ok(kExample);
  EXPECT_EQ(s.fps, 30);
  EXPECT_EQ(s.frames, 90);
  EXPECT_EQ(s.substeps, 4);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.time_step(), 1.0 / 120);
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[0].name, "pieces");
  EXPECT_EQ(s.groups[1].name, "smoke");
  EXPECT_EQ(s.groups[2].name, "debris");
}

TEST(ParseScript, ExamplePiecesGroup) {
  Script s = parse_ok(kExample);
  const GroupSpec& g = s.groups.at(0);
  EXPECT_TRUE(g.pieces);
  EXPECT_EQ(g.capacity, 0u);
  EXPECT_EQ(g.at.line, 7);
  EXPECT_EQ(g.at.column, 1);
  ASSERT_EQ(g.steps.size(), 3u);
  const auto& gravity = std::get<ActionCall>(g.steps[0]);
  EXPECT_EQ(gravity.kind, ActionKind::Gravity);
  EXPECT_EQ(named(gravity).vector("direction"), (Vec3{0, -9.81, 0}));
  EXPECT_EQ(gravity.at.line, 8);
  EXPECT_EQ(gravity.at.column, 3);
  const auto& bounce = std::get<ActionCall>(g.steps[1]);
  ASSERT_EQ(bounce.args.size(), 4u);
  EXPECT_EQ(named(bounce).number("friction"), 0.3);
  EXPECT_EQ(named(bounce).number("resilience"), 0.5);
  EXPECT_EQ(named(bounce).number("fric_min_vel"), 0.05);
  const DomainSpec& plane = named(bounce).domain("domain");
  EXPECT_EQ(plane.kind, DomainKind::Plane);
  EXPECT_EQ(named(plane).vector("point"), (Vec3{0, 0, 0}));
  EXPECT_EQ(named(plane).vector("normal"), (Vec3{0, 1, 0}));
  EXPECT_EQ(plane.at.line, 9);
  EXPECT_EQ(plane.at.column, 23);
  const auto& move = std::get<ActionCall>(g.steps[2]);
  EXPECT_EQ(move.kind, ActionKind::Move);
  EXPECT_TRUE(named(move).flag("move_velocity"));
  EXPECT_TRUE(named(move).flag("move_rotational_velocity"));
}

TEST(ParseScript, ExampleSmokeGroupAndSourceState) {
  Script s = parse_ok(kExample);
  const GroupSpec& g = s.groups.at(1);
  EXPECT_FALSE(g.pieces);
  EXPECT_EQ(g.capacity, 20000u);
  EXPECT_EQ(g.source.velocity.kind, DomainKind::Blob);
  EXPECT_EQ(named(g.source.velocity).vector("center"), (Vec3{0, 1, 0}));
  EXPECT_EQ(named(g.source.velocity).number("sigma"), 0.3);
  EXPECT_EQ(g.source.rot_velocity.kind, DomainKind::Point);  // defaults stay
  EXPECT_EQ(named(g.source.rot_velocity).vector("point"), (Vec3{0, 0, 0}));
  EXPECT_EQ(named(g.source.up).vector("point"), (Vec3{0, 1, 0}));
  EXPECT_EQ(g.source.color, (Vec3{0.6, 0.6, 0.6}));
  EXPECT_EQ(g.source.alpha, 0.8);
  EXPECT_EQ(g.source.size, 0.05);
  EXPECT_EQ(g.source.age, 0);
  EXPECT_EQ(g.source.mass, 1);
  ASSERT_EQ(g.steps.size(), 5u);
  const auto& source = std::get<ActionCall>(g.steps[0]);
  EXPECT_EQ(named(source).number("rate"), 200);
  EXPECT_EQ(named(source).domain("domain").kind, DomainKind::Pieces);
  EXPECT_EQ(named(named(source).domain("domain")).number("min_speed"), 1.0);
  const auto& color = std::get<ActionCall>(g.steps[1]);
  EXPECT_EQ(named(color).vector("color"), (Vec3{0.2, 0.2, 0.2}));
  EXPECT_EQ(named(color).number("alpha"), 0.0);
  EXPECT_EQ(named(color).number("scale"), 0.5);
  const auto& kill = std::get<ActionCall>(g.steps[3]);
  EXPECT_EQ(named(kill).number("age_limit"), 2.5);
  EXPECT_FALSE(named(kill).flag("kill_less_than"));
}

TEST(ParseScript, ExampleTimedBlocks) {
  Script s = parse_ok(kExample);
  const GroupSpec& g = s.groups.at(2);
  ASSERT_EQ(g.steps.size(), 3u);
  const auto& at = std::get<TimedBlock>(g.steps[0]);
  EXPECT_TRUE(at.once);
  EXPECT_EQ(at.start, 0.5);
  EXPECT_EQ(at.end, 0.5);
  EXPECT_EQ(at.at.line, 23);
  ASSERT_EQ(at.actions.size(), 1u);
  const ActionCall& blast = at.actions[0];
  EXPECT_EQ(blast.kind, ActionKind::Explosion);
  ASSERT_EQ(blast.args.size(), 6u);
  EXPECT_EQ(named(blast).vector("center"), (Vec3{0, 0, 0}));
  EXPECT_EQ(named(blast).number("radius"), 0.0);  // default
  EXPECT_EQ(named(blast).number("magnitude"), 40.0);
  EXPECT_EQ(named(blast).number("sigma"), 0.5);
  EXPECT_EQ(named(blast).number("epsilon"), 1e-3);  // default
  EXPECT_EQ(named(blast).number("velocity"), 8.0);
  const auto& during = std::get<TimedBlock>(g.steps[1]);
  EXPECT_FALSE(during.once);
  EXPECT_EQ(during.start, 0.0);
  EXPECT_EQ(during.end, 1.0);
  ASSERT_EQ(during.actions.size(), 1u);
  const DomainSpec& sphere = named(during.actions[0]).domain("domain");
  EXPECT_EQ(named(during.actions[0]).number("rate"), 300);
  EXPECT_EQ(sphere.kind, DomainKind::Sphere);
  EXPECT_EQ(named(sphere).number("outer_radius"), 0.2);
  EXPECT_EQ(named(sphere).number("inner_radius"), 0.0);  // default
  EXPECT_EQ(std::get<ActionCall>(g.steps[2]).kind, ActionKind::Move);
}

TEST(ParseScript, GlobalDefaultsAndFramesFromDuration) {
  Script s = parse_ok("frames 12\ngroup g\nend\n");
  EXPECT_EQ(s.fps, 30);
  EXPECT_EQ(s.frames, 12);
  EXPECT_EQ(s.substeps, 1);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.groups[0].capacity, 100000u);  // the documented default
  EXPECT_EQ(parse_ok("duration 0.1\ngroup g\nend\n").frames, 3);           // 3.0000000000000004
  EXPECT_EQ(parse_ok("fps 2\nduration 1.25\ngroup g\nend\n").frames, 3);   // 2.5 rounds up
  EXPECT_EQ(parse_ok("duration 1.2\nfps 2\ngroup g\nend\n").frames, 2);    // fps may come later
  EXPECT_EQ(parse_ok("seed 18446744073709551615\nframes 1\ngroup g\nend").seed, UINT64_MAX);
}

TEST(ParseScript, PositionalNamedAndDefaultArguments) {
  ActionCall a = only_action(parse_ok(in_group("OrbitPoint (1,2,3) max_radius=5")));
  ASSERT_EQ(a.args.size(), 4u);
  EXPECT_EQ(named(a).vector("center"), (Vec3{1, 2, 3}));
  EXPECT_EQ(named(a).number("magnitude"), 1.0);
  EXPECT_EQ(named(a).number("epsilon"), 1e-3);
  EXPECT_EQ(named(a).number("max_radius"), 5.0);
  ActionCall b = only_action(parse_ok(in_group("Damping 0.9 0.8 0.7 0.1")));
  EXPECT_EQ(named(b).vector("damping"), (Vec3{0.9, 0.8, 0.7}));
  EXPECT_EQ(named(b).number("min_velocity"), 0.1);
  EXPECT_TRUE(std::isinf(named(b).number("max_velocity")));
  ActionCall c = only_action(parse_ok(in_group("Damping max_velocity=inf damping=(1 1 1) min_velocity=2")));
  EXPECT_EQ(named(c).vector("damping"), (Vec3{1, 1, 1}));
  EXPECT_EQ(named(c).number("min_velocity"), 2.0);
  EXPECT_TRUE(std::isinf(named(c).number("max_velocity")));
}

TEST(ParseScript, VectorForms) {
  for (const char* line : {"Gravity 0 -9.81 0", "Gravity (0 -9.81 0)", "Gravity (0, -9.81, 0)",
                           "Gravity direction=(0,-9.81,0)", "Gravity 0, -9.81, 0", "Gravity ( 0 , -981e-2 , +0 )",
                           "Gravity (-0.0e0, -.981E1, 0.)"}) {
    ActionCall a = only_action(parse_ok(in_group(line)));
    EXPECT_EQ(named(a).vector("direction"), (Vec3{0, -9.81, 0})) << line;
  }
}

TEST(ParseScript, Flags) {
  ActionCall move = only_action(parse_ok(in_group("Move false 1")));
  EXPECT_FALSE(named(move).flag("move_velocity"));
  EXPECT_TRUE(named(move).flag("move_rotational_velocity"));
  ActionCall kill = only_action(parse_ok(in_group("KillOld 1 kill_less_than=true")));
  EXPECT_TRUE(named(kill).flag("kill_less_than"));
  ActionCall sink = only_action(parse_ok(in_group("Sink 0 Sphere((0,0,0), 1)")));
  EXPECT_FALSE(named(sink).flag("kill_inside"));
}

TEST(ParseScript, NestedUnion) {
  ActionCall a = only_action(parse_ok(
      in_group("RandomVelocity Union(Sphere((0,0,0), 2, 1), Box((0,0,0), (1,1,1)) Union(Point(1 2 3)))")));
  const DomainSpec& u = named(a).domain("domain");
  EXPECT_EQ(u.kind, DomainKind::Union);
  EXPECT_TRUE(u.args.empty());
  ASSERT_EQ(u.members.size(), 3u);
  EXPECT_EQ(u.members[0].kind, DomainKind::Sphere);
  EXPECT_EQ(named(u.members[0]).number("outer_radius"), 2.0);
  EXPECT_EQ(named(u.members[0]).number("inner_radius"), 1.0);
  EXPECT_EQ(u.members[1].kind, DomainKind::Box);
  EXPECT_EQ(named(u.members[1]).vector("e1"), (Vec3{1, 1, 1}));
  ASSERT_EQ(u.members[2].members.size(), 1u);
  EXPECT_EQ(named(u.members[2].members[0]).vector("point"), (Vec3{1, 2, 3}));
  EXPECT_EQ(u.members[2].at.column, 67);
}

TEST(ParseScript, CommentsBlankLinesCrlfAndTabs) {
  Script s = parse_ok("# a comment\r\n\r\n  \t \r\nframes 5 # trailing\r\ngroup\tg\r\n\tGravity\t0 1 0#no space\r\nend\r\n");
  EXPECT_EQ(s.frames, 5);
  ASSERT_EQ(s.groups.size(), 1u);
  ActionCall a = only_action(s);
  EXPECT_EQ(named(a).vector("direction"), (Vec3{0, 1, 0}));
  EXPECT_EQ(a.at.line, 6);
  EXPECT_EQ(a.at.column, 2);
}

TEST(ParseScript, SourceLinesMergeAndBareVectorIsPoint) {
  Script s = parse_ok(in_group("source velocity=(1,2,3) up=Point((0,0,1))\nsource mass=2 age=-1 rot_velocity=Sphere((0,0,0),1)"));
  const SourceState& st = s.groups[0].source;
  EXPECT_EQ(st.velocity.kind, DomainKind::Point);
  EXPECT_EQ(named(st.velocity).vector("point"), (Vec3{1, 2, 3}));
  EXPECT_EQ(named(st.up).vector("point"), (Vec3{0, 0, 1}));
  EXPECT_EQ(st.rot_velocity.kind, DomainKind::Sphere);
  EXPECT_EQ(st.mass, 2);
  EXPECT_EQ(st.age, -1);
  EXPECT_EQ(st.size, 1);  // untouched default
}

TEST(ParseScript, StepsKeepScriptOrder) {
  Script s = parse_ok(in_group("Move\nduring 1 inf\n  Gravity 0 1 0\nend\nKillOld 3\nat 0\nend"));
  const auto& steps = s.groups[0].steps;
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(std::get<ActionCall>(steps[0]).kind, ActionKind::Move);
  EXPECT_TRUE(std::isinf(std::get<TimedBlock>(steps[1]).end));
  EXPECT_EQ(std::get<ActionCall>(steps[2]).kind, ActionKind::KillOld);
  EXPECT_TRUE(std::get<TimedBlock>(steps[3]).actions.empty());
}

// --- Error messages: all three lines, exactly.

TEST(ParseScriptErrors, UnknownActionSuggestsNearest) {
  EXPECT_EQ(error_of(in_group("  Gravty (0,-9.81,0)")),
            "s.txt:3:3: unknown action 'Gravty'; did you mean 'Gravity'?\n"
            "  Gravty (0,-9.81,0)\n"
            "  ^");
  EXPECT_EQ(error_of(in_group("  Explosin (0,0,0) 1 10 0.5")),
            "s.txt:3:3: unknown action 'Explosin'; did you mean 'Explosion'?\n"
            "  Explosin (0,0,0) 1 10 0.5\n"
            "  ^");
  EXPECT_EQ(error_of(in_group("gravity 0 1 0")),  // case differs only
            "s.txt:3:1: unknown action 'gravity'; did you mean 'Gravity'?\n"
            "gravity 0 1 0\n"
            "^");
  EXPECT_EQ(error_of(in_group("Frobnicate")),
            "s.txt:3:1: unknown action 'Frobnicate'\n"
            "Frobnicate\n"
            "^");
}

TEST(ParseScriptErrors, UnknownKeywordSuggestsNearest) {
  EXPECT_EQ(error_of("fsp 30\n"),
            "s.txt:1:1: unknown keyword 'fsp'; did you mean 'fps'?\n"
            "fsp 30\n"
            "^");
  EXPECT_EQ(error_of(in_group("sorce size=1")),
            "s.txt:3:1: unknown keyword 'sorce'; did you mean 'source'?\n"
            "sorce size=1\n"
            "^");
}

TEST(ParseScriptErrors, UnknownDomainSuggestsNearest) {
  EXPECT_EQ(error_of(in_group("  Bounce 0.3 0.5 0.05 Plan((0,0,0), (0,1,0))")),
            "s.txt:3:23: unknown domain 'Plan'; did you mean 'Plane'?\n"
            "  Bounce 0.3 0.5 0.05 Plan((0,0,0), (0,1,0))\n"
            "                      ^");
}

TEST(ParseScriptErrors, WrongType) {
  EXPECT_EQ(error_of(in_group("  Gravity 9.8")),
            "s.txt:3:11: Gravity: parameter 'direction' expects a vector (x, y, z), got the number 9.8\n"
            "  Gravity 9.8\n"
            "          ^");
  EXPECT_EQ(error_of(in_group("KillOld (1,2,3)")),
            "s.txt:3:9: KillOld: parameter 'age_limit' expects a number, got the vector (1,2,3)\n"
            "KillOld (1,2,3)\n"
            "        ^");
  EXPECT_EQ(error_of(in_group("Move 2")),
            "s.txt:3:6: Move: parameter 'move_velocity' expects a flag (true or false), got the number 2\n"
            "Move 2\n"
            "     ^");
  EXPECT_EQ(error_of(in_group("Gravity direction=0 1 0")),
            "s.txt:3:19: Gravity: parameter 'direction' expects a vector (x, y, z), got the number 0; a named "
            "vector needs parentheses: direction=(x, y, z)\n"
            "Gravity direction=0 1 0\n"
            "                  ^");
  EXPECT_EQ(error_of(in_group("RandomVelocity (0,1,0)")),
            "s.txt:3:16: RandomVelocity: parameter 'domain' expects a domain, got the vector (0,1,0)\n"
            "RandomVelocity (0,1,0)\n"
            "               ^");
}

TEST(ParseScriptErrors, MissingRequiredParameter) {
  EXPECT_EQ(error_of(in_group("  Bounce 0.3 0.5")),
            "s.txt:3:3: Bounce: missing parameter 'domain'\n"
            "  Bounce 0.3 0.5\n"
            "  ^");
  EXPECT_EQ(error_of(in_group("Source 10 Sphere(outer_radius=1)")),
            "s.txt:3:11: Sphere: missing parameter 'center'\n"
            "Source 10 Sphere(outer_radius=1)\n"
            "          ^");
}

TEST(ParseScriptErrors, UnknownNamedParameter) {
  EXPECT_EQ(error_of(in_group("Explosion (0,0,0) magnitute=40 sigma=0.5")),
            "s.txt:3:19: Explosion: unknown parameter 'magnitute'; did you mean 'magnitude'?\n"
            "Explosion (0,0,0) magnitute=40 sigma=0.5\n"
            "                  ^");
}

TEST(ParseScriptErrors, DuplicateParameter) {
  EXPECT_EQ(error_of(in_group("Gravity (0,1,0) direction=(0,2,0)")),
            "s.txt:3:17: Gravity: parameter 'direction' is given twice\n"
            "Gravity (0,1,0) direction=(0,2,0)\n"
            "                ^");
}

TEST(ParseScriptErrors, TooManyArguments) {
  EXPECT_EQ(error_of(in_group("Move true true false")),
            "s.txt:3:16: Move: too many arguments; its parameters are move_velocity, move_rotational_velocity\n"
            "Move true true false\n"
            "               ^");
}

TEST(ParseScriptErrors, PositionalAfterNamed) {
  EXPECT_EQ(error_of(in_group("KillOld age_limit=1 true")),
            "s.txt:3:21: KillOld: a positional argument cannot follow named ones\n"
            "KillOld age_limit=1 true\n"
            "                    ^");
}

TEST(ParseScriptErrors, OutOfRange) {
  EXPECT_EQ(error_of(in_group("Source 10 Sphere((0,0,0), -1)")),
            "s.txt:3:27: Sphere: outer_radius must be >= 0, got -1\n"
            "Source 10 Sphere((0,0,0), -1)\n"
            "                          ^");
  EXPECT_EQ(error_of(in_group("Source 10 Sphere((0,0,0), 1, inner_radius=2)")),
            "s.txt:3:30: Sphere: inner_radius must be <= outer_radius (1), got 2\n"
            "Source 10 Sphere((0,0,0), 1, inner_radius=2)\n"
            "                             ^");
  EXPECT_EQ(error_of(in_group("Bounce 0 1 0 Plane((0,0,0), (0,0,0))")),
            "s.txt:3:29: Plane: normal must not be (0, 0, 0)\n"
            "Bounce 0 1 0 Plane((0,0,0), (0,0,0))\n"
            "                            ^");
  EXPECT_EQ(error_of(in_group("Damping (0.5, 1.5, 0.5)")),
            "s.txt:3:9: Damping: damping components must be in [0, 1], got (0.5, 1.5, 0.5)\n"
            "Damping (0.5, 1.5, 0.5)\n"
            "        ^");
  EXPECT_EQ(error_of(in_group("Source -5 Point(0 0 0)")),
            "s.txt:3:8: Source: rate must be >= 0, got -5\n"
            "Source -5 Point(0 0 0)\n"
            "       ^");
  EXPECT_EQ(error_of(in_group("Explosion (0,0,0) radius=inf magnitude=1 sigma=1")),
            "s.txt:3:26: Explosion: radius must be finite, got inf\n"
            "Explosion (0,0,0) radius=inf magnitude=1 sigma=1\n"
            "                         ^");
  EXPECT_EQ(error_of("fps 0\n"),
            "s.txt:1:5: fps must be finite and > 0, got 0\n"
            "fps 0\n"
            "    ^");
  EXPECT_EQ(error_of("frames 1\ngroup g capacity=0\nend\n"),
            "s.txt:2:18: capacity must be a whole number from 1 to 10000000, got 0\n"
            "group g capacity=0\n"
            "                 ^");
  EXPECT_EQ(error_of("duration 0.01\ngroup g\nend\n"),
            "s.txt:1:10: duration 0.01 at 30 fps gives 0 frames; at least 1 is needed\n"
            "duration 0.01\n"
            "         ^");
}

TEST(ParseScriptErrors, UnterminatedGroupIsReportedAtItsLine) {
  EXPECT_EQ(error_of("frames 1\ngroup smoke capacity=5\n  Move\n"),
            "s.txt:2:1: group 'smoke' has no 'end'\n"
            "group smoke capacity=5\n"
            "^");
  EXPECT_EQ(error_of("frames 1\ngroup g\n  at 1\n    Move\n"),
            "s.txt:3:3: the 'at' block has no 'end'\n"
            "  at 1\n"
            "  ^");
}

TEST(ParseScriptErrors, EndWithoutBlock) {
  EXPECT_EQ(error_of("frames 1\nend\n"),
            "s.txt:2:1: 'end' without an open group or block\n"
            "end\n"
            "^");
}

TEST(ParseScriptErrors, SourceInPieces) {
  EXPECT_EQ(error_of("frames 1\ngroup pieces\n  source size=2\nend\n"),
            "s.txt:3:3: source is not allowed in group pieces: pieces start from their parts\n"
            "  source size=2\n"
            "  ^");
  EXPECT_EQ(error_of("frames 1\ngroup pieces capacity=4\nend\n"),
            "s.txt:2:14: group pieces takes no capacity: it holds one particle per part\n"
            "group pieces capacity=4\n"
            "             ^");
}

TEST(ParseScriptErrors, DuplicateGroupName) {
  EXPECT_EQ(error_of("frames 1\ngroup a\nend\ngroup a\nend\n"),
            "s.txt:4:7: group 'a' is already defined on line 2\n"
            "group a\n"
            "      ^");
}

TEST(ParseScriptErrors, MissingFramesOrDuration) {
  EXPECT_EQ(error_of("# nothing but\ngroup g\nend\n"),
            "s.txt:1:1: the script sets neither 'frames' nor 'duration'; add e.g. 'duration 3'\n"
            "# nothing but\n"
            "^");
  EXPECT_EQ(error_of(""),
            "s.txt:1:1: the script sets neither 'frames' nor 'duration'; add e.g. 'duration 3'\n"
            "\n"
            "^");
  EXPECT_EQ(error_of("frames 3\nduration 1\n"),
            "s.txt:2:1: frames and duration are both set (the other on line 1); keep one\n"
            "duration 1\n"
            "^");
  EXPECT_EQ(error_of("frames 3\n"),
            "s.txt:1:1: the script has no group; add 'group NAME' ... 'end'\n"
            "frames 3\n"
            "^");
}

// A finite number can still overflow float or a square on its way to the output,
// which then blamed the output file with exit 1: it is refused here, with exit 2.
TEST(ParseScriptErrors, NumbersBeyondTheLargestMagnitude) {
  EXPECT_EQ(error_of(in_group("Source 10 Blob((0, -1e308, 0), 1)")),
            "s.txt:3:16: Blob: center must be within -1e18 to 1e18, got -1e+308\n"
            "Source 10 Blob((0, -1e308, 0), 1)\n"
            "               ^");
  EXPECT_EQ(error_of(in_group("KillOld 2e18")),
            "s.txt:3:9: KillOld: age_limit must be within -1e18 to 1e18, got 2e+18\n"
            "KillOld 2e18\n"
            "        ^");
  EXPECT_TRUE(parse_script("frames 2\nseed 18446744073709551615\ngroup g\n  KillOld 1e18\nend\n", "s.txt").ok());
}

TEST(ParseScriptErrors, BadNumbers) {
  EXPECT_EQ(error_of(in_group("KillOld 1.2.3")),
            "s.txt:3:9: bad number '1.2.3'\n"
            "KillOld 1.2.3\n"
            "        ^");
  EXPECT_EQ(error_of(in_group("KillOld 1e999")),
            "s.txt:3:9: number '1e999' is out of range\n"
            "KillOld 1e999\n"
            "        ^");
  EXPECT_EQ(error_of(in_group("KillOld -nan")),
            "s.txt:3:9: bad number '-nan'\n"
            "KillOld -nan\n"
            "        ^");
  EXPECT_EQ(error_of("frames 90.5\n"),
            "s.txt:1:8: frames must be a whole number from 1 to 1000000, got 90.5\n"
            "frames 90.5\n"
            "       ^");
}

TEST(ParseScriptErrors, CaretKeepsTabs) {
  EXPECT_EQ(error_of(in_group("\tGravity\t9.8")),
            "s.txt:3:10: Gravity: parameter 'direction' expects a vector (x, y, z), got the number 9.8\n"
            "\tGravity\t9.8\n"
            "\t       \t^");
}

TEST(ParseScriptErrors, StructureAndPlacement) {
  EXPECT_EQ(error_of("frames 1\nGravity 0 1 0\n"),
            "s.txt:2:1: action 'Gravity' is outside a group; actions go between 'group NAME' and 'end'\n"
            "Gravity 0 1 0\n"
            "^");
  EXPECT_EQ(error_of(in_group("at 1\n  at 2")),
            "s.txt:4:3: timed blocks do not nest; close the 'at' block of line 3 with 'end' first\n"
            "  at 2\n"
            "  ^");
  EXPECT_EQ(error_of(in_group("group h")),
            "s.txt:3:1: groups do not nest; close group 'g' of line 2 with 'end' first\n"
            "group h\n"
            "^");
  EXPECT_EQ(error_of(in_group("during 2 1")),
            "s.txt:3:10: during: the end time must be > the start time (2), got 1\n"
            "during 2 1\n"
            "         ^");
  EXPECT_EQ(error_of("frames 1\ngroup g\nSource 1 Pieces\nend\n"),
            "s.txt:3:10: Pieces needs a 'group pieces' in the script\n"
            "Source 1 Pieces\n"
            "         ^");
  EXPECT_EQ(error_of("frames 1\ngroup pieces\nend\ngroup g\nsource velocity=Pieces(1)\nend\n"),
            "s.txt:5:17: Pieces is a place on the pieces' surfaces; it cannot be used here\n"
            "source velocity=Pieces(1)\n"
            "                ^");
  EXPECT_EQ(error_of(in_group("source velocity=(1,1,1)\nsource velocity=(2,2,2)")),
            "s.txt:4:8: source: velocity is already set on line 3\n"
            "source velocity=(2,2,2)\n"
            "       ^");
  EXPECT_EQ(error_of(in_group("Gravity (0, 1)")),
            "s.txt:3:9: a vector needs 3 numbers, got 2\n"
            "Gravity (0, 1)\n"
            "        ^");
  EXPECT_EQ(error_of(in_group("Source 1 Sphere((0,0,0), 1")),
            "s.txt:3:16: '(' of 'Sphere' is not closed\n"
            "Source 1 Sphere((0,0,0), 1\n"
            "               ^");
  EXPECT_EQ(error_of(in_group("Move @")),
            "s.txt:3:6: unexpected character '@'\n"
            "Move @\n"
            "     ^");
}

TEST(ParseScriptErrors, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "RandomVelocity ";
  for (int i = 0; i < 5000; ++i) deep += "Union(";
  deep += "Point(0 0 0)";
  for (int i = 0; i < 5000; ++i) deep += ")";
  std::string message = error_of(in_group(deep));
  EXPECT_EQ(message.substr(0, message.find('\n')), "s.txt:3:208: domains nested more than 32 deep");  // at the 33rd
  std::string ok = "RandomVelocity ";
  for (int i = 0; i < 31; ++i) ok += "Union(";
  ok += "Point(0 0 0)" + std::string(31, ')');
  parse_ok(in_group(ok));
}

// --- Robustness: mutated and random scripts never crash, and every error has the
// three-line shape with the line and caret matching the reported position.

// A fixed generator so the same mutations run everywhere.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  if (lines.empty()) lines.emplace_back();
  return lines;
}

// Checks one message's shape; returns "" or what is wrong.
std::string shape_problem(const std::string& text, const std::string& message) {
  std::size_t first = message.find('\n');
  std::size_t second = first == std::string::npos ? first : message.find('\n', first + 1);
  if (second == std::string::npos || message.find('\n', second + 1) != std::string::npos) return "not 3 lines";
  std::string head = message.substr(0, first), shown = message.substr(first + 1, second - first - 1),
              caret = message.substr(second + 1);
  int line = 0, column = 0;
  if (head.rfind("f.txt:", 0) != 0 || std::sscanf(head.c_str() + 6, "%d:%d:", &line, &column) != 2)
    return "bad head";
  std::vector<std::string> lines = split(text);
  if (line < 1 || line > static_cast<int>(lines.size()) || lines[line - 1] != shown) return "wrong source line";
  if (caret.empty() || caret.back() != '^') return "no caret";
  for (std::size_t i = 0; i + 1 < caret.size(); ++i)
    if (caret[i] != ' ' && caret[i] != '\t') return "caret prefix is not blank";
  if (static_cast<int>(caret.size()) != column) return "caret not under the column";
  return "";
}

void expect_sane(const std::string& text) {
  Result<Script> r = parse_script(text, "f.txt");
  if (r.ok()) {
    EXPECT_FALSE(r->groups.empty());
    EXPECT_GE(r->frames, 1);
    return;
  }
  ASSERT_EQ(r.error().kind, ErrorKind::Input) << r.error().message;
  std::string problem = shape_problem(text, r.error().message);
  ASSERT_EQ(problem, "") << "input:\n" << text << "\nmessage:\n" << r.error().message;
}

std::string mutate(std::string text, SplitMix& rng) {
  static const std::string alphabet = "()=,#.-+e0123456789 \t\nxyzUnionSphere_inf\r\"";
  int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits; ++e) {
    std::size_t at = rng.below(text.size() + 1);
    switch (rng.below(5)) {
      case 0:
        if (at < text.size()) text[at] = alphabet[rng.below(alphabet.size())];
        break;
      case 1: text.insert(at, 1, alphabet[rng.below(alphabet.size())]); break;
      case 2: text.erase(at, rng.below(8)); break;
      case 3: {  // copy a span elsewhere: duplicates lines, arguments, parentheses
        std::size_t from = rng.below(text.size()), length = rng.below(40);
        text.insert(at, text.substr(from, length));
        break;
      }
      default: text.insert(at, 1, static_cast<char>(rng.below(256))); break;
    }
  }
  return text;
}

TEST(ParseScriptFuzz, MutatedScriptsNeverCrashAndErrorsKeepTheirShape) {
  SplitMix rng{20240613};
  int parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = mutate(kExample, rng);
    expect_sane(text);
    if (parse_script(text, "f.txt").ok()) ++parsed;
    if (HasFatalFailure()) return;
  }
  // Some mutations only touch comments or numbers; most break something.
  EXPECT_GT(parsed, 0);
  EXPECT_LT(parsed, 20000);
}

TEST(ParseScriptFuzz, RandomBytesNeverCrash) {
  SplitMix rng{7};
  for (int i = 0; i < 3000; ++i) {
    std::string text(rng.below(200), '\0');
    for (char& c : text) c = static_cast<char>(rng.below(256));
    expect_sane(text);
    if (HasFatalFailure()) return;
  }
}

TEST(ParseScriptFuzz, ManyGroupsAndLongLines) {
  std::string text = "frames 1\n";
  for (int i = 0; i < 20000; ++i) text += "group g" + std::to_string(i) + " capacity=1\n  Move\nend\n";
  EXPECT_EQ(parse_ok(text).groups.size(), 20000u);
  std::string wide = "frames 1\ngroup g\nMove " + std::string(1000000, ' ') + std::string(100000, 'x') + "\nend\n";
  Result<Script> r = parse_script(wide, "f.txt");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(shape_problem(wide, r.error().message), "");
}

TEST(ParseScriptFuzz, HugeValuesAreErrors) {
  for (const char* text : {"frames 99999999999999999999999999\n", "seed 18446744073709551616\n",
                           "fps 1e308\nduration 1e308\ngroup g\nend\n", "substeps 1001\n",
                           "frames 1\ngroup g capacity=10000001\nend\n"}) {
    Result<Script> r = parse_script(text, "f.txt");
    EXPECT_FALSE(r.ok()) << text;
    if (!r.ok()) {
      EXPECT_EQ(shape_problem(text, r.error().message), "") << r.error().message;
    }
  }
}

}  // namespace
}  // namespace shardkit::sim
