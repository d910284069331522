// The action-list script as data: what parse_script() builds and the simulator runs.
// Names, parameters and their order follow D. McAllister's Particle System API;
// docs/script.md is the user's reference and ../shared/notes/particle-api.md the
// semantics.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "shardkit/result.h"
#include "shardkit/vec.h"

namespace shardkit::sim {

// Where something was written. Parse errors and the errors simulate() finds later
// both print from it, so the user sees one form: "FILE:LINE:COL: message".
struct SourceLocation {
  std::string file;          // as given to parse_script ("<stdin>" for standard input); empty: not from a file
  int line = 0, column = 0;  // 1-based; 0 = not from a line of the script
};

// "FILE:LINE:COL: message", "FILE: message" without a line, the message alone
// without a file. The tool's name ("simulate: ") is the caller's to put in front.
[[nodiscard]] std::string located(const SourceLocation& at, std::string_view message);

enum class DomainKind {
  Point, Line, Triangle, Rectangle, Disc, Plane, Box, Cylinder, Cone, Sphere, Blob, Union,
  Pieces,  // ours: the surfaces of pieces moving faster than min_speed (for smoke)
};

enum class ActionKind {
  Gravity, Damping, RotDamping, Move, Bounce, Avoid, Explosion, OrbitPoint, OrbitLine, Vortex, Jet,
  RandomAccel, RandomDisplace, RandomVelocity, RandomRotVelocity, SpeedClamp, TargetColor, TargetSize,
  TargetVelocity, TargetRotVelocity, Gravitate, MatchVelocity, MatchRotVelocity, Follow, KillOld, Sink,
  SinkVelocity, Source, Vertex, CopyVertexB, Restore, Sort,
};

struct DomainSpec;

// A parameter value. Numbers, vectors and flags as written; domains nested.
using Value = std::variant<double, Vec3, bool, std::vector<DomainSpec>>;  // a domain is a 1-element vector

struct DomainSpec {
  DomainKind kind = DomainKind::Point;
  std::vector<Value> args;          // in the catalogue's order, defaults filled in
  std::vector<DomainSpec> members;  // Union only
  SourceLocation at;
};

struct ActionCall {
  ActionKind kind = ActionKind::Move;
  std::vector<Value> args;  // in the catalogue's order (libsim/src/catalogue.h), defaults filled in
  SourceLocation at;
  // The engine reads args by their catalogue names (libsim/src/arg_reader.h), never by position.
};

// Actions that run only at a moment or during an interval of simulated time.
// `at T`: once, on the first step whose start time is >= T. `during T0 T1`: on every
// step whose start time t has T0 <= t < T1. `start` is where a growing blast front
// (Explosion velocity=) starts from.
struct TimedBlock {
  double start = 0, end = 0;
  bool once = false;
  std::vector<ActionCall> actions;
  SourceLocation at;
};

using Step = std::variant<ActionCall, TimedBlock>;

// What Source and Vertex give a new particle (the API's source state).
struct SourceState {
  DomainSpec velocity;          // default Point(0,0,0)
  DomainSpec rot_velocity;      // default Point(0,0,0)
  DomainSpec up;                // default Point(0,1,0)
  Vec3 color{1, 1, 1};
  double alpha = 1, size = 1, age = 0, mass = 1;
};

struct GroupSpec {
  std::string name;            // "pieces" is the parts of PARTS.glb
  bool pieces = false;
  std::size_t capacity = 0;    // live particles at most (pieces: the part count)
  SourceState source;
  std::vector<Step> steps;     // in script order
  SourceLocation at;
};

// The `contacts` line's settings beside its 0 or 1 (docs/script.md, "contacts").
struct ContactOptions {
  // Blender's defaults as a pair meets them (friction 0.5 and bounciness 0 on each
  // object, which Bullet multiplies).
  double friction = 0.25;    // Coulomb coefficient of two pieces, or a piece and scenery, in contact
  double restitution = 0;    // the part of the approach speed they part with
  bool sleeping = true;      // pieces at rest sleep until something wakes them
  double glue = 0;           // bond strength per unit of glued area (a stress, Pa in SI); 0: no glue
  // What a bond bears in compression, as a stress; negative: 10 x glue (stone and
  // concrete bear about ten times in compression what they bear in tension).
  double crush = -1;
};

// `scenery FILE`: static meshes (a GLB or any mesh fracture reads) the pieces land on.
// The file is the caller's to read (libsim reads no files): simulate's front-end loads
// it, relative to the script's folder, into PartsScene::scenery.
struct SceneryFile {
  std::string path;  // as written
  SourceLocation at;
};

// `camera NAME eye=(x,y,z) target=(x,y,z) [up=] [fov=DEG] [near=] [far=] [velocity=]`:
// a perspective camera the output carries as a glTF camera node (docs/script.md,
// "Cameras"). With a velocity, eye and target travel together along it (a dolly), and
// the node is animated.
struct CameraSpec {
  std::string name;
  Vec3 eye, target{0, 0, -1}, up{0, 1, 0};
  double fov_degrees = 45;         // vertical
  double znear = 0.1, zfar = 1000;
  Vec3 velocity;                   // units a second
  SourceLocation at;
};

struct Script {
  double fps = 30;              // output frames per second
  int frames = 0;               // frames to write (frame 0 is the initial state); from `frames` or `duration`
  int substeps = 1;             // simulation steps per frame: dt = 1 / (fps * substeps)
  std::uint64_t seed = 0;       // the command line's --seed overrides it when given
  bool contacts = false;        // `contacts 1`: pieces collide with each other and their Bounce domains
  ContactOptions contact;       // the rest of the `contacts` line
  std::vector<SceneryFile> scenery;
  std::vector<CameraSpec> cameras;
  std::vector<GroupSpec> groups;
  SourceLocation at;            // the script's file (no line): where errors of the whole script point

  double time_step() const { return 1.0 / (fps * substeps); }
};

// Parses a whole script. file_name goes into every SourceLocation, for messages:
// "FILE:LINE:COL: message" (located()) followed by the line and a caret under the column.
Result<Script> parse_script(std::string_view text, const std::string& file_name);

}  // namespace shardkit::sim
