#include "load_transfer.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"

namespace rw::coupling {

namespace {

Vec cross_x(double x, const Vec& f) { return {0.0, -x * f[2], x * f[1]}; }  // (x e_x) x f

void check_edges(const std::vector<double>& e, const char* what) {
  if (e.size() < 2) throw Error(std::string(what) + ": need at least one interval");
  for (std::size_t i = 1; i < e.size(); ++i)
    if (!(e[i] > e[i - 1])) throw Error(std::string(what) + ": span edges must increase");
}

}  // namespace

SpanLoads transfer_loads(const SpanLoads& aero, const std::vector<double>& element_edges) {
  check_edges(aero.edges, "aerodynamic strips");
  check_edges(element_edges, "beam elements");
  const std::size_t ns = aero.edges.size() - 1, ne = element_edges.size() - 1;
  if (aero.force.size() != ns || aero.moment.size() != ns)
    throw Error("aerodynamic strips: one force and one moment per strip expected");
  const double tol = 1e-9 * (element_edges.back() - element_edges.front());
  if (aero.edges.front() < element_edges.front() - tol || aero.edges.back() > element_edges.back() + tol)
    throw Error("load transfer: the lifting surface extends beyond the beam");

  SpanLoads out;
  out.edges = element_edges;
  out.force.assign(ne, Vec{});
  out.moment.assign(ne, Vec{});
  std::size_t e = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    while (e + 1 < ne && element_edges[e + 1] <= aero.edges[s]) ++e;
    for (std::size_t k = e; k < ne && element_edges[k] < aero.edges[s + 1]; ++k) {
      const double lo = std::max(aero.edges[s], element_edges[k]);
      const double hi = std::min(aero.edges[s + 1], element_edges[k + 1]);
      if (hi <= lo) continue;
      const double len = element_edges[k + 1] - element_edges[k];
      const double share = (hi - lo) / len;  // per unit length of the element
      const double x_overlap = 0.5 * (lo + hi);
      const double x_element = 0.5 * (element_edges[k] + element_edges[k + 1]);
      const Vec shift = cross_x(x_overlap - x_element, aero.force[s]);
      for (int c = 0; c < 3; ++c) {
        out.force[k][c] += share * aero.force[s][c];
        out.moment[k][c] += share * (aero.moment[s][c] + shift[c]);
      }
    }
  }
  return out;
}

Resultant resultant(const SpanLoads& loads) {
  Resultant r;
  for (std::size_t i = 0; i + 1 < loads.edges.size(); ++i) {
    const double len = loads.edges[i + 1] - loads.edges[i];
    const double x = 0.5 * (loads.edges[i] + loads.edges[i + 1]);
    const Vec arm = cross_x(x, loads.force[i]);
    for (int c = 0; c < 3; ++c) {
      r.force[c] += len * loads.force[i][c];
      r.moment[c] += len * (loads.moment[i][c] + arm[c]);
    }
  }
  return r;
}

}  // namespace rw::coupling
