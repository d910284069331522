// A simulation's result as data: per-frame transforms of the pieces and snapshots of
// the particle groups. libsim fills it; formats/ writes it as glTF animation, CSV
// and JSON lines.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit {

// One piece (a part node) over all frames: world translation of its centre of mass
// and its rotation, frame i at time i / fps.
struct PieceTrack {
  std::string node;                   // the part node's name
  std::vector<Vec3> translation;
  std::vector<Quat> rotation;
};

// The live particles of one group at one frame. id is stable for a particle's life.
struct ParticleSnapshot {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> position, velocity, color;
  std::vector<double> age, size, alpha;
};

struct ParticleTrack {
  std::string group;
  std::vector<ParticleSnapshot> frames;  // one per frame
};

// A script's camera over all frames: its node's world translation and rotation (it
// looks down its local -z, local +y up, as glTF cameras do) and its lens.
struct CameraTrack {
  std::string name;
  double yfov = 0.785398;  // radians
  double znear = 0.1, zfar = 1000;
  std::vector<Vec3> position;
  std::vector<Quat> rotation;
};

struct Track {
  double fps = 30;
  int frames = 0;
  std::vector<PieceTrack> pieces;
  std::vector<ParticleTrack> groups;
  std::vector<CameraTrack> cameras;
};

}  // namespace shardkit
