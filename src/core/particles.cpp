#include "mpsk/core/particles.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace mpsk {

template <int Dim> Particles<Dim>::Particles(int n) : count(n), owned(n) {
  forEachField([&](const char* name, auto& v, unsigned roles) {
    if (!(roles & OnDemand))
      v = std::decay_t<decltype(v)>(std::string("mpsk::Particles::") + name, n);
  });
}

template <int Dim> double Particles<Dim>::bytesPerParticle(bool on_demand) {
  double bytes = 0.0;
  Particles<Dim>().forEachField([&](const char*, const auto& v, unsigned roles) {
    using V = std::decay_t<decltype(v)>;
    if (on_demand || !(roles & OnDemand))
      bytes += components<V>() * sizeof(typename V::value_type);
  });
  return bytes;
}

template <int Dim> int Particles<Dim>::travellingComponents() {
  int width = 0;
  Particles<Dim>().forEachField([&](const char*, const auto& v, unsigned roles) {
    if (roles & Travels)
      width += components<std::decay_t<decltype(v)>>();
  });
  return width;
}

template <int Dim> Particles<Dim> Particles<Dim>::fromSeed(const ParticleSeed& seed) {
  if (seed.dim != Dim)
    throw std::logic_error("particle seed dimension does not match the solver");
  const int n = static_cast<int>(seed.count());
  Particles p(n);
  auto x = Kokkos::create_mirror_view(p.position);
  auto u = Kokkos::create_mirror_view(p.velocity);
  auto t = Kokkos::create_mirror_view(p.type);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) {
      x(i, d) = seed.position[i * Dim + d];
      u(i, d) = seed.velocity[i * Dim + d];
    }
    t(i) = seed.type[i];
  }
  Kokkos::deep_copy(p.position, x);
  Kokkos::deep_copy(p.velocity, u);
  Kokkos::deep_copy(p.type, t);
  return p;
}

namespace detail {
// dst(k) = src(perm(k)) for k < perm.extent(0) (the live particles; capacity beyond is unused).
template <class V> V permutedView(const V& src, const Indices& perm) {
  V dst(Kokkos::view_alloc(Kokkos::WithoutInitializing, src.label()), src.extent(0));
  const int rank2 = V::rank > 1 ? static_cast<int>(src.extent(1)) : 1;
  if constexpr (V::rank == 1) {
    Kokkos::parallel_for(
        "mpsk::Particles::permute", Kokkos::RangePolicy<ExecSpace>(0, perm.extent(0)),
        KOKKOS_LAMBDA(int k) { dst(k) = src(perm(k)); });
  } else {
    Kokkos::parallel_for(
        "mpsk::Particles::permute", Kokkos::RangePolicy<ExecSpace>(0, perm.extent(0)),
        KOKKOS_LAMBDA(int k) {
          for (int d = 0; d < rank2; ++d)
            dst(k, d) = src(perm(k), d);
        });
  }
  return dst;
}
} // namespace detail

namespace detail {

template <class V> std::vector<double> hostCopyOf(const V& v, int n, int width) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<double> out(std::size_t(n) * width);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < width; ++d)
      out[std::size_t(i) * width + d] = double(h.access(i, d));
  return out;
}

template <class V> void deviceCopyOf(const std::vector<double>& in, const V& v, int width) {
  auto h = Kokkos::create_mirror_view(v);
  const std::size_t n = in.size() / width;
  if (n > v.extent(0))
    throw std::invalid_argument("deviceCopy: more values than the view holds");
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < width; ++d)
      h.access(i, d) = static_cast<typename V::non_const_value_type>(in[i * width + d]);
  Kokkos::deep_copy(v, h);
}

} // namespace detail

SceneCounts countParticles(const ParticleSeed& seed) {
  SceneCounts c;
  for (int t : seed.type)
    (t == Fluid ? c.fluid : t == Wall ? c.wall : c.dummy)++;
  return c;
}

std::vector<double> hostCopy(const Scalars& v, int n) {
  return detail::hostCopyOf(v, n, 1);
}
std::vector<double> hostCopy(const Indices& v, int n) {
  return detail::hostCopyOf(v, n, 1);
}
template <int Dim> std::vector<double> hostCopy(const Vectors<Dim>& v, int n) {
  return detail::hostCopyOf(v, n, Dim);
}
void deviceCopy(const std::vector<double>& h, const Scalars& v) {
  detail::deviceCopyOf(h, v, 1);
}
void deviceCopy(const std::vector<double>& h, const Indices& v) {
  detail::deviceCopyOf(h, v, 1);
}
template <int Dim> void deviceCopy(const std::vector<double>& h, const Vectors<Dim>& v) {
  detail::deviceCopyOf(h, v, Dim);
}
template std::vector<double> hostCopy<2>(const Vectors<2>&, int);
template std::vector<double> hostCopy<3>(const Vectors<3>&, int);
template void deviceCopy<2>(const std::vector<double>&, const Vectors<2>&);
template void deviceCopy<3>(const std::vector<double>&, const Vectors<3>&);

Scalars permuted(const Scalars& src, const Indices& perm) {
  return detail::permutedView(src, perm);
}
Indices permuted(const Indices& src, const Indices& perm) {
  return detail::permutedView(src, perm);
}
template <int Dim> Vectors<Dim> permuted(const Vectors<Dim>& src, const Indices& perm) {
  return detail::permutedView(src, perm);
}
template Vectors<2> permuted<2>(const Vectors<2>&, const Indices&);
template Vectors<3> permuted<3>(const Vectors<3>&, const Indices&);

template <int Dim> void Particles<Dim>::permute(const Indices& perm) {
  forEachField([&](const char*, auto& v, unsigned) {
    if (v.data())
      v = permuted(v, perm);
  });
}

template <int Dim> void Particles<Dim>::reserve(int n) {
  forEachField([&](const char*, auto& v, unsigned) { growKeeping(v, n, count); });
}

template <int Dim> int Particles<Dim>::countOfType(ParticleType t) const {
  int n = 0;
  auto ty = type;
  Kokkos::parallel_reduce(
      "mpsk::Particles::countOfType", Kokkos::RangePolicy<ExecSpace>(0, owned),
      KOKKOS_LAMBDA(int i, int& acc) { acc += ty(i) == t ? 1 : 0; }, n);
  return n;
}

template struct Particles<2>;
template struct Particles<3>;

} // namespace mpsk
