#include "voyage_synth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

#include "exit_codes.hpp"
#include "guidance/config.hpp"
#include "input_files.hpp"
#include "output_files.hpp"
#include "voyage/analysis/observations.hpp"
#include "voyage/analysis/tracks.hpp"
#include "voyage/synth/vdr_writer.hpp"

namespace guidance::apps {
namespace {

namespace va = voyage::analysis;
namespace vs = voyage::synth;
constexpr double kRad = std::numbers::pi / 180.0;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

double number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw UsageError(what, "'" + text + "' is not a finite number");
  return v;
}

// The run's rows at whole seconds (the recorder writes at 1 Hz), by column name.
struct Run {
  std::vector<std::map<std::string, double>> rows;
};

Run read_run(const std::string& path) {
  const std::string text = read_all(path);
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError("'" + path + "' is empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line, ',');
  for (const char* need : {"t_s", "x_m", "y_m", "psi_deg"})
    if (std::find(header.begin(), header.end(), need) == header.end())
      throw InputError("'" + path + "' has no column " + need + " (a sim-los --csv file has t_s, x_m, y_m, psi_deg, ...)");
  Run run;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != header.size())
      throw InputError("'" + path + "' line " + std::to_string(line_no) + ": " + std::to_string(f.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < f.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      row[header[i]] = (end && *end == '\0' && !f[i].empty()) ? v : std::numeric_limits<double>::quiet_NaN();
    }
    const double t = row["t_s"];
    if (!std::isfinite(t)) throw InputError("'" + path + "' line " + std::to_string(line_no) + ": t_s is not a number");
    if (std::abs(t - std::round(t)) < 1e-6) run.rows.push_back(std::move(row));
  }
  if (run.rows.size() < 3) throw InputError("'" + path + "' has fewer than 3 samples at whole seconds");
  return run;
}

double col(const std::map<std::string, double>& r, const char* k) {
  const auto it = r.find(k);
  return it == r.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

}  // namespace

CLI::App* add_synth_command(CLI::App& app, SynthFlags& f) {
  CLI::App* s = app.add_subcommand("synth",
      "Write a voyage-data-recorder log from a simulated run: the own ship from a sim-los --csv file (ZDA, GGA,\n"
      "VTG, HDT, ROT, RSA, VBW at 1 Hz and its AIS VDO), straight-running targets as AIS type 1 and 5, with\n"
      "optional noise, dropouts and corrupted lines (seeded). Its truth is the run: voyage analyse and\n"
      "fit-nomoto can then be checked against it.\n"
      "Example: sim-los --csv run.csv && voyage synth --own-csv run.csv --target 219000001,3000,200,180,6 --out log.nmea");
  s->add_option("--own-csv", f.own_csv, "the own ship's run (sim-los --csv: t_s, x_m, y_m, psi_deg; r_degps, delta_deg, u_mps used when present)")
      ->required();
  s->add_option("--origin", f.origin, "LAT,LON [deg] of the run's x = y = 0")->capture_default_str();
  s->add_option("--start-utc", f.start_utc, "UTC of the run's t = 0 (ISO 8601)")->capture_default_str();
  s->add_option("--own-mmsi", f.own_mmsi, "the own ship's MMSI for its VDO reports (0: none)")->capture_default_str();
  s->add_option("--target", f.targets, "MMSI,N_M,E_M,COG_DEG,SOG_MPS[,LENGTH_M]: a straight-running target at t = 0 (repeatable)");
  s->add_option("--report-interval-s", f.report_interval_s, "targets' AIS report interval [s]")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  s->add_option("--noise-m", f.position_noise_m, "GGA position noise, standard deviation per axis [m]")->check(CLI::Range(0.0, 1000.0));
  s->add_option("--heading-noise-deg", f.heading_noise_deg, "HDT noise, standard deviation [deg]")->check(CLI::Range(0.0, 90.0));
  s->add_option("--dropout", f.dropout, "probability that a sentence is left out")->check(CLI::Range(0.0, 1.0));
  s->add_option("--corrupt", f.corrupt, "probability that a sentence is damaged (bad checksum)")->check(CLI::Range(0.0, 1.0));
  s->add_option("--seed", f.seed, "seed of the noise and the faults")->capture_default_str();
  s->add_option("--out", f.out, "the log file (written whole or not at all)")->required();
  s->add_flag("--quiet", f.quiet, "no summary on stderr");
  return s;
}

int run_synth(const SynthFlags& f) {
  const std::vector<std::string> o = split(f.origin, ',');
  if (o.size() != 2) throw UsageError("--origin", "give LAT,LON, got '" + f.origin + "'");
  const double lat0 = number(o[0], "--origin latitude"), lon0 = number(o[1], "--origin longitude");
  if (std::abs(lat0) > 85.0 || std::abs(lon0) > 180.0) throw UsageError("--origin", "latitude within +-85, longitude within +-180");
  const std::optional<double> t0 = va::parse_iso_utc(f.start_utc);
  if (!t0) throw UsageError("--start-utc", "'" + f.start_utc + "' is not an ISO 8601 UTC time");
  check_writable(f.out);
  const Run run = read_run(f.own_csv);
  const va::LocalFrame frame(lat0, lon0);

  std::vector<vs::OwnSample> own;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const auto& r = run.rows[k];
    vs::OwnSample s;
    s.t_utc_s = *t0 + col(r, "t_s");
    const va::LocalFrame::LatLon g = frame.to_geodetic(col(r, "x_m"), col(r, "y_m"));
    s.lat_deg = g.lat_deg;
    s.lon_deg = g.lon_deg;
    // Course and speed over ground from the positions either side (what a GNSS receiver reports).
    const auto& a = run.rows[k > 0 ? k - 1 : k];
    const auto& b = run.rows[k + 1 < run.rows.size() ? k + 1 : k];
    const double dt = col(b, "t_s") - col(a, "t_s");
    const double dn = col(b, "x_m") - col(a, "x_m"), de = col(b, "y_m") - col(a, "y_m");
    s.sog_mps = std::hypot(dn, de) / dt;
    s.cog_rad = std::fmod(std::atan2(de, dn) + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
    s.heading_rad = std::fmod(col(r, "psi_deg") * kRad + 8.0 * std::numbers::pi, 2.0 * std::numbers::pi);
    s.rot_radps = col(r, "r_degps") * kRad;
    s.rudder_rad = col(r, "delta_deg") * kRad;
    s.stw_mps = col(r, "u_mps");
    own.push_back(s);
  }
  const double duration = col(run.rows.back(), "t_s") - col(run.rows.front(), "t_s");

  std::vector<vs::TargetSample> targets;
  std::vector<vs::TargetStatic> statics;
  for (const std::string& spec : f.targets) {
    const std::vector<std::string> p = split(spec, ',');
    if (p.size() != 5 && p.size() != 6) throw UsageError("--target", "give MMSI,N_M,E_M,COG_DEG,SOG_MPS[,LENGTH_M], got '" + spec + "'");
    const double mmsi = number(p[0], "--target MMSI");
    if (!(mmsi >= 1 && mmsi <= 999999999 && mmsi == std::floor(mmsi))) throw UsageError("--target", "MMSI must be 1..999999999, got " + p[0]);
    const double n0 = number(p[1], "--target N_M"), e0 = number(p[2], "--target E_M");
    const double cog = number(p[3], "--target COG_DEG") * kRad, sog = number(p[4], "--target SOG_MPS");
    if (sog < 0.0 || sog > 30.0) throw UsageError("--target", "SOG_MPS must be in [0, 30], got " + p[4]);
    const double length = p.size() == 6 ? number(p[5], "--target LENGTH_M") : 100.0;
    if (!(length > 0.0 && length <= 500.0)) throw UsageError("--target", "LENGTH_M must be in (0, 500], got " + p[5]);
    for (double t = col(run.rows.front(), "t_s"); t <= col(run.rows.front(), "t_s") + duration + 1e-9; t += f.report_interval_s) {
      vs::TargetSample s;
      s.t_utc_s = *t0 + t;
      s.mmsi = static_cast<std::uint32_t>(mmsi);
      const va::LocalFrame::LatLon g = frame.to_geodetic(n0 + sog * std::cos(cog) * t, e0 + sog * std::sin(cog) * t);
      s.lat_deg = g.lat_deg;
      s.lon_deg = g.lon_deg;
      s.sog_mps = sog;
      s.cog_rad = std::fmod(cog + 8.0 * std::numbers::pi, 2.0 * std::numbers::pi);
      s.heading_rad = s.cog_rad;
      targets.push_back(s);
    }
    vs::TargetStatic st;
    st.mmsi = static_cast<std::uint32_t>(mmsi);
    st.name = "TARGET " + p[0].substr(p[0].size() > 4 ? p[0].size() - 4 : 0);
    st.ship_type = 70;
    st.to_bow = st.to_stern = static_cast<int>(std::lround(length / 2.0));
    st.to_port = st.to_starboard = static_cast<int>(std::lround(length / 13.0));
    statics.push_back(st);
  }
  vs::SynthOptions opt;
  opt.seed = f.seed;
  opt.position_noise_m = f.position_noise_m;
  opt.heading_noise_deg = f.heading_noise_deg;
  opt.dropout_probability = f.dropout;
  opt.corrupt_probability = f.corrupt;
  opt.own_mmsi = f.own_mmsi;
  std::string log;
  const vs::SynthSummary sum = vs::write_vdr_log(own, targets, statics, opt, log);
  write_file_atomically(f.out, log);
  if (!f.quiet)
    std::cerr << "voyage synth: " << sum.lines << " lines (" << sum.nmea_sentences << " NMEA, " << sum.ais_sentences << " AIS), "
              << sum.dropped << " dropped, " << sum.corrupted << " corrupted, " << sum.orphaned << " orphaned fragments; wrote "
              << f.out << "\n";
  return 0;
}

}  // namespace guidance::apps
