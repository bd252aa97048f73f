// A voyage-data-recorder log writer: the inverse of the decoders (issue 13 section 6). From a
// simulated run (the own ship's sensor samples, the targets' AIS reports and static data) it
// writes the NMEA 0183 / AIS lines a VDR would have recorded, so that decoding the log gives the
// run back within each sentence's resolution, and, with noise, dropouts and corrupted lines, the
// imperfect logs the analysis must cope with.
//
// The log: one sentence per line, each ending in CR LF (as IEC 61162-1 transmits it), at most 82
// characters with the CR LF, upper-case hex checksums. In time order (a stable sort by time; at
// equal times the own ship's sentences first, then its VDO, then the targets' VDM, then statics):
//
//   per own sample   $<gnss>ZDA (the first sample of each UTC second), $<gnss>GGA, $<gnss>VTG,
//                    $<heading>HDT, $<heading>ROT, $<rudder>RSA, $<log>VBW; a sentence whose input
//                    is NaN is not written (GGA needs lat and lon; VTG is written when SOG or COG
//                    is given, the other field left empty)
//   own ship         !AIVDO type 1 every vdo_interval_s (from the first sample), when own_mmsi != 0
//   per target sample !AIVDM type 1 (the caller gives the samples at their report times)
//   per static       !AIVDM type 5 (two fragments) every static_interval_s, the statics staggered
//                    evenly over the interval from the earliest sample time, each at least once
//
// Resolutions (what decode(write(run)) gives back, within half a unit):
//   ZDA / GGA time   0.01 s (hhmmss.ss)          GGA lat / lon   1e-6 minute (1/6e7 deg, ~2 mm)
//   VTG COG          0.1 deg, SOG 0.01 kn and 0.01 km/h           HDT heading 0.01 deg
//   ROT              0.1 deg/min                 RSA rudder      0.1 deg (starboard, + = starboard)
//   VBW STW          0.01 kn (longitudinal)
//   AIS type 1       lat / lon 1/600000 deg (1/10000 minute), SOG 0.1 kn (1023 n/a, 102.2 kn and
//                    more as 1022), COG 0.1 deg (3600 n/a), heading 1 deg (511 n/a), ROT as ROT_AIS
//                    (4.733 sqrt(deg/min), -128 n/a), the UTC second of the report (floor of its
//                    time), nav status 0, accuracy 0, maneuver 0, RAIM 0, radio 0
//   AIS type 5       name (20) and call sign (7) in six-bit ASCII (upper-cased, characters outside
//                    the set become '?'), dimensions clamped to 0-511 / 0-63 m, ship type 0-255
//
// Times with the observation collector (voyage/analysis/observations.hpp): ZDA sets the clock,
// GGA carries its own time of day, every other own-ship sentence takes the clock, so they come
// back at the sample's time when the sample has a GGA (or starts its second with a ZDA). An AIS
// report takes the clock and its second: it comes back at the floor of its time when it lies in
// [own sample time, own sample time + 2 s] of the own sample written before it, i.e. targets must
// lie within the own ship's run (1 Hz samples suffice); reports before the first own sample have
// no time.
//
// Noise (own ship's sensors only: GGA and HDT; the AIS reports are sent as given, add target noise
// to the samples), dropouts and corrupted lines are drawn from two SplitMix64 streams seeded from
// `seed` (one for noise, one for line faults), with the uniform and normal variates written here
// rather than <random>'s distributions (whose algorithms differ between standard libraries): the
// same seed gives the same log byte for byte, and switching faults on or off does not change the
// noise. A corrupted line has one character of its data fields replaced by another letter or digit
// (a transmission error), so its checksum no longer matches and the decoder rejects it
// (bad_checksum). A fragment of a two-fragment message whose other fragment was dropped or corrupted
// is also rejected by the decoder (orphan_fragment or incomplete_message): SynthSummary counts those
// as `orphaned`, so that decoding the log gives
//   DecodeSummary::sentences == lines,   rejected() == corrupted + orphaned
// (provided no two type 5 messages with the same sequence id and channel come within the decoder's
// fragment_timeout_lines of each other: ids cycle 0-9 and channels alternate A/B, so 20 type 5
// messages would have to fall within 50 lines).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace voyage::synth {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One own-ship sample. Angles in radians (any range: wrapped), speeds in m/s. A NaN field is "not
// measured": the sentence carrying it is not written for this sample (a NaN time skips the sample).
struct OwnSample {
  double t_utc_s = kNaN;      // POSIX seconds (UTC, no leap seconds)
  double lat_deg = kNaN, lon_deg = kNaN;  // GGA (and the VDO)
  double sog_mps = kNaN;      // VTG (and the VDO)
  double cog_rad = kNaN;      // true course over ground: VTG (and the VDO)
  double heading_rad = kNaN;  // true heading: HDT (and the VDO)
  double rot_radps = kNaN;    // rate of turn, + = to starboard: ROT (and the VDO's ROT_AIS)
  double rudder_rad = kNaN;   // rudder angle, + = to starboard: RSA
  double stw_mps = kNaN;      // longitudinal speed through the water: VBW
};

// One target AIS position report (type 1) at its report time. NaN = "not available" in the message.
struct TargetSample {
  double t_utc_s = kNaN;      // POSIX seconds; the message carries its UTC second (NaN: skipped)
  std::uint32_t mmsi = 0;
  double lat_deg = kNaN, lon_deg = kNaN;
  double sog_mps = kNaN;
  double cog_rad = kNaN;
  double heading_rad = kNaN;
  double rot_radps = kNaN;    // -128 (not available) when NaN
};

// A target's static and voyage data (type 5); the voyage fields are sent as "not available".
struct TargetStatic {
  std::uint32_t mmsi = 0;
  std::string name;           // up to 20 six-bit characters
  std::string callsign;       // up to 7
  int ship_type = 0;          // 0 = not available, 70 = cargo, ...
  int to_bow = 0, to_stern = 0, to_port = 0, to_starboard = 0;  // metres from the GNSS antenna
};

struct SynthOptions {
  std::uint64_t seed = 1;               // seeds the noise and the line faults
  double position_noise_m = 0.0;        // GGA: standard deviation of the north and of the east error [m]
  double heading_noise_deg = 0.0;       // HDT: standard deviation of the heading error [deg]
  double dropout_probability = 0.0;     // each sentence (AIS fragment) is left out with this probability
  double corrupt_probability = 0.0;     // each sentence written is damaged with this probability
  std::uint32_t own_mmsi = 0;           // the own ship's MMSI for its VDO reports; 0 = no VDO
  double vdo_interval_s = 10.0;         // time between the own ship's VDO reports [s]
  double static_interval_s = 360.0;     // time between a target's type 5 reports [s]; <= 0: once
  std::string gnss_talker = "GP";       // ZDA, GGA, VTG
  std::string heading_talker = "HE";    // HDT, ROT (a gyro with its rate sensor)
  std::string rudder_talker = "AG";     // RSA (autopilot)
  std::string log_talker = "VD";        // VBW (Doppler log)
  std::string ais_talker = "AI";        // VDM, VDO
};

struct SynthSummary {
  std::uint64_t lines = 0;           // lines written (one sentence each), corrupted ones included
  std::uint64_t nmea_sentences = 0;  // '$' sentences written
  std::uint64_t ais_sentences = 0;   // '!' sentences (fragments) written
  std::uint64_t dropped = 0;         // sentences left out (dropouts)
  std::uint64_t corrupted = 0;       // sentences written damaged: the decoder rejects them (bad_checksum)
  std::uint64_t orphaned = 0;        // intact fragments of a message that lost another fragment to a
                                     // dropout or corruption: the decoder rejects them too
};

// Appends the log for the run to `out` (see the top of this file). Throws std::invalid_argument
// for a talker that is not two characters [A-Z0-9] or a probability outside [0, 1].
SynthSummary write_vdr_log(std::span<const OwnSample> own, std::span<const TargetSample> targets,
                           std::span<const TargetStatic> statics, const SynthOptions& options,
                           std::string& out);

// ---- Building blocks (exported for the tests and other writers)

// "$GPGGA,..." (or "!AIVDM,...") -> the same with "*HH": the XOR of everything after the start
// character, in upper-case hex. `body` must not contain '*'.
std::string nmea_checksum_sentence(std::string_view body);

// Six-bit armouring (ITU-R M.1371, IEC 61162-1): each 6 bits, most significant first, become one
// of '0'..'W' (0-39) and '`'..'w' (40-63); the last character is padded with zero bits, how many
// is returned in `fill_bits` (0-5).
std::string armour(const std::vector<bool>& bits, int& fill_bits);

// ROT_AIS from a turn indicator's rate [deg/min, + = starboard]: sign * round(4.733 sqrt(|rate|)),
// at most 126 in magnitude (708 deg/min and more); NaN gives -128 (not available).
int rot_ais(double rate_deg_per_min);

// A class A position report (type 1, 2 or 3) in the sentence's units; NaN = not available.
struct ClassAReport {
  unsigned type = 1;
  std::uint32_t mmsi = 0;
  unsigned nav_status = 0;        // 0 = under way using engine, 15 = not defined
  int rot_raw = -128;             // ROT_AIS (see rot_ais); -128 = not available
  double sog_kn = kNaN;
  bool accuracy = false;          // position accuracy better than 10 m
  double lon_deg = kNaN, lat_deg = kNaN;
  double cog_deg = kNaN;          // true, wrapped to [0, 360)
  double heading_deg = kNaN;      // true, wrapped to [0, 360)
  unsigned second = 60;           // UTC second of the report, 60 = not available
  unsigned maneuver = 0;          // 0 = not available
  bool raim = false;
  std::uint32_t radio = 0;        // 19-bit communication state
};

// The 168 bits of a class A position report.
std::vector<bool> encode_class_a(const ClassAReport& report);
// The 424 bits of a type 5 (static and voyage related data) report; ETA, draught and destination
// not available, IMO 0, AIS version 0, EPFD 1 (GPS), DTE ready.
std::vector<bool> encode_static_voyage(const TargetStatic& data);

// The sentences (each with its checksum, without CR LF) that carry `bits`: one when the armoured
// payload fits an 82-character sentence (sequence id empty), else as many fragments as needed (at
// most 9, std::invalid_argument beyond), each but the last with 0 fill bits, all with
// `sequence_id` (0-9). `formatter` is "VDM" or "VDO"; `channel` "A", "B" or "".
std::vector<std::string> ais_sentences(std::string_view talker, std::string_view formatter,
                                       const std::vector<bool>& bits, std::string_view channel,
                                       int sequence_id);

}  // namespace voyage::synth
