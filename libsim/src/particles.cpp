#include "particles.h"

namespace shardkit::sim::detail {

void ParticleGroup::reserve(std::size_t n) {
  for_each_array([n](auto& a) { a.reserve(n); });
}

std::size_t ParticleGroup::append(const ParticleInit& p) {
  std::size_t i = size();
  for_each_array([](auto& a) { a.emplace_back(); });
  id[i] = next_id++;
  pos.set(i, p.position);
  pos_b.set(i, p.position);  // the API's source sets posB = pos, upB = up, velB = vel
  up.set(i, p.up);
  up_b.set(i, p.up);
  vel.set(i, p.velocity);
  vel_b.set(i, p.velocity);
  rvel.set(i, p.rot_velocity);
  color.set(i, p.color);
  alpha[i] = static_cast<float>(p.alpha);
  psize[i] = static_cast<float>(p.size);
  mass[i] = static_cast<float>(p.mass);
  age0[i] = p.age;
  born[i] = moves;
  return i;
}

void ParticleGroup::compact(const std::vector<std::uint8_t>& dead) {
  std::size_t n = size();
  std::size_t first = 0;
  while (first < n && !dead[first]) ++first;
  if (first == n) return;
  for_each_array([&](auto& a) {
    std::size_t k = first;
    for (std::size_t i = first; i < n; ++i)
      if (!dead[i]) a[k++] = a[i];
    a.resize(k);
  });
}

void ParticleGroup::permute(const std::vector<std::uint32_t>& order) {
  for_each_array([&](auto& a) {
    auto copy = a;
    for (std::size_t k = 0; k < order.size(); ++k) a[k] = copy[order[k]];
  });
}

ParticleSnapshot ParticleGroup::snapshot() const {
  ParticleSnapshot s;
  std::size_t n = size();
  s.id = id;
  s.position.resize(n);
  s.velocity.resize(n);
  s.color.resize(n);
  s.age.resize(n);
  s.size.resize(n);
  s.alpha.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.position[i] = pos.get(i);
    s.velocity[i] = vel.get(i);
    s.color[i] = color.get(i);
    s.age[i] = age(i);
    s.size[i] = psize[i];
    s.alpha[i] = alpha[i];
  }
  return s;
}

}  // namespace shardkit::sim::detail
