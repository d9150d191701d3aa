#include "cpu/panel/c81_polars.hpp"

#include <algorithm>
#include <vector>

#include "common/airfoil_table.hpp"
#include "common/error.hpp"

namespace rw::panel {
namespace {

class C81Polars final : public SectionPolars {
 public:
  explicit C81Polars(const Rotor& rotor) : m_r(rotor.stations.r) {
    for (const AirfoilSpec& a : rotor.airfoils) m_tables.push_back(AirfoilTable::read_c81(a.table));
    for (const std::string& name : rotor.stations.airfoil) {
      const auto it = std::find_if(rotor.airfoils.begin(), rotor.airfoils.end(),
                                   [&](const AirfoilSpec& a) { return a.name == name; });
      if (it == rotor.airfoils.end())
        throw InputError("blade stations: unknown airfoil '" + name + "'");
      m_station.push_back(static_cast<int>(it - rotor.airfoils.begin()));
    }
    if (m_station.size() != m_r.size())
      throw InputError("blade stations: one airfoil name per station is needed for the tables");
  }
  double cd(double r, double alpha, double mach) const override {
    return blend(r, [&](const AirfoilTable& t) { return t.cd(alpha, mach); });
  }
  double cm(double r, double alpha, double mach) const override {
    return blend(r, [&](const AirfoilTable& t) { return t.cm(alpha, mach); });
  }

 private:
  template <class F>
  double blend(double r, F f) const {
    if (r <= m_r.front()) return f(m_tables[m_station.front()]);
    if (r >= m_r.back()) return f(m_tables[m_station.back()]);
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(m_r.begin(), m_r.end(), r) - m_r.begin());
    const double w = (r - m_r[k - 1]) / (m_r[k] - m_r[k - 1]);
    const int a = m_station[k - 1], b = m_station[k];
    if (a == b) return f(m_tables[a]);
    return (1.0 - w) * f(m_tables[a]) + w * f(m_tables[b]);
  }
  std::vector<double> m_r;
  std::vector<AirfoilTable> m_tables;
  std::vector<int> m_station;
};

}  // namespace

std::unique_ptr<SectionPolars> make_c81_polars(const Rotor& rotor) {
  if (rotor.airfoils.empty()) return nullptr;
  for (const AirfoilSpec& a : rotor.airfoils)
    if (a.table.empty()) return nullptr;
  return std::make_unique<C81Polars>(rotor);
}

}  // namespace rw::panel
