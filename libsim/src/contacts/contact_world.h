// Pieces in contact (issue 11): a Bullet world of convex pieces, glued clusters and
// static colliders, behind a hidden Impl so no Bullet type leaves libsim/src/contacts.
//
// The world is deterministic when it is built afresh for a run and fed the same calls
// in the same order: pieces are added in id order and stepped on one thread with a
// fixed time step (Bullet's own substepping is off). It runs in double precision
// (Debian's bullet-float64).
//
// Pieces are numbered in the order they are added. A piece rides a body: its own, or
// a cluster's when it is glued to others (add_bond); bodies are an internal matter,
// every call here speaks of pieces.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "rigid_body.h"

namespace shardkit::sim::detail {

struct ContactSettings {
  double friction = 0.25;  // Coulomb coefficient of two pieces in contact
  double restitution = 0;  // the fraction of the approach speed two pieces part with
  bool sleeping = true;      // pieces at rest stop being integrated until something wakes them
  // Bond strength per unit of glued area, as a stress (force per area, Pa in SI
  // units): a bond of area A breaks in a step whose load across it exceeds
  // glue_strength * A * dt in impulse. 0: no bond holds (add_bond adds nothing).
  double glue_strength = 0;
  // What a bond bears in compression, the same way (a stress): what the held impulse
  // pushes a piece into its most opposed neighbour with goes through that bond.
  // Negative: 10 x glue_strength.
  double crush_strength = -1;
  // Threads for the narrow phase (contacts/parallel_dispatch.h): 0 every hardware
  // thread; the result is the same for any value.
  unsigned threads = 0;
};

// A piece's convex parts (a convex decomposition, contacts/convex_parts.h), vertices
// in the rest frame; empty: the piece's own hull is its only part.
using ConvexParts = std::vector<std::vector<Vec3>>;

// What a piece meets on a static collider: the friction and restitution of that pair
// (Bullet multiplies the two sides' values; the collider gets what makes the product
// this). Negative: the values between pieces (ContactSettings).
struct Surface {
  double friction = -1;
  double restitution = -1;
};

class ContactWorld {
 public:
  explicit ContactWorld(const ContactSettings& settings = {});
  ~ContactWorld();
  ContactWorld(const ContactWorld&) = delete;
  ContactWorld& operator=(const ContactWorld&) = delete;

  // A piece with its hull, mass and inertia (the rest frame of RigidShape) in `state`,
  // colliding through `parts` when it has them (a non-convex piece) or its hull.
  std::size_t add_piece(const RigidShape& shape, const RigidState& state, const ConvexParts& parts = {});
  // Glue between two pieces sharing `area` of crack surface. Call after the pieces are
  // added and before the first step; pieces joined by bonds become one body.
  void add_bond(std::size_t a, std::size_t b, double area);

  // Static colliders. The half-space below the plane through `point` with unit
  // `normal` (the normal points out of it); an axis-aligned box; solid balls, cylinders
  // and cones (axis from base/apex, its length the height); two-sided triangles
  // (smooth_edges: a surface, such as terrain, that pieces slide over without catching
  // on the edges between its triangles).
  void add_plane(Vec3 point, Vec3 normal, Surface surface = {});
  void add_box(Vec3 lo, Vec3 hi, Surface surface = {});
  void add_sphere(Vec3 centre, double radius, Surface surface = {});
  void add_cylinder(Vec3 base, Vec3 axis, double radius, Surface surface = {});
  void add_cone(Vec3 apex, Vec3 axis, double radius, Surface surface = {});  // apex + axis is the base's centre
  void add_triangles(const std::vector<Vec3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     Surface surface = {}, bool smooth_edges = false);

  // The piece's velocities (what the actions made of them) before a step.
  void set_velocities(std::size_t piece, Vec3 velocity, Vec3 angular_velocity);
  // One step of dt seconds: gravity is the actions' business, so the world has none.
  // Bonds whose load exceeds their strength break after it.
  void step(double dt);

  // Takes the piece out of the world (Sink, KillOld); its index stays taken. A glued
  // piece leaves its cluster.
  void remove_piece(std::size_t piece);

  [[nodiscard]] RigidState state(std::size_t piece) const;
  [[nodiscard]] bool asleep(std::size_t piece) const;
  [[nodiscard]] std::size_t piece_count() const;
  // Pieces glued to this one now (this one included): 1 for a free piece.
  [[nodiscard]] std::size_t cluster_size(std::size_t piece) const;
  // Every piece's cluster_size by the intact bonds (0 for a removed piece); before the
  // first step too, without making the bodies.
  [[nodiscard]] std::vector<std::size_t> cluster_sizes() const;
  [[nodiscard]] std::size_t bonds_left() const;
  // Whether two living pieces ride one body (glued, directly or through others).
  [[nodiscard]] bool same_cluster(std::size_t a, std::size_t b) const;
  // The deepest overlap among the last step's contacts between two pieces, as a
  // fraction of the smaller piece's size (the cube root of its volume); 0 without any.
  [[nodiscard]] double deepest_penetration() const;

  struct Impl;  // contacts/world_impl.h

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace shardkit::sim::detail
