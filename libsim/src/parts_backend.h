// The `pieces` group's rigid bodies: the parts of a PartsScene riding particles.
// Position (centre of mass) and orientation are kept in double beside the group's
// float arrays; Bounce and Sink use each part's convex hull; Move integrates the
// rotation with the angular velocity in rvel (radians per second, world frame).
#pragma once

#include <memory>
#include <vector>

#include "contacts/contact_world.h"
#include "domains.h"

#include "pieces.h"
#include "pieces_hook.h"
#include "shardkit/model.h"
#include "shardkit/track.h"

namespace shardkit::sim::detail {

class PartsBackend final : public PiecesBackend {
 public:
  // contacts (not null): pieces collide with each other, with the scene's scenery and
  // with the domains they Bounce off (contacts/contact_world.h) instead of bouncing
  // off planes one by one; glued along the parts' neighbours when it says so.
  // threads: for the contacts' narrow phase (0: every hardware thread).
  explicit PartsBackend(const PartsScene& scene, const ContactOptions* contacts = nullptr, unsigned threads = 0);
  ~PartsBackend() override;

  Status init_group(ParticleGroup& pieces) override;
  Status check_bounce(const BounceParams& p) const override;
  void bounce(ParticleGroup& pieces, const BounceParams& p, const StepContext& ctx) override;
  void sink(ParticleGroup& pieces, const SinkParams& p, const StepContext& ctx,
            std::vector<std::uint8_t>& dead) override;
  void move(ParticleGroup& pieces, const MoveParams& p, const StepContext& ctx) override;
  double surface_size(const PiecesFilter& which) const override;
  bool surface_generate(const PiecesFilter& which, Draws& draws, Vec3& out) const override;
  bool surface_contains(const PiecesFilter& which, Vec3 p) const override;

  // Every part's current transform appended as one frame (parts that were sunk stay
  // where they went).
  void snapshot_into(Track& track) const;
  // Called after each step (or before a snapshot) so surface_*() and snapshots read
  // the group's current state.
  void sync_from(const ParticleGroup& pieces);
  // The Bounce domains that acted on the pieces, as meshes, in the order they first did.
  std::vector<Scenery> colliders() const;

 private:
  struct Body {
    RigidShape shape;
    RigidState state;
    Vec3 last_velocity;  // after the last Move: what the step's actions have added since
    bool alive = true;
  };
  RigidState read(const ParticleGroup& g, std::size_t i) const;
  // Whether body i is one a Pieces domain with this filter means.
  bool qualifies(std::size_t i, const PiecesFilter& which) const;
  // Whether piece i is still glued into the whole cluster it started in (of two or more).
  bool in_whole_cluster(std::size_t i) const;
  void write(ParticleGroup& g, std::size_t i, const RigidState& s);

  std::vector<std::string> names_;
  std::vector<Body> bodies_;  // by part index = particle id
  std::size_t extra_base_ = 0;  // first of the 7 extra arrays: px py pz qx qy qz qw
  std::unique_ptr<ContactWorld> contacts_;
  std::vector<std::size_t> start_clusters_;  // each piece's cluster size before the first step
  std::vector<std::uint64_t> colliders_added_;  // (group, action) of the Bounces met, in order
  std::vector<Domain> collider_domains_;         // their domains
  Vec3 scene_centre_;
  double scene_extent_ = 1;                      // the parts' bounding box diagonal (at least 1e-6)
  void move_in_contact(ParticleGroup& g, const StepContext& ctx);
};

}  // namespace shardkit::sim::detail
