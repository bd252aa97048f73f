// `voyage synth`: a voyage-data-recorder log (NMEA 0183 + AIS) written from a simulated run, so
// that `voyage analyse` and `fit-nomoto` can be checked on a voyage whose truth is known.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace guidance::apps {

struct SynthFlags {
  std::string own_csv;               // the own ship's run: sim-los --csv (t_s, x_m, y_m, psi_deg; r, delta, u optional)
  std::string origin = "57.7,11.9";  // LAT,LON of the run's x = y = 0 [deg]
  std::string start_utc = "2026-01-01T00:00:00Z";  // UTC of the run's t = 0
  std::uint32_t own_mmsi = 257000001;  // the own ship's MMSI (its VDO reports); 0 = no VDO
  std::vector<std::string> targets;  // "MMSI,N_M,E_M,COG_DEG,SOG_MPS[,LENGTH_M]": straight-running targets at t = 0
  double report_interval_s = 10.0;   // a target's AIS position report interval [s]
  double position_noise_m = 0.0;     // GGA noise, standard deviation per axis [m]
  double heading_noise_deg = 0.0;    // HDT noise [deg]
  double dropout = 0.0;              // probability that a sentence is left out
  double corrupt = 0.0;              // probability that a sentence is damaged (bad checksum)
  std::uint64_t seed = 1;            // seeds noise and faults
  std::string out;                   // the log file
  bool quiet = false;                // no summary on stderr
};

CLI::App* add_synth_command(CLI::App& app, SynthFlags& f);
int run_synth(const SynthFlags& f);

}  // namespace guidance::apps
