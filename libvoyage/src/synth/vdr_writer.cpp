// The VDR log writer (see vdr_writer.hpp): sentences built field by field in the layouts the
// decoders read (nmea_sentences.cpp, ais_message.cpp), numbers rounded in integers (so that a
// value never prints as "-0.0" or "360.00"), then the line faults applied per sentence.
#include "voyage/synth/vdr_writer.hpp"

#include "../civil_days.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace voyage::synth {

namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Metres per degree of latitude on the mean Earth sphere: enough to turn a noise level in metres
// into degrees (the decoders need no geodesy, so this library has none).
constexpr double kMetresPerDeg = 6371008.8 * std::numbers::pi / 180.0;
// IEC 61162-1: 82 characters with the start character and CR LF, so 80 before the CR LF.
constexpr std::size_t kMaxSentence = 80;

// ---------------------------------------------------------------------------------------------
// Random variates: SplitMix64 (Steele, Lea, Flood 2014) with the uniform and normal variates
// written here, because <random>'s distributions are not the same algorithm on every standard
// library and the same seed must give the same log.

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Standard normal by Box-Muller (one of the pair: simpler than keeping the other, and cheap).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]: the log stays finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

// ---------------------------------------------------------------------------------------------
// Numbers and times as the sentences write them

std::int64_t pow10(int decimals) {
  std::int64_t p = 1;
  for (int i = 0; i < decimals; ++i) p *= 10;
  return p;
}

// `units` of 10^-decimals as a decimal text: (12345, 2) -> "123.45", (-5, 1) -> "-0.5".
std::string decimal(std::int64_t units, int decimals) {
  const std::int64_t p = pow10(decimals);
  const std::uint64_t a = units < 0 ? 0 - static_cast<std::uint64_t>(units) : static_cast<std::uint64_t>(units);
  char buf[64];
  int n = std::snprintf(buf, sizeof buf, "%s%llu", units < 0 ? "-" : "",
                        static_cast<unsigned long long>(a / static_cast<std::uint64_t>(p)));
  if (decimals > 0)
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ".%0*llu", decimals,
                       static_cast<unsigned long long>(a % static_cast<std::uint64_t>(p)));
  return std::string(buf, static_cast<std::size_t>(n));
}

// A value rounded to `decimals` (half away from zero); a value that rounds to zero is unsigned.
std::string fixed(double v, int decimals) {
  return decimal(std::llround(v * static_cast<double>(pow10(decimals))), decimals);
}

double wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0.0) d += 360.0;
  return d;
}

// A direction rounded to `decimals` in [0, 360): 359.996 at two decimals is 0.00, not 360.00.
std::int64_t direction_units(double deg, int decimals) {
  const std::int64_t full = 360 * pow10(decimals);
  const std::int64_t k = std::llround(wrap360(deg) * static_cast<double>(pow10(decimals)));
  return k >= full ? k - full : k;
}

// Floor division: times before 1970 still land on the right day and second.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

using Civil = detail::CivilDate;  // days since 1970-01-01 -> date: ../civil_days.hpp
using detail::civil_from_days;

constexpr std::int64_t kCentisPerDay = 8640000;

// POSIX seconds -> centiseconds, the resolution of the written times; rounding first makes the
// date, the time of day and the second of one sample agree (59.996 is the next minute's 00.00).
std::int64_t centiseconds(double t) { return std::llround(t * 100.0); }

// "hhmmss.ss"
std::string time_of_day(std::int64_t cs) {
  const std::int64_t c = cs - floor_div(cs, kCentisPerDay) * kCentisPerDay;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%02lld%02lld%02lld.%02lld", static_cast<long long>(c / 360000),
                static_cast<long long>(c / 6000 % 60), static_cast<long long>(c / 100 % 60),
                static_cast<long long>(c % 100));
  return buf;
}

// ZDA fields: time, day, month, year, zone hours and minutes (UTC).
std::string zda_fields(std::int64_t cs) {
  const Civil c = civil_from_days(floor_div(cs, kCentisPerDay));
  char buf[64];
  std::snprintf(buf, sizeof buf, ",%02u,%02u,%04lld,00,00", c.d, c.m, static_cast<long long>(c.y));
  return time_of_day(cs) + buf;
}

// "ddmm.mmmmmm,N" / "dddmm.mmmmmm,E", rounded in millionths of a minute so that 59.9999996' carries
// into the next degree instead of printing as 60.000000'.
std::string position_field(double deg, bool lat) {
  const std::int64_t micro_min = std::llround(std::fabs(deg) * 60.0 * 1e6);
  const std::int64_t d = micro_min / 60000000, rem = micro_min % 60000000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%0*lld%02lld.%06lld,", lat ? 2 : 3, static_cast<long long>(d),
                static_cast<long long>(rem / 1000000), static_cast<long long>(rem % 1000000));
  const bool negative = deg < 0.0 && micro_min != 0;
  return buf + std::string(1, lat ? (negative ? 'S' : 'N') : (negative ? 'W' : 'E'));
}

bool finite(double v) { return std::isfinite(v); }

// ---------------------------------------------------------------------------------------------
// AIS bits

class BitWriter {
 public:
  BitWriter& u(std::uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) bits_.push_back(((v >> i) & 1u) != 0);
    return *this;
  }
  // Two's complement in n bits.
  BitWriter& s(std::int64_t v, int n) { return u(static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << n) - 1), n); }
  // Six-bit ASCII, upper-cased, padded with '@' (0) to `chars`; the decoder ends the text at '@'.
  BitWriter& text(std::string_view t, std::size_t chars) {
    for (std::size_t i = 0; i < chars; ++i) u(i < t.size() ? sixbit(t[i]) : 0u, 6);
    return *this;
  }
  std::vector<bool> take() { return std::move(bits_); }

 private:
  static unsigned sixbit(char ch) {
    unsigned c = static_cast<unsigned char>(ch);
    if (c >= 'a' && c <= 'z') c -= 32;
    if (c >= 64 && c <= 95) return c - 64;
    if (c >= 32 && c <= 63) return c;
    return '?';  // not in the six-bit set
  }
  std::vector<bool> bits_;
};

// An integer field's value limited to its range [lo, hi] (lo >= 0).
unsigned clamp_int(int v, int lo, int hi) { return static_cast<unsigned>(std::clamp(v, lo, hi)); }

// 1/10000 minute; 181 / 91 degrees are "not available".
std::int64_t lon_raw(double deg) {
  return finite(deg) && std::fabs(deg) <= 180.0 ? std::llround(deg * 600000.0) : 181 * 600000;
}
std::int64_t lat_raw(double deg) {
  return finite(deg) && std::fabs(deg) <= 90.0 ? std::llround(deg * 600000.0) : 91 * 600000;
}
// 0.1 kn; 1022 is "102.2 kn or more".
std::uint64_t sog_raw(double kn) {
  if (!finite(kn)) return 1023;
  return static_cast<std::uint64_t>(std::clamp<std::int64_t>(std::llround(kn * 10.0), 0, 1022));
}
std::uint64_t cog_raw(double deg) {
  return finite(deg) ? static_cast<std::uint64_t>(direction_units(deg, 1)) : 3600;
}
std::uint64_t heading_raw(double deg) {
  return finite(deg) ? static_cast<std::uint64_t>(direction_units(deg, 0)) : 511;
}

// The UTC second of a report made at `t` (a transponder stamps the second its fix is in).
unsigned utc_second(double t) {
  const auto s = static_cast<std::int64_t>(std::floor(t));
  return static_cast<unsigned>(s - floor_div(s, 60) * 60);
}

// A sample in the message's units (NaN stays NaN: "not available").
ClassAReport class_a_of(const TargetSample& s) {
  ClassAReport r;
  r.mmsi = s.mmsi;
  r.rot_raw = rot_ais(s.rot_radps * kDegPerRad * 60.0);
  r.sog_kn = s.sog_mps / kKnotMps;
  r.lat_deg = s.lat_deg;
  r.lon_deg = s.lon_deg;
  r.cog_deg = s.cog_rad * kDegPerRad;
  r.heading_deg = s.heading_rad * kDegPerRad;
  r.second = utc_second(s.t_utc_s);
  return r;
}

// ---------------------------------------------------------------------------------------------
// The log

bool valid_talker(std::string_view t) {
  auto ok = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); };
  return t.size() == 2 && std::all_of(t.begin(), t.end(), ok);
}

void check(const SynthOptions& o) {
  for (const std::string* t : {&o.gnss_talker, &o.heading_talker, &o.rudder_talker, &o.log_talker, &o.ais_talker})
    if (!valid_talker(*t)) throw std::invalid_argument("talker '" + *t + "' is not two characters A-Z, 0-9");
  auto probability = [](double p, const char* what) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string(what) + " not in [0, 1]");
  };
  probability(o.dropout_probability, "dropout_probability");
  probability(o.corrupt_probability, "corrupt_probability");
  if (!(o.position_noise_m >= 0.0) || !(o.heading_noise_deg >= 0.0))
    throw std::invalid_argument("noise levels must be >= 0");
}

class LogWriter {
 public:
  LogWriter(const SynthOptions& o, std::string& out) : opt_(o), out_(out) {
    // Two streams, so that the line faults drawn do not shift the noise and the reverse.
    SplitMix64 root(o.seed);
    noise_ = SplitMix64(root.next());
    faults_ = SplitMix64(root.next());
  }

  void own_sample(const OwnSample& s) {
    const std::int64_t cs = centiseconds(s.t_utc_s);
    // Drawn for every sample, whatever it holds, so a sample's noise does not depend on the
    // sentences of the samples before it.
    const double north = noise_.normal() * opt_.position_noise_m;
    const double east = noise_.normal() * opt_.position_noise_m;
    const double heading_error = noise_.normal() * opt_.heading_noise_deg;
    if (const std::int64_t second = floor_div(cs, 100); last_zda_second_ != second) {
      last_zda_second_ = second;
      nmea(opt_.gnss_talker, "ZDA", zda_fields(cs));
    }
    if (finite(s.lat_deg) && finite(s.lon_deg)) gga(cs, s.lat_deg, s.lon_deg, north, east);
    if (finite(s.sog_mps) || finite(s.cog_rad)) vtg(s.sog_mps, s.cog_rad);
    if (finite(s.heading_rad)) {
      const double heading_deg = s.heading_rad * kDegPerRad + heading_error;
      nmea(opt_.heading_talker, "HDT", decimal(direction_units(heading_deg, 2), 2) + ",T");
    }
    if (finite(s.rot_radps)) nmea(opt_.heading_talker, "ROT", fixed(s.rot_radps * kDegPerRad * 60.0, 1) + ",A");
    // Single rudder: the starboard pair, the port pair empty.
    if (finite(s.rudder_rad)) nmea(opt_.rudder_talker, "RSA", fixed(s.rudder_rad * kDegPerRad, 1) + ",A,,");
    // Longitudinal water speed only; no transverse speed, the ground speeds not available (V).
    if (finite(s.stw_mps)) nmea(opt_.log_talker, "VBW", fixed(s.stw_mps / kKnotMps, 2) + ",,A,,,V");
  }

  // The own ship's transponder: the true (noise-free) state, as its own GNSS would give it.
  void vdo(const OwnSample& s) {
    const TargetSample as_report{s.t_utc_s, opt_.own_mmsi, s.lat_deg, s.lon_deg, s.sog_mps, s.cog_rad,
                                 s.heading_rad, s.rot_radps};
    ais("VDO", encode_class_a(class_a_of(as_report)));
  }

  void target(const TargetSample& s) { ais("VDM", encode_class_a(class_a_of(s))); }

  void static_report(const TargetStatic& s) { ais("VDM", encode_static_voyage(s)); }

  const SynthSummary& summary() const { return summary_; }

 private:
  enum class Fate { intact, dropped, corrupted };

  void gga(std::int64_t cs, double lat, double lon, double north_m, double east_m) {
    lat = std::clamp(lat + north_m / kMetresPerDeg, -90.0, 90.0);
    // East metres shrink with the latitude's cosine (kept off zero at the poles).
    lon += east_m / (kMetresPerDeg * std::max(std::cos(lat / kDegPerRad), 1e-6));
    if (lon > 180.0) lon -= 360.0;
    if (lon < -180.0) lon += 360.0;
    // Quality 1 (GPS fix), 10 satellites, HDOP 1.0, altitude and geoid separation 0.
    nmea(opt_.gnss_talker, "GGA",
         time_of_day(cs) + "," + position_field(lat, true) + "," + position_field(lon, false) +
             ",1,10,1.0,0.0,M,0.0,M,,");
  }

  void vtg(double sog_mps, double cog_rad) {
    const std::string cog = finite(cog_rad) ? decimal(direction_units(cog_rad * kDegPerRad, 1), 1) : "";
    const bool sog = finite(sog_mps);
    const std::string kn = sog ? fixed(sog_mps / kKnotMps, 2) : "", kmh = sog ? fixed(sog_mps * 3.6, 2) : "";
    nmea(opt_.gnss_talker, "VTG", cog + ",T,,M," + kn + ",N," + kmh + ",K,A");
  }

  void nmea(std::string_view talker, std::string_view formatter, const std::string& fields) {
    std::string body = "$";
    body.append(talker).append(formatter).append(",").append(fields);
    write_message({nmea_checksum_sentence(body)}, false);
  }

  // Channels alternate as a transponder's do; a multi-fragment message takes the next sequence id.
  void ais(std::string_view formatter, const std::vector<bool>& bits) {
    channel_b_ = !channel_b_;
    std::vector<std::string> sentences =
        ais_sentences(opt_.ais_talker, formatter, bits, channel_b_ ? "B" : "A", sequence_id_);
    if (sentences.size() > 1) sequence_id_ = (sequence_id_ + 1) % 10;
    write_message(std::move(sentences), true);
  }

  // The line faults, sentence by sentence. Four variates per sentence, always: whether a sentence
  // is dropped does not depend on the corruption probability.
  Fate fate(std::string& sentence) {
    const double drop = faults_.uniform(), corrupt = faults_.uniform();
    const double where = faults_.uniform(), what = faults_.uniform();
    if (drop < opt_.dropout_probability) return Fate::dropped;
    if (corrupt < opt_.corrupt_probability) {
      damage(sentence, where, what);
      return Fate::corrupted;
    }
    return Fate::intact;
  }

  // One character of the data fields (after the address, before '*') becomes another letter or
  // digit: the XOR changes, so the checksum fails, and no framing character ('$', '!', '\', '*',
  // ',') is created, so the line stays one sentence with one reject.
  static void damage(std::string& sentence, double where, double what) {
    static constexpr std::string_view kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    const std::size_t first = sentence.find(',') + 1, star = sentence.rfind('*');
    const std::size_t n = star > first ? star - first : 0;
    // Without data fields (not written here) the checksum's last digit is changed instead.
    const std::size_t at =
        n ? first + std::min(n - 1, static_cast<std::size_t>(where * static_cast<double>(n))) : sentence.size() - 1;
    char c = kAlphabet[std::min<std::size_t>(34, static_cast<std::size_t>(what * 35.0))];
    if (c == sentence[at]) c = kAlphabet[35];
    sentence[at] = c;
  }

  void write_message(std::vector<std::string> sentences, bool is_ais) {
    std::vector<Fate> fates;
    std::size_t lost = 0;
    for (std::string& s : sentences) {
      fates.push_back(fate(s));
      lost += fates.back() != Fate::intact;
    }
    // The decoder cannot reassemble a message with a fragment missing: its intact fragments are
    // rejected as orphans (or incomplete) too.
    if (sentences.size() > 1 && lost > 0) summary_.orphaned += sentences.size() - lost;
    for (std::size_t i = 0; i < sentences.size(); ++i) {
      if (fates[i] == Fate::dropped) {
        ++summary_.dropped;
        continue;
      }
      summary_.corrupted += fates[i] == Fate::corrupted;
      out_.append(sentences[i]).append("\r\n");
      ++summary_.lines;
      ++(is_ais ? summary_.ais_sentences : summary_.nmea_sentences);
    }
  }

  const SynthOptions& opt_;
  std::string& out_;
  SplitMix64 noise_{0}, faults_{0};
  SynthSummary summary_;
  std::optional<std::int64_t> last_zda_second_;
  bool channel_b_ = true;  // the first message goes on A
  int sequence_id_ = 0;
};

enum class Kind : std::uint8_t { own, vdo, target, static_data };  // the order at equal times

struct Event {
  double t;
  Kind kind;
  std::size_t index;
};

// Own-ship indices with a time, in time order (stable: equal times keep the input order).
std::vector<std::size_t> own_order(std::span<const OwnSample> own) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < own.size(); ++i)
    if (finite(own[i].t_utc_s)) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return own[a].t_utc_s < own[b].t_utc_s; });
  return idx;
}

// Static i of n at start + i * interval / n + k * interval up to `end`, and at least once (a first
// report after `end` is made at `end`), so a short run still names every target.
void schedule_statics(std::size_t n, double interval, double start, double end, std::vector<Event>& events) {
  for (std::size_t i = 0; i < n; ++i) {
    const double first = interval > 0.0 ? start + interval * static_cast<double>(i) / static_cast<double>(n) : start;
    events.push_back({std::min(first, end), Kind::static_data, i});
    if (interval <= 0.0) continue;
    for (double t = first + interval; t <= end; t += interval) events.push_back({t, Kind::static_data, i});
  }
}

std::vector<Event> schedule(std::span<const OwnSample> own, std::span<const TargetSample> targets,
                            std::size_t n_statics, const SynthOptions& o) {
  std::vector<Event> events;
  std::optional<double> last_vdo;
  for (const std::size_t i : own_order(own)) {
    const double t = own[i].t_utc_s;
    events.push_back({t, Kind::own, i});
    if (o.own_mmsi != 0 && (!last_vdo || t - *last_vdo >= o.vdo_interval_s - 1e-6)) {
      events.push_back({t, Kind::vdo, i});
      last_vdo = t;
    }
  }
  for (std::size_t i = 0; i < targets.size(); ++i)
    if (finite(targets[i].t_utc_s)) events.push_back({targets[i].t_utc_s, Kind::target, i});
  double start = 0.0, end = 0.0;
  if (!events.empty()) {
    const auto [lo, hi] =
        std::minmax_element(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
    start = lo->t;
    end = hi->t;
  }
  schedule_statics(n_statics, o.static_interval_s, start, end, events);
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.t < b.t || (a.t == b.t && a.kind < b.kind);
  });
  return events;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public

std::string nmea_checksum_sentence(std::string_view body) {
  unsigned x = 0;
  for (std::size_t i = 1; i < body.size(); ++i) x ^= static_cast<unsigned char>(body[i]);
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out(body);
  out.push_back('*');
  out.push_back(kHex[(x >> 4) & 15]);
  out.push_back(kHex[x & 15]);
  return out;
}

std::string armour(const std::vector<bool>& bits, int& fill_bits) {
  fill_bits = static_cast<int>((6 - bits.size() % 6) % 6);
  std::string out;
  out.reserve((bits.size() + 5) / 6);
  for (std::size_t i = 0; i < bits.size(); i += 6) {
    unsigned v = 0;
    for (std::size_t k = i; k < i + 6; ++k) v = v << 1 | (k < bits.size() && bits[k] ? 1u : 0u);
    out.push_back(static_cast<char>(v < 40 ? v + 48 : v + 56));
  }
  return out;
}

int rot_ais(double rate_deg_per_min) {
  if (std::isnan(rate_deg_per_min)) return -128;
  const double m = std::min(4.733 * std::sqrt(std::fabs(rate_deg_per_min)), 126.0);
  const auto k = static_cast<int>(std::lround(m));
  return rate_deg_per_min < 0.0 ? -k : k;
}

std::vector<bool> encode_class_a(const ClassAReport& r) {
  BitWriter w;
  w.u(r.type, 6).u(0, 2).u(r.mmsi, 30).u(r.nav_status, 4).s(std::clamp(r.rot_raw, -128, 127), 8);
  w.u(sog_raw(r.sog_kn), 10).u(r.accuracy, 1).s(lon_raw(r.lon_deg), 28).s(lat_raw(r.lat_deg), 27);
  w.u(cog_raw(r.cog_deg), 12).u(heading_raw(r.heading_deg), 9).u(std::min(r.second, 63u), 6);
  w.u(r.maneuver, 2).u(0, 3).u(r.raim, 1).u(r.radio, 19);
  return w.take();
}

std::vector<bool> encode_static_voyage(const TargetStatic& d) {
  BitWriter w;
  w.u(5, 6).u(0, 2).u(d.mmsi, 30).u(0, 2).u(0, 30);  // type, repeat, MMSI, AIS version, IMO
  w.text(d.callsign, 7).text(d.name, 20).u(clamp_int(d.ship_type, 0, 255), 8);
  w.u(clamp_int(d.to_bow, 0, 511), 9).u(clamp_int(d.to_stern, 0, 511), 9);
  w.u(clamp_int(d.to_port, 0, 63), 6).u(clamp_int(d.to_starboard, 0, 63), 6);
  w.u(1, 4);                                 // EPFD: GPS
  w.u(0, 4).u(0, 5).u(24, 5).u(60, 6);       // ETA month, day, hour, minute: not available
  w.u(0, 8).text("", 20).u(0, 1).u(0, 1);    // draught, destination, DTE ready, spare
  return w.take();
}

std::vector<std::string> ais_sentences(std::string_view talker, std::string_view formatter,
                                       const std::vector<bool>& bits, std::string_view channel, int sequence_id) {
  if (sequence_id < 0 || sequence_id > 9) throw std::invalid_argument("AIS sequence id not in 0-9");
  int fill = 0;
  const std::string payload = armour(bits, fill);
  auto head = [&](std::size_t count, std::size_t number, std::string_view seq) {
    std::string h = "!";
    h.append(talker).append(formatter).append(",").append(std::to_string(count)).append(",");
    h.append(std::to_string(number)).append(",").append(seq).append(",").append(channel).append(",");
    return h;
  };
  auto sentence = [&](std::string h, std::string_view chunk, int f) {
    h.append(chunk).append(",").append(std::to_string(f));
    return nmea_checksum_sentence(h);
  };
  constexpr std::size_t kTail = 5;  // ",f*HH"
  if (const std::string h = head(1, 1, ""); h.size() + payload.size() + kTail <= kMaxSentence)
    return {sentence(h, payload, fill)};
  const std::string seq = std::to_string(sequence_id);
  const std::size_t room = kMaxSentence - kTail - head(9, 9, seq).size();
  const std::size_t count = (payload.size() + room - 1) / room;
  if (count > 9) throw std::invalid_argument("AIS payload needs more than 9 fragments");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const bool last = i + 1 == count;
    out.push_back(sentence(head(count, i + 1, seq), std::string_view(payload).substr(i * room, room), last ? fill : 0));
  }
  return out;
}

SynthSummary write_vdr_log(std::span<const OwnSample> own, std::span<const TargetSample> targets,
                           std::span<const TargetStatic> statics, const SynthOptions& options, std::string& out) {
  check(options);
  LogWriter w(options, out);
  for (const Event& e : schedule(own, targets, statics.size(), options)) {
    switch (e.kind) {
      case Kind::own: w.own_sample(own[e.index]); break;
      case Kind::vdo: w.vdo(own[e.index]); break;
      case Kind::target: w.target(targets[e.index]); break;
      case Kind::static_data: w.static_report(statics[e.index]); break;
    }
  }
  return w.summary();
}

}  // namespace voyage::synth
