// A subdomain's host-side arrays (boundary and fluid kept apart, as both backends store them)
// joined into one SnapshotData, boundary first, with the EOS pressure; fluid-array particles of an
// open-boundary zone are typed Buffer. Shared by the backends.
#pragma once
#include <cstdint>
#include <type_traits>
#include <vector>

#include "case/ParticleSet.h"
#include "core/FieldConvert.h"
#include "core/SnapshotData.h"
#include "physics/Eos.h"
#include "physics/SimParams.h"

namespace vrsph {

struct ParticleArraysRef {
  const std::vector<Real3>& pos;
  const std::vector<Freal3>& vel;
  const std::vector<freal>& rho;
  const std::vector<std::int32_t>& mk;
  const std::vector<ParticleId>& id;
};

inline SnapshotData assembleSnapshot(int subdomain, double time, std::int64_t step, const SimParams& p,
                                     const ParticleArraysRef& bound, const ParticleArraysRef& fluid,
                                     const std::vector<std::uint8_t>& fluidZone = {}) {
  auto join = [](const auto& b, const auto& f) {
    auto all = b;
    all.insert(all.end(), f.begin(), f.end());
    return all;
  };
  auto widen = [](const auto& b, const auto& f) {  // freal fields as real (core/FieldConvert.h)
    using To = std::conditional_t<std::is_same_v<typename std::decay_t<decltype(b)>::value_type, Freal3>,
                                  Real3, real>;
    auto all = convertVector<To>(b);
    const auto more = convertVector<To>(f);
    all.insert(all.end(), more.begin(), more.end());
    return all;
  };
  SnapshotData s;
  s.subdomain = subdomain;
  s.time = time;
  s.step = step;
  s.pos = join(bound.pos, fluid.pos);
  s.vel = widen(bound.vel, fluid.vel);
  s.rho = widen(bound.rho, fluid.rho);
  s.mk = join(bound.mk, fluid.mk);
  s.id = join(bound.id, fluid.id);
  s.type.assign(bound.pos.size(), static_cast<std::uint8_t>(ParticleType::Bound));
  s.type.insert(s.type.end(), fluid.pos.size(), static_cast<std::uint8_t>(ParticleType::Fluid));
  for (std::size_t i = 0; i < fluidZone.size(); ++i)
    if (fluidZone[i] != 0) s.type[bound.pos.size() + i] = static_cast<std::uint8_t>(ParticleType::Buffer);
  s.press.resize(s.rho.size());
  // The pressure the solver computes from its freal density.
  for (std::size_t i = 0; i < s.rho.size(); ++i)
    s.press[i] = taitPressure(freal(s.rho[i]), p.rho0, p.B, p.gamma);
  return s;
}

}  // namespace vrsph
