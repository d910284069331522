#include "particles_gpu.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "frame_motion.h"

namespace shardkit::render {
namespace {

double value_or(const std::vector<double>& values, std::size_t i, double fallback) {
  return i < values.size() ? values[i] : fallback;
}

// Where particle `id` is in snapshot `s`, if it is there.
class IdIndex {
 public:
  explicit IdIndex(const ParticleSnapshot* s) {
    if (!s) return;
    for (std::size_t i = 0; i < s->id.size() && i < s->position.size(); ++i) index_.try_emplace(s->id[i], i);
    snapshot_ = s;
  }
  // Its position, or `fallback` when the snapshot or the id is missing.
  Vec3 position(std::uint64_t id, Vec3 fallback) const {
    if (!snapshot_) return fallback;
    auto it = index_.find(id);
    if (it == index_.end() || !is_finite(snapshot_->position[it->second])) return fallback;
    return snapshot_->position[it->second];
  }

 private:
  const ParticleSnapshot* snapshot_ = nullptr;
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

const ParticleSnapshot* snapshot(const ParticleTrack& group, long frame) {
  if (frame < 0 || std::size_t(frame) >= group.frames.size()) return nullptr;
  return &group.frames[std::size_t(frame)];
}

// Screen motion from a (seen through `from`) to b (through `to`) in pixels; 0 where
// either is behind its camera.
void screen_motion(const ParticleMotion& m, const Mat4& from, Vec3 a, const Mat4& to, Vec3 b, float* out) {
  double ax, ay, bx, by;
  const bool seen = raster_point(from, a, m.width, m.height, ax, ay) && raster_point(to, b, m.width, m.height, bx, by);
  out[0] = seen ? float(bx - ax) : 0.0f;
  out[1] = seen ? float(by - ay) : 0.0f;
}

struct GroupAt {
  const ParticleSnapshot* now;                 // the whole frame at or before `time`
  IdIndex after;                                // the frame after it, when time is between
  double s;                                     // how far toward it
  IdIndex previous, next;                       // for vectors
};

void append_group(const GroupAt& g, double fps, Vec3 eye, Vec3 forward, const ParticleMotion* motion,
                  std::vector<ParticleInstance>& out, std::vector<double>& depth) {
  const ParticleSnapshot& s = *g.now;
  const double step = fps > 0 ? 1 / fps : 0;  // a frame, in seconds
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    Vec3 p = s.position[i];
    const double size = value_or(s.size, i, 0), alpha = value_or(s.alpha, i, 1);
    if (!is_finite(p) || !(size > 0) || !(alpha > 0)) continue;  // invisible: skip early
    const std::uint64_t id = i < s.id.size() ? s.id[i] : 0;
    const Vec3 v = i < s.velocity.size() && is_finite(s.velocity[i]) ? s.velocity[i] : Vec3{};
    if (g.s > 0) p = p + (g.after.position(id, p + v * step) - p) * g.s;
    const Vec3 c = i < s.color.size() ? s.color[i] : Vec3{1, 1, 1};
    ParticleInstance instance{{float(p.x), float(p.y), float(p.z)}, float(size), {float(c.x), float(c.y), float(c.z)},
                              float(std::min(alpha, 1.0)), {0, 0, 0, 0}};
    if (motion) {
      screen_motion(*motion, motion->previous, g.previous.position(id, p - v * step), motion->now, p, instance.vector);
      screen_motion(*motion, motion->now, p, motion->next, g.next.position(id, p + v * step), instance.vector + 2);
    }
    out.push_back(instance);
    depth.push_back(dot(p - eye, forward));
  }
}

}  // namespace

std::vector<ParticleInstance> sorted_particles(const Track& track, double time, Vec3 eye, Vec3 forward,
                                               const ParticleMotion* motion) {
  std::vector<ParticleInstance> unsorted;
  std::vector<double> depth;
  const double whole = std::floor(time);
  const long frame = long(whole);
  for (const ParticleTrack& group : track.groups) {
    const ParticleSnapshot* now = snapshot(group, frame);
    if (!now) continue;
    const double s = time - whole;
    const GroupAt at{now, IdIndex(s > 0 ? snapshot(group, frame + 1) : nullptr), s,
                     IdIndex(motion ? snapshot(group, frame - 1) : nullptr),
                     IdIndex(motion ? snapshot(group, frame + 1) : nullptr)};
    append_group(at, track.fps, eye, forward, motion, unsorted, depth);
  }
  std::vector<std::size_t> order(unsorted.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  std::vector<ParticleInstance> sorted;
  sorted.reserve(order.size());
  for (std::size_t i : order) sorted.push_back(unsorted[i]);
  return sorted;
}

ParticlesGpu::~ParticlesGpu() {
  if (buffer_ != 0) glDeleteBuffers(1, &buffer_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

void ParticlesGpu::create() {
  glCreateVertexArrays(1, &vao_);
  const GLuint sizes[] = {3, 1, 3, 1, 4};
  const GLuint offsets[] = {offsetof(ParticleInstance, centre), offsetof(ParticleInstance, size),
                            offsetof(ParticleInstance, color), offsetof(ParticleInstance, alpha),
                            offsetof(ParticleInstance, vector)};
  for (GLuint i = 0; i < 5; ++i) {
    glEnableVertexArrayAttrib(vao_, i);
    glVertexArrayAttribFormat(vao_, i, GLint(sizes[i]), GL_FLOAT, GL_FALSE, offsets[i]);
    glVertexArrayAttribBinding(vao_, i, 0);
  }
  glVertexArrayBindingDivisor(vao_, 0, 1);  // one instance per particle
}

void ParticlesGpu::draw(const std::vector<ParticleInstance>& particles) {
  if (particles.empty() || vao_ == 0) return;
  if (particles.size() > capacity_) {
    // Grow geometrically so an animation's growing particle count reallocates rarely.
    if (buffer_ != 0) glDeleteBuffers(1, &buffer_);
    capacity_ = std::max<std::size_t>(particles.size(), capacity_ * 2);
    glCreateBuffers(1, &buffer_);
    glNamedBufferStorage(buffer_, GLsizeiptr(capacity_ * sizeof(ParticleInstance)), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glVertexArrayVertexBuffer(vao_, 0, buffer_, 0, sizeof(ParticleInstance));
  }
  glNamedBufferSubData(buffer_, 0, GLsizeiptr(particles.size() * sizeof(ParticleInstance)), particles.data());
  glBindVertexArray(vao_);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(particles.size()));
}

}  // namespace shardkit::render
