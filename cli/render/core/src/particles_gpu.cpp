#include "particles_gpu.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace shardkit::render {
namespace {

double value_or(const std::vector<double>& values, std::size_t i, double fallback) {
  return i < values.size() ? values[i] : fallback;
}

void append_group(const ParticleSnapshot& s, Vec3 eye, Vec3 forward, std::vector<ParticleInstance>& out,
                  std::vector<double>& depth) {
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const Vec3 p = s.position[i];
    const double size = value_or(s.size, i, 0), alpha = value_or(s.alpha, i, 1);
    if (!is_finite(p) || !(size > 0) || !(alpha > 0)) continue;  // invisible: skip early
    const Vec3 c = i < s.color.size() ? s.color[i] : Vec3{1, 1, 1};
    out.push_back({{float(p.x), float(p.y), float(p.z)}, float(size), {float(c.x), float(c.y), float(c.z)},
                   float(std::min(alpha, 1.0))});
    depth.push_back(dot(p - eye, forward));
  }
}

}  // namespace

std::vector<ParticleInstance> sorted_particles(const Track& track, int frame, Vec3 eye, Vec3 forward) {
  std::vector<ParticleInstance> unsorted;
  std::vector<double> depth;
  for (const ParticleTrack& group : track.groups)
    if (frame >= 0 && static_cast<std::size_t>(frame) < group.frames.size())
      append_group(group.frames[frame], eye, forward, unsorted, depth);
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
  const GLuint sizes[] = {3, 1, 3, 1};
  const GLuint offsets[] = {offsetof(ParticleInstance, centre), offsetof(ParticleInstance, size),
                            offsetof(ParticleInstance, color), offsetof(ParticleInstance, alpha)};
  for (GLuint i = 0; i < 4; ++i) {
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
