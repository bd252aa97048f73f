// Runs the embedded coastal scenario through the installed library; exits 0 when
// the result is the one the library's own tests expect (a finite J, Delta = 29.7 m).
#include <guidance/config.hpp>
#include <guidance/simulate.hpp>
#include <guidance/version.hpp>

#include <cmath>
#include <cstdio>

int main() {
  guidance::Scenario sc = guidance::default_scenario(guidance::Mode::coastal);
  sc.simulation.horizon_s = 100.0;
  guidance::validate(sc);
  const auto r = guidance::simulate(sc);
  const double delta = guidance::lookahead_distance(sc.los, sc.ship.speed_mps);
  std::printf("guidance %s: J = %.6g, Delta = %.3f m\n", guidance::kVersion, r.cost.J, delta);
  return (std::isfinite(r.cost.J) && std::abs(delta - 29.7) < 1e-9) ? 0 : 1;
}
