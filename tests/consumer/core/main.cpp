// Simulates the embedded coastal scenario through the installed guidance::guidance, and decodes a
// voyage through the installed guidance::voyage_analysis (decoder, time base, GeographicLib frame).
#include <guidance/config.hpp>
#include <guidance/simulate.hpp>
#include <voyage/analysis/observations.hpp>
#include <voyage/analysis/tracks.hpp>
#include <voyage/voyage_decoder.hpp>

#include <cmath>
#include <cstdio>

int main() {
  guidance::Scenario sc = guidance::default_scenario(guidance::Mode::coastal);
  sc.simulation.horizon_s = 600.0;
  guidance::validate(sc);
  const auto r = guidance::simulate(sc);
  std::printf("core consumer: J = %.6g, final Pe = %.3f m\n", r.cost.J, r.metrics.final_cross_track_m);

  namespace va = voyage::analysis;
  va::ObservationCollector collector;
  {
    voyage::VoyageDecoder decoder(collector);
    voyage::feed_text(decoder,
                      "$GPZDA,092211.00,20,07,2015,00,00*6C\r\n"
                      "$GPGGA,092212.00,5800.0000,N,01000.0000,E,1,08,1.0,5.0,M,40.0,M,,*62\r\n");
  }
  const va::Observations obs = collector.take();
  const va::LocalFrame frame(58.0, 10.0);
  const va::LocalFrame::LatLon back = frame.to_geodetic(frame.to_local(58.01, 10.0).north_m, 0.0);
  std::printf("core consumer: %zu fix(es), first at %s; 58.01 N back as %.9f\n", obs.fixes.size(),
              obs.fixes.empty() ? "-" : va::iso_utc(obs.fixes.front().t).c_str(), back.lat_deg);
  const bool voyage_ok = obs.fixes.size() == 1 && std::abs(back.lat_deg - 58.01) < 1e-9;
  return std::isfinite(r.cost.J) && r.cost.J > 0.0 && voyage_ok ? 0 : 1;
}
