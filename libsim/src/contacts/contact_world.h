// Pieces in contact (issue 11, first part): a Bullet world of convex pieces and static
// colliders, behind a hidden Impl so no Bullet type leaves libsim/src/contacts.
//
// The world is deterministic when it is built afresh for a run and fed the same calls
// in the same order: pieces are added in id order and stepped on one thread with a
// fixed time step (Bullet's own substepping is off). It runs in double precision
// (Debian's bullet-float64).
#pragma once

#include <cstddef>
#include <memory>

#include "rigid_body.h"

namespace shardkit::sim::detail {

struct ContactSettings {
  double friction = 0.5;
  double restitution = 0.1;
  bool sleeping = true;  // pieces at rest stop being integrated until something touches them
};

class ContactWorld {
 public:
  explicit ContactWorld(const ContactSettings& settings = {});
  ~ContactWorld();
  ContactWorld(const ContactWorld&) = delete;
  ContactWorld& operator=(const ContactWorld&) = delete;

  // A piece with its hull, mass and inertia (the rest frame of RigidShape) in `state`.
  // Returns its index: pieces are numbered in the order they are added.
  std::size_t add_piece(const RigidShape& shape, const RigidState& state);
  // Static colliders: the half-space below the plane through `point` with unit
  // `normal` (the normal points out of it), and an axis-aligned box.
  void add_plane(Vec3 point, Vec3 normal);
  void add_box(Vec3 lo, Vec3 hi);

  // The piece's velocities (what the actions made of them) before a step.
  void set_velocities(std::size_t piece, Vec3 velocity, Vec3 angular_velocity);
  // One step of dt seconds: gravity is the actions' business, so the world has none.
  void step(double dt);

  // Takes the piece out of the world (Sink, KillOld); its index stays taken.
  void remove_piece(std::size_t piece);

  [[nodiscard]] RigidState state(std::size_t piece) const;
  [[nodiscard]] bool asleep(std::size_t piece) const;
  [[nodiscard]] std::size_t piece_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shardkit::sim::detail
