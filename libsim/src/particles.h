// A particle group's storage: structure of arrays, float32 for the per-particle
// vectors (the API stores float too) so that the fused action loops stream as few
// bytes as possible, and vectorise. Ages are never accumulated per particle: Move
// adds dt to every particle of a group alike, so a particle's age is
// (group moves since its birth) * dt + its initial age, computed in double. That
// has no float drift (particle-api.md: 120 steps of 1/60 give exactly 2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/track.h"
#include "shardkit/vec.h"

namespace shardkit::sim::detail {

struct Channel3 {
  std::vector<float> x, y, z;

  Vec3 get(std::size_t i) const { return {x[i], y[i], z[i]}; }
  void set(std::size_t i, Vec3 v) {
    x[i] = static_cast<float>(v.x);
    y[i] = static_cast<float>(v.y);
    z[i] = static_cast<float>(v.z);
  }
};

// What a new particle starts with (the API's source state, resolved to values).
struct ParticleInit {
  Vec3 position, up{0, 1, 0}, velocity, rot_velocity, color{1, 1, 1};
  double alpha = 1, size = 1, age = 0, mass = 1;
};

class ParticleGroup {
 public:
  std::string name;
  std::uint32_t index = 0;   // position in the script: part of every random key
  bool pieces = false;       // the parts of PARTS.glb (see pieces_hook.h)
  std::size_t capacity = 0;  // live particles at most; 0 = no limit
  double dt = 1;             // the simulation's one time step

  // Per-particle arrays, all of length size(). Index order is creation order, kept
  // by every removal (stable compaction) and changed only by Sort.
  std::vector<std::uint64_t> id;
  Channel3 pos, pos_b, up, up_b, vel, vel_b, rvel, color;
  std::vector<float> alpha, psize, mass;
  std::vector<double> age0;        // age at birth
  std::vector<std::int64_t> born;  // `moves` at birth
  // Arrays a backend adds (e.g. the pieces' orientation quaternions, inertia): kept
  // in step with the particles through compaction and sorting. Each must have
  // size() elements; append() fills new particles' entries with 0.
  std::vector<std::vector<double>> extra;

  std::int64_t moves = 0;     // Move actions run on this group so far
  std::uint64_t next_id = 0;  // ids are assigned in creation order and never reused

  std::size_t size() const { return id.size(); }
  bool full() const { return capacity != 0 && size() >= capacity; }
  std::size_t room() const { return capacity == 0 ? SIZE_MAX : (full() ? 0 : capacity - size()); }
  double age(std::size_t i) const { return static_cast<double>(moves - born[i]) * dt + age0[i]; }

  void reserve(std::size_t n);
  // Appends one particle with the next id; returns its index. Ignores capacity:
  // callers check room() (Source stops when full).
  std::size_t append(const ParticleInit& p);
  // Removes the particles whose dead[i] != 0, keeping the survivors' order.
  void compact(const std::vector<std::uint8_t>& dead);
  // Reorders: new index k holds old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
  // The group's current state as a track frame.
  ParticleSnapshot snapshot() const;

  // Calls f(array) for every per-particle array (id, every float channel, ages...).
  template <class F>
  void for_each_array(F&& f) {
    f(id);
    for (Channel3* c : {&pos, &pos_b, &up, &up_b, &vel, &vel_b, &rvel, &color}) {
      f(c->x);
      f(c->y);
      f(c->z);
    }
    f(alpha);
    f(psize);
    f(mass);
    f(age0);
    f(born);
    for (auto& e : extra) f(e);
  }
};

}  // namespace shardkit::sim::detail
