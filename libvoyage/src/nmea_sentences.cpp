// Typed NMEA 0183 sentence-content decoders (IEC 61162-1 field layouts, tolerant of the older
// shorter variants found in real logs). See nmea_sentences.hpp for the keys per sentence.
//
// Every decoder parses and range-checks its fields while staging the output in a fixed buffer;
// only when the whole sentence is valid is the buffer replayed into the sink, so a reject emits
// nothing and no allocation happens on the success path.
#include "voyage/nmea_sentences.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace voyage {

namespace {

using Fields = std::span<const std::string_view>;

// Propagates a reject from a parsing step.
#define GV_TRY(expr)                                                      \
  do {                                                                    \
    if (const Reject gv_r_ = (expr); gv_r_ != Reject::none) return gv_r_; \
  } while (false)

// ---------------------------------------------------------------------------------------------
// Staged output

enum class Kind : std::uint8_t { integer, real, text, boolean, null, list };

// Plain members only, so the staging array needs no initialisation per call.
struct Str {
  const char* p;
  std::size_t n;
};
struct List {
  const std::string_view* p;
  std::size_t n;
};
union Value {
  double d;
  std::int64_t i;
  bool b;
  Str s;
  List l;
};
struct Item {
  Str key;
  Kind kind;
  int decimals;
  Value v;
};

class Staged {
public:
  // XDR is the largest: 64 quadruples * 4 + the count.
  static constexpr std::size_t kCap = 264;

  void integer(std::string_view k, std::int64_t x) { push(k, Kind::integer).v.i = x; }
  void real(std::string_view k, double x, int decimals) {
    Item& it = push(k, Kind::real);
    it.v.d = x == 0.0 ? 0.0 : x;  // never print "-0.0"
    it.decimals = decimals;
  }
  void text(std::string_view k, std::string_view x) {
    push(k, Kind::text).v.s = {x.data(), x.size()};
  }
  void boolean(std::string_view k, bool x) { push(k, Kind::boolean).v.b = x; }
  void null(std::string_view k) { push(k, Kind::null); }
  void list(std::string_view k, std::span<const std::string_view> x) {
    push(k, Kind::list).v.l = {x.data(), x.size()};
  }

  // Room for a built text (times, dates) that must live until the sink has seen it.
  char* alloc(std::size_t n) {
    if (used_ + n > arena_.size()) return nullptr;
    char* p = arena_.data() + used_;
    used_ += n;
    return p;
  }

  void flush(FieldSink& sink) const {
    for (std::size_t j = 0; j < n_; ++j) {
      const Item& it = items_[j];
      const std::string_view k(it.key.p, it.key.n);
      switch (it.kind) {
        case Kind::integer:
          sink.integer(k, it.v.i);
          break;
        case Kind::real:
          sink.real(k, it.v.d, it.decimals);
          break;
        case Kind::text:
          sink.text(k, {it.v.s.p, it.v.s.n});
          break;
        case Kind::boolean:
          sink.boolean(k, it.v.b);
          break;
        case Kind::null:
          sink.null(k);
          break;
        case Kind::list:
          sink.text_list(k, {it.v.l.p, it.v.l.n});
          break;
      }
    }
  }

private:
  Item& push(std::string_view k, Kind kind) {
    // Decoders never stage more than kCap items (XDR is capped); the guard only keeps a future
    // mistake from writing out of bounds.
    Item& it = items_[n_ < kCap ? n_++ : kCap - 1];
    it.key = {k.data(), k.size()};
    it.kind = kind;
    it.decimals = 0;
    return it;
  }

  Item items_[kCap];  // deliberately uninitialised
  std::size_t n_ = 0;
  std::array<char, 160> arena_;
  std::size_t used_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Field parsing

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Strict decimal number: [+-]digits[.digits] (either side of the point may be empty, not both).
// from_chars alone would accept "inf", "nan" and stop early on "1.2.3" without saying so.
bool parse_real(std::string_view s, double& v, int& decimals) {
  std::size_t i = 0;
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);  // from_chars takes no '+'; "+-1" must still fail below
  } else if (!s.empty() && s.front() == '-') {
    ++i;
  }
  std::size_t digits = 0;
  while (i < s.size() && is_digit(s[i])) ++i, ++digits;
  decimals = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i, ++digits, ++decimals;
  }
  if (digits == 0 || i != s.size()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::fixed);
  return ec == std::errc() && p == s.data() + s.size();
}

bool parse_int(std::string_view s, std::int64_t& v) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (s.empty() || !is_digit(s.front())) return false;
  }
  if (s.empty() || (s.front() == '-' && (s.size() == 1 || !is_digit(s[1])))) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

// Unsigned fixed-width digits (times, dates).
bool digits_at(std::string_view s, std::size_t pos, std::size_t n, int& v) {
  if (pos + n > s.size()) return false;
  v = 0;
  for (std::size_t j = pos; j < pos + n; ++j) {
    if (!is_digit(s[j])) return false;
    v = v * 10 + (s[j] - '0');
  }
  return true;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo, hi;
};
constexpr Range kAny{-kInf, kInf};
constexpr Range kNonNeg{0.0, kInf};
// 360.0 is accepted: devices round 359.96 up.
constexpr Range kDirection{0.0, 360.0};
constexpr Range kRudder{-180.0, 180.0};
constexpr Range kMagnitude180{0.0, 180.0};
constexpr Range kPercent{-100.0, 100.0};

// What a sentence said about one field.
enum class Has : std::uint8_t { absent, empty, value };

struct Num {
  Has has = Has::absent;
  double v = 0.0;
  int decimals = 0;
};
struct Int {
  Has has = Has::absent;
  std::int64_t v = 0;
};
// A status letter: A -> true, V -> false.
struct Tri {
  Has has = Has::absent;
  bool v = false;
};
// A code letter and the word it stands for.
struct Word {
  Has has = Has::absent;
  char letter = 0;
  std::string_view word;
};
struct Time {
  Has has = Has::absent;
  int h = 0, m = 0, s = 0;
  std::string_view frac;  // digits after the point, as sent
};
struct Date {
  Has has = Has::absent;
  int y = 0, m = 0, d = 0;
};

struct Code {
  char letter;
  std::string_view word;
};

constexpr Code kStatus[] = {{'A', "A"}, {'V', "V"}};
constexpr Code kFaaMode[] = {{'A', "autonomous"}, {'D', "differential"}, {'E', "estimated"},
                             {'F', "float_rtk"},  {'M', "manual"},       {'N', "not_valid"},
                             {'P', "precise"},    {'R', "rtk"},          {'S', "simulator"}};
constexpr Code kNavStatus[] = {
    {'S', "safe"}, {'C', "caution"}, {'U', "unsafe"}, {'V', "not_valid"}};
constexpr Code kNorthSouth[] = {{'N', "N"}, {'S', "S"}};
constexpr Code kEastWest[] = {{'E', "E"}, {'W', "W"}};
constexpr Code kRpmSource[] = {{'S', "shaft"}, {'E', "engine"}};
constexpr Code kWindRef[] = {{'R', "relative"}, {'T', "true"}};
constexpr Code kWindUnit[] = {{'N', "wind_speed_kn"},
                              {'M', "wind_speed_mps"},
                              {'K', "wind_speed_kmh"},
                              {'S', "wind_speed_mph"}};
constexpr Code kRudderDir[] = {{'L', "port"}, {'R', "starboard"}};
constexpr Code kSteeringMode[] = {{'M', "manual"},
                                  {'S', "standalone"},
                                  {'H', "heading_control"},
                                  {'T', "track_control"},
                                  {'R', "rudder_control"}};
constexpr Code kTurnMode[] = {{'R', "radius"}, {'T', "rate"}, {'N', "none"}};
constexpr Code kTrueMagnetic[] = {{'T', "true"}, {'M', "magnetic"}};
constexpr Code kTrueRelative[] = {{'T', "true"}, {'R', "relative"}};
constexpr Code kTtmUnit[] = {{'N', "N"}, {'K', "K"}, {'S', "S"}};
constexpr Code kTargetStatus[] = {{'L', "lost"}, {'Q', "acquiring"}, {'T', "tracking"}};
constexpr Code kReference[] = {{'R', "R"}};
constexpr Code kAcquisition[] = {{'A', "automatic"}, {'M', "manual"}, {'R', "reported"}};
constexpr Code kRouteMode[] = {{'c', "complete"}, {'w', "working"}};

void append_number(std::string& out, double v) {
  std::array<char, 32> buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

void append_number(std::string& out, std::int64_t v) {
  std::array<char, 24> buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : kDays[m - 1];
}

void put2(char* p, int v) {
  p[0] = static_cast<char>('0' + v / 10);
  p[1] = static_cast<char>('0' + v % 10);
}

// "hh:mm:ss[.ff]": the fraction as sent, dropped when it is all zeros ("123519.00" is whole).
std::size_t format_time(char* p, const Time& t) {
  put2(p, t.h);
  p[2] = ':';
  put2(p + 3, t.m);
  p[5] = ':';
  put2(p + 6, t.s);
  std::size_t n = 8;
  if (t.frac.find_first_not_of('0') != std::string_view::npos) {
    p[n++] = '.';
    for (const char c : t.frac) p[n++] = c;
  }
  return n;
}

std::size_t format_date(char* p, const Date& d) {
  put2(p, d.y / 100);
  put2(p + 2, d.y % 100);
  p[4] = '-';
  put2(p + 5, d.m);
  p[7] = '-';
  put2(p + 8, d.d);
  return 10;
}

constexpr std::size_t kMaxFracDigits = 9;  // nanoseconds; keeps built texts bounded

// ---------------------------------------------------------------------------------------------
// The decoding context: field access, parse-and-check steps, staging.

class Dec {
public:
  Dec(Fields f, Staged& out, std::string* detail, const NmeaDecodeOptions& o)
      : fields_(f), out_(out), detail_(detail), opt_(o) {}

  Fields fields() const { return fields_; }
  std::size_t size() const { return fields_.size(); }
  bool has(std::size_t i) const { return i < fields_.size(); }
  std::string_view f(std::size_t i) const { return has(i) ? fields_[i] : std::string_view{}; }
  const NmeaDecodeOptions& options() const { return opt_; }
  Staged& out() { return out_; }

  // A value qualified by this status is usable unless the status is 'V'.
  bool usable(const Tri& t) const { return opt_.keep_invalid_values || t.has != Has::value || t.v; }
  // Stricter: usable only when the status is present and 'A' (RSA).
  bool usable_if_a(const Tri& t) const {
    return opt_.keep_invalid_values || (t.has == Has::value && t.v);
  }

  // The value is quoted up to 40 bytes (then "..."), so that a detail stays short whatever the
  // input holds (the rejects file must stay in proportion to the input).
  Reject bad(std::size_t i, std::string_view key, std::string_view why) {
    if (detail_) {
      constexpr std::size_t kQuote = 40;
      const std::string_view v = f(i);
      detail_->assign("field ");
      append_number(*detail_, static_cast<std::int64_t>(i + 1));
      detail_->append(" ").append(key).append(": '").append(v.substr(0, kQuote));
      detail_->append(v.size() > kQuote ? "...' " : "' ").append(why);
    }
    return Reject::bad_field;
  }

  Reject bad_range(std::size_t i, std::string_view key, double lo, double hi) {
    if (detail_) {
      bad(i, key, "");
      if (hi == kInf) {
        detail_->append("not >= ");
        append_number(*detail_, lo);
      } else {
        detail_->append("not in [");
        append_number(*detail_, lo);
        detail_->append(", ");
        append_number(*detail_, hi);
        detail_->append("]");
      }
    }
    return Reject::bad_field;
  }

  Reject too_few(std::string_view formatter, std::size_t need) {
    if (detail_) {
      detail_->assign(formatter).append(" needs at least ");
      append_number(*detail_, static_cast<std::int64_t>(need));
      detail_->append(" fields, got ");
      append_number(*detail_, static_cast<std::int64_t>(size()));
    }
    return Reject::too_few_fields;
  }

  Reject number(std::size_t i, std::string_view key, Range r, Num& n) {
    n = Num{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    if (s.empty()) {
      n.has = Has::empty;
      return Reject::none;
    }
    if (!parse_real(s, n.v, n.decimals)) return bad(i, key, "not a number");
    if (!(n.v >= r.lo && n.v <= r.hi)) return bad_range(i, key, r.lo, r.hi);
    n.has = Has::value;
    return Reject::none;
  }

  Reject integer(std::size_t i, std::string_view key, std::int64_t lo, std::int64_t hi, Int& n) {
    n = Int{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    if (s.empty()) {
      n.has = Has::empty;
      return Reject::none;
    }
    if (!parse_int(s, n.v)) return bad(i, key, "not an integer");
    if (n.v < lo || n.v > hi)
      return bad_range(i, key, static_cast<double>(lo), static_cast<double>(hi));
    n.has = Has::value;
    return Reject::none;
  }

  Reject code(std::size_t i, std::string_view key, std::span<const Code> table, Word& w) {
    w = Word{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    if (s.empty()) {
      w.has = Has::empty;
      return Reject::none;
    }
    if (s.size() == 1) {
      for (const Code& c : table) {
        if (c.letter == s[0]) {
          w = {Has::value, c.letter, c.word};
          return Reject::none;
        }
      }
    }
    if (detail_) {
      bad(i, key, "not one of ");
      for (const Code& c : table) {
        if (&c != table.data()) detail_->append(", ");
        detail_->push_back(c.letter);
      }
    }
    return Reject::bad_field;
  }

  Reject status(std::size_t i, std::string_view key, Tri& t) {
    Word w;
    GV_TRY(code(i, key, kStatus, w));
    t = {w.has, w.letter == 'A'};
    return Reject::none;
  }

  // A label letter that carries no information (the 'T' after a true heading): checked only in
  // strict mode, and may always be empty.
  Reject label(std::size_t i, char expected) {
    if (!opt_.strict || !has(i) || fields_[i].empty()) return Reject::none;
    if (fields_[i].size() == 1 && fields_[i][0] == expected) return Reject::none;
    if (detail_) {
      bad(i, "unit", "expected '");
      detail_->push_back(expected);
      detail_->push_back('\'');
    }
    return Reject::bad_field;
  }

  // A magnitude at i with its direction letter at i + 1: E (or `positive`) positive. A value
  // without a direction has no sign, so it is rejected unless it is 0.
  Reject signed_by_letter(std::size_t i, std::string_view key, Range r, std::span<const Code> dirs,
                          char positive, Num& n) {
    GV_TRY(number(i, key, r, n));
    Word w;
    GV_TRY(code(i + 1, key, dirs, w));
    if (n.has != Has::value) return Reject::none;
    if (w.has != Has::value) {
      if (n.v == 0.0) return Reject::none;
      return bad(i + 1, key, "direction letter missing");
    }
    if (w.letter != positive) n.v = -n.v;
    return Reject::none;
  }

  // ddmm.mmmm (latitude) or dddmm.mmmm (longitude) at i, hemisphere at i + 1.
  Reject position(std::size_t i, bool lat, Num& n) {
    const std::string_view key = lat ? "lat_deg" : "lon_deg";
    n = Num{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    Word hemi;
    GV_TRY(code(i + 1, key,
                lat ? std::span<const Code>(kNorthSouth) : std::span<const Code>(kEastWest), hemi));
    if (s.empty()) {
      n.has = Has::empty;
      return Reject::none;
    }
    const std::size_t point = std::min(s.find('.'), s.size());
    const std::size_t max_int_digits = lat ? 4 : 5;
    if (point > max_int_digits || (!s.empty() && !is_digit(s[0]) && s[0] != '.'))
      return bad(i, key, lat ? "not ddmm.mmmm" : "not dddmm.mmmm");
    const std::size_t deg_digits = point >= 2 ? point - 2 : 0;
    int deg = 0;
    if (!digits_at(s, 0, deg_digits, deg)) return bad(i, key, "not a number");
    double minutes = 0.0;
    int decimals = 0;
    const std::string_view min_text = s.substr(deg_digits);
    if (min_text.empty() || min_text[0] == '-' || min_text[0] == '+' ||
        !parse_real(min_text, minutes, decimals))
      return bad(i, key, "not a number");
    if (minutes >= 60.0) return bad(i, key, "minutes not below 60");
    const double limit = lat ? 90.0 : 180.0;
    double v = deg + minutes / 60.0;
    if (v > limit) return bad_range(i, key, -limit, limit);
    if (hemi.has != Has::value)
      return bad(i + 1, key, lat ? "hemisphere must be N or S" : "hemisphere must be E or W");
    if (hemi.letter == 'S' || hemi.letter == 'W') v = -v;
    n = {Has::value, v, std::clamp(decimals + 2, 7, 12)};
    return Reject::none;
  }

  // hhmmss[.s...]; second 60 is a leap second.
  Reject time(std::size_t i, std::string_view key, Time& t) {
    t = Time{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    if (s.empty()) {
      t.has = Has::empty;
      return Reject::none;
    }
    const bool shape = digits_at(s, 0, 2, t.h) && digits_at(s, 2, 2, t.m) &&
                       digits_at(s, 4, 2, t.s) && (s.size() == 6 || s[6] == '.');
    if (!shape) return bad(i, key, "not hhmmss.ss");
    if (s.size() > 6) t.frac = s.substr(7);
    if (t.frac.size() > kMaxFracDigits ||
        t.frac.find_first_not_of("0123456789") != std::string_view::npos)
      return bad(i, key, "not hhmmss.ss");
    if (t.h > 23 || t.m > 59 || t.s > 60)
      return bad(i, key, "not a time of day (hour <= 23, minute <= 59, second <= 60)");
    t.has = Has::value;
    return Reject::none;
  }

  Reject check_date(std::size_t i, std::string_view key, Date& d) {
    if (d.m < 1 || d.m > 12) return bad(i, key, "month not in [1, 12]");
    if (d.d < 1 || d.d > days_in_month(d.y, d.m)) {
      bad_range(i, key, 1, days_in_month(d.y, d.m));
      if (detail_) detail_->append(" (days of that month)");
      return Reject::bad_field;
    }
    d.has = Has::value;
    return Reject::none;
  }

  // RMC ddmmyy (two-digit year around the pivot), or ddmmyyyy as a few devices send.
  Reject date_ddmmyy(std::size_t i, std::string_view key, Date& d) {
    d = Date{};
    if (!has(i)) return Reject::none;
    const std::string_view s = fields_[i];
    if (s.empty()) {
      d.has = Has::empty;
      return Reject::none;
    }
    const bool shape = (s.size() == 6 || s.size() == 8) && digits_at(s, 0, 2, d.d) &&
                       digits_at(s, 2, 2, d.m) && digits_at(s, 4, s.size() - 4, d.y);
    if (!shape) return bad(i, key, "not ddmmyy");
    if (s.size() == 6) d.y += d.y >= opt_.century_pivot ? 1900 : 2000;
    return check_date(i, key, d);
  }

  // ---- staging

  void put(std::string_view key, const Num& n, bool valid = true) {
    if (n.has == Has::absent) return;
    if (n.has == Has::empty || !valid) return out_.null(key);
    out_.real(key, n.v, n.decimals);
  }
  void put(std::string_view key, const Int& n) {
    if (n.has == Has::absent) return;
    if (n.has == Has::empty) return out_.null(key);
    out_.integer(key, n.v);
  }
  void put(std::string_view key, const Tri& t) {
    if (t.has == Has::absent) return;
    if (t.has == Has::empty) return out_.null(key);
    out_.boolean(key, t.v);
  }
  void put(std::string_view key, const Word& w) {
    if (w.has == Has::absent) return;
    if (w.has == Has::empty) return out_.null(key);
    out_.text(key, w.word);
  }
  // A free text field (names, identifiers) as sent.
  void put_text(std::string_view key, std::size_t i) {
    if (!has(i)) return;
    if (fields_[i].empty()) return out_.null(key);
    out_.text(key, fields_[i]);
  }
  void put(std::string_view key, const Time& t) {
    if (t.has == Has::absent) return;
    char* p = t.has == Has::value ? out_.alloc(8 + 1 + kMaxFracDigits) : nullptr;
    if (!p) return out_.null(key);
    out_.text(key, {p, format_time(p, t)});
  }
  void put(std::string_view key, const Date& d) {
    if (d.has == Has::absent) return;
    char* p = d.has == Has::value ? out_.alloc(10) : nullptr;
    if (!p) return out_.null(key);
    out_.text(key, {p, format_date(p, d)});
  }
  // ISO 8601 "YYYY-MM-DDThh:mm:ss[.ff]Z", only when both parts exist.
  void put_utc(const Date& d, const Time& t) {
    if (d.has == Has::absent || t.has == Has::absent) return;
    char* p = d.has == Has::value && t.has == Has::value
                  ? out_.alloc(10 + 1 + 8 + 1 + kMaxFracDigits + 1)
                  : nullptr;
    if (!p) return out_.null("utc");
    std::size_t n = format_date(p, d);
    p[n++] = 'T';
    n += format_time(p + n, t);
    p[n++] = 'Z';
    out_.text("utc", {p, n});
  }

private:
  Fields fields_;
  Staged& out_;
  std::string* detail_;
  const NmeaDecodeOptions& opt_;
};

// A validity boolean from a mode letter: N (not valid) -> false.
Tri valid_from_mode(const Word& mode) { return {mode.has, mode.letter != 'N'}; }

// ---------------------------------------------------------------------------------------------
// Sentences. Each parses every field first (staging as it goes) and returns the first reject.

Reject gga(Dec& d) {
  Time t;
  Num lat, lon, hdop, alt, sep, age;
  Int quality, sats;
  GV_TRY(d.time(0, "time_utc", t));
  GV_TRY(d.position(1, true, lat));
  GV_TRY(d.position(3, false, lon));
  GV_TRY(d.integer(5, "fix_quality", 0, 9, quality));
  GV_TRY(d.integer(6, "satellites", 0, 99, sats));
  GV_TRY(d.number(7, "hdop", kNonNeg, hdop));
  GV_TRY(d.number(8, "altitude_m", kAny, alt));
  GV_TRY(d.label(9, 'M'));
  GV_TRY(d.number(10, "geoid_separation_m", kAny, sep));
  GV_TRY(d.label(11, 'M'));
  GV_TRY(d.number(12, "dgps_age_s", kNonNeg, age));
  d.put("time_utc", t);
  d.put("lat_deg", lat);
  d.put("lon_deg", lon);
  d.put("fix_quality", quality);
  d.put("valid", Tri{quality.has, quality.v > 0});
  d.put("satellites", sats);
  d.put("hdop", hdop);
  d.put("altitude_m", alt);
  d.put("geoid_separation_m", sep);
  d.put("dgps_age_s", age);
  d.put_text("dgps_station", 13);
  return Reject::none;
}

Reject gll(Dec& d) {
  Num lat, lon;
  Time t;
  Tri status;
  Word mode;
  GV_TRY(d.position(0, true, lat));
  GV_TRY(d.position(2, false, lon));
  GV_TRY(d.time(4, "time_utc", t));
  GV_TRY(d.status(5, "valid", status));
  GV_TRY(d.code(6, "mode", kFaaMode, mode));
  const bool ok = d.usable(status);
  d.put("lat_deg", lat, ok);
  d.put("lon_deg", lon, ok);
  d.put("time_utc", t);
  d.put("valid", status);
  d.put("mode", mode);
  return Reject::none;
}

Reject rmc(Dec& d) {
  Time t;
  Tri status;
  Num lat, lon, sog, cog, var;
  Date date;
  Word mode, nav;
  GV_TRY(d.time(0, "time_utc", t));
  GV_TRY(d.status(1, "valid", status));
  GV_TRY(d.position(2, true, lat));
  GV_TRY(d.position(4, false, lon));
  GV_TRY(d.number(6, "sog_kn", kNonNeg, sog));
  GV_TRY(d.number(7, "cog_true_deg", kDirection, cog));
  GV_TRY(d.date_ddmmyy(8, "date", date));
  // Some receivers (Saab R4) send an 11-field 2.3 RMC that lacks the variation direction, so
  // the mode letter sits where E/W belongs: "...,010611,,A". Accept that when it is unambiguous.
  const std::string_view f10 = d.f(10);
  const bool no_var_dir =
      d.size() == 11 && d.f(9).empty() && f10.size() == 1 && f10[0] != 'E' && f10[0] != 'W';
  if (no_var_dir) {
    GV_TRY(d.number(9, "variation_deg", kMagnitude180, var));
    GV_TRY(d.code(10, "mode", kFaaMode, mode));
  } else {
    GV_TRY(d.signed_by_letter(9, "variation_deg", kMagnitude180, kEastWest, 'E', var));
    GV_TRY(d.code(11, "mode", kFaaMode, mode));
    GV_TRY(d.code(12, "nav_status", kNavStatus, nav));
  }
  // Status V is the receiver's warning: the navigation data are not to be used; the clock is.
  const bool ok = d.usable(status);
  d.put("time_utc", t);
  d.put("valid", status);
  d.put("lat_deg", lat, ok);
  d.put("lon_deg", lon, ok);
  d.put("sog_kn", sog, ok);
  d.put("cog_true_deg", cog, ok);
  d.put("date", date);
  d.put_utc(date, t);
  d.put("variation_deg", var, ok);
  d.put("mode", mode);
  d.put("nav_status", nav);
  return Reject::none;
}

Reject vtg(Dec& d) {
  Num cog_t, cog_m, sog_kn, sog_kmh;
  Word mode;
  // The lettered form, possibly cut short; the pre-2.0 form has a number where 'T' would be.
  if (d.size() >= 8 || d.f(1) == "T") {
    GV_TRY(d.number(0, "cog_true_deg", kDirection, cog_t));
    GV_TRY(d.label(1, 'T'));
    GV_TRY(d.number(2, "cog_magnetic_deg", kDirection, cog_m));
    GV_TRY(d.label(3, 'M'));
    GV_TRY(d.number(4, "sog_kn", kNonNeg, sog_kn));
    GV_TRY(d.label(5, 'N'));
    GV_TRY(d.number(6, "sog_kmh", kNonNeg, sog_kmh));
    GV_TRY(d.label(7, 'K'));
    GV_TRY(d.code(8, "mode", kFaaMode, mode));
  } else {
    // Pre-2.0 form: true course, magnetic course, knots, km/h without unit letters.
    GV_TRY(d.number(0, "cog_true_deg", kDirection, cog_t));
    GV_TRY(d.number(1, "cog_magnetic_deg", kDirection, cog_m));
    GV_TRY(d.number(2, "sog_kn", kNonNeg, sog_kn));
    GV_TRY(d.number(3, "sog_kmh", kNonNeg, sog_kmh));
  }
  d.put("cog_true_deg", cog_t);
  d.put("cog_magnetic_deg", cog_m);
  d.put("sog_kn", sog_kn);
  d.put("sog_kmh", sog_kmh);
  d.put("mode", mode);
  d.put("valid", valid_from_mode(mode));
  return Reject::none;
}

Reject zda(Dec& d) {
  Time t;
  Int day, month, year, zh, zm;
  GV_TRY(d.time(0, "time_utc", t));
  GV_TRY(d.integer(1, "day", 1, 31, day));
  GV_TRY(d.integer(2, "month", 1, 12, month));
  GV_TRY(d.integer(3, "year", 1000, 9999, year));
  GV_TRY(d.integer(4, "zone_hours", -14, 14, zh));
  GV_TRY(d.integer(5, "zone_minutes", -59, 59, zm));
  Date date;
  const int given = (day.has == Has::value) + (month.has == Has::value) + (year.has == Has::value);
  if (given == 3) {
    date = {Has::empty, static_cast<int>(year.v), static_cast<int>(month.v),
            static_cast<int>(day.v)};
    GV_TRY(d.check_date(1, "date", date));
  } else if (given == 0) {
    date.has = Has::empty;
  } else {
    const std::size_t missing = day.has != Has::value ? 1 : month.has != Has::value ? 2 : 3;
    return d.bad(missing, "date", "day, month and year must all be given");
  }
  d.put("time_utc", t);
  d.put("date", date);
  d.put_utc(date, t);
  d.put("zone_hours", zh);
  d.put("zone_minutes", zm);
  // The hours carry the sign for both ("-00,30" is UTC - 0:30), so take it from the text.
  if (zh.has == Has::value) {
    const bool negative = d.f(4).front() == '-' || zm.v < 0;
    const std::int64_t total = (zh.v < 0 ? -zh.v : zh.v) * 60 + (zm.v < 0 ? -zm.v : zm.v);
    d.out().integer("zone_offset_min", negative ? -total : total);
  } else if (zh.has == Has::empty) {
    d.out().null("zone_offset_min");
  }
  return Reject::none;
}

Reject hdt(Dec& d) {
  Num h;
  GV_TRY(d.number(0, "heading_true_deg", kDirection, h));
  GV_TRY(d.label(1, 'T'));
  d.put("heading_true_deg", h);
  return Reject::none;
}

Reject hdm(Dec& d) {
  Num h;
  GV_TRY(d.number(0, "heading_magnetic_deg", kDirection, h));
  GV_TRY(d.label(1, 'M'));
  d.put("heading_magnetic_deg", h);
  return Reject::none;
}

double round_to(double v, int decimals) {
  static constexpr double kPow10[] = {1,   1e1, 1e2, 1e3,  1e4,  1e5, 1e6,
                                      1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
  const double p = kPow10[std::clamp(decimals, 0, 12)];
  return std::round(v * p) / p;
}

Reject hdg(Dec& d) {
  Num mag, dev, var;
  GV_TRY(d.number(0, "heading_magnetic_deg", kDirection, mag));
  GV_TRY(d.signed_by_letter(1, "deviation_deg", kMagnitude180, kEastWest, 'E', dev));
  GV_TRY(d.signed_by_letter(3, "variation_deg", kMagnitude180, kEastWest, 'E', var));
  d.put("heading_magnetic_deg", mag);
  d.put("deviation_deg", dev);
  d.put("variation_deg", var);
  if (mag.has == Has::absent || var.has == Has::absent) return Reject::none;
  if (mag.has != Has::value || var.has != Has::value) {
    d.out().null("heading_true_deg");
    return Reject::none;
  }
  // An empty deviation is taken as none: the compass is then assumed corrected.
  const bool with_dev = dev.has == Has::value;
  const int decimals = std::max({mag.decimals, var.decimals, with_dev ? dev.decimals : 0});
  double t = std::fmod(mag.v + (with_dev ? dev.v : 0.0) + var.v, 360.0);
  if (t < 0) t += 360.0;
  t = round_to(t, decimals);
  if (t >= 360.0) t -= 360.0;
  d.out().real("heading_true_deg", t, decimals);
  return Reject::none;
}

Reject rot(Dec& d) {
  Num rate;
  Tri status;
  GV_TRY(d.number(0, "rate_of_turn_deg_per_min", kAny, rate));
  GV_TRY(d.status(1, "valid", status));
  d.put("rate_of_turn_deg_per_min", rate, d.usable(status));
  d.put("valid", status);
  return Reject::none;
}

Reject rsa(Dec& d) {
  Num stbd, port;
  Tri s1, s2;
  GV_TRY(d.number(0, "rudder_starboard_deg", kRudder, stbd));
  GV_TRY(d.status(1, "rudder_starboard_valid", s1));
  GV_TRY(d.number(2, "rudder_port_deg", kRudder, port));
  GV_TRY(d.status(3, "rudder_port_valid", s2));
  d.put("rudder_starboard_deg", stbd, d.usable_if_a(s1));
  d.put("rudder_starboard_valid", s1);
  d.put("rudder_port_deg", port, d.usable_if_a(s2));
  d.put("rudder_port_valid", s2);
  return Reject::none;
}

Reject rpm(Dec& d) {
  Word source;
  Int number;
  Num speed, pitch;
  Tri status;
  GV_TRY(d.code(0, "source", kRpmSource, source));
  GV_TRY(d.integer(1, "number", 0, 99, number));
  GV_TRY(d.number(2, "speed_rpm", kAny, speed));
  GV_TRY(d.number(3, "pitch_pct", kPercent, pitch));
  GV_TRY(d.status(4, "valid", status));
  const bool ok = d.usable(status);
  d.put("source", source);
  d.put("number", number);
  d.put("speed_rpm", speed, ok);
  d.put("pitch_pct", pitch, ok);
  d.put("valid", status);
  return Reject::none;
}

Reject vbw(Dec& d) {
  // Four groups, each qualified by its own status: water, ground, stern water, stern ground.
  Num stw_l, stw_t, sog_l, sog_t, stern_w, stern_g;
  Tri s_w, s_g, s_sw, s_sg;
  GV_TRY(d.number(0, "stw_long_kn", kAny, stw_l));
  GV_TRY(d.number(1, "stw_trans_kn", kAny, stw_t));
  GV_TRY(d.status(2, "stw_valid", s_w));
  GV_TRY(d.number(3, "sog_long_kn", kAny, sog_l));
  GV_TRY(d.number(4, "sog_trans_kn", kAny, sog_t));
  GV_TRY(d.status(5, "sog_valid", s_g));
  GV_TRY(d.number(6, "stern_trans_water_kn", kAny, stern_w));
  GV_TRY(d.status(7, "stern_water_valid", s_sw));
  GV_TRY(d.number(8, "stern_trans_ground_kn", kAny, stern_g));
  GV_TRY(d.status(9, "stern_ground_valid", s_sg));
  d.put("stw_long_kn", stw_l, d.usable(s_w));
  d.put("stw_trans_kn", stw_t, d.usable(s_w));
  d.put("stw_valid", s_w);
  d.put("sog_long_kn", sog_l, d.usable(s_g));
  d.put("sog_trans_kn", sog_t, d.usable(s_g));
  d.put("sog_valid", s_g);
  d.put("stern_trans_water_kn", stern_w, d.usable(s_sw));
  d.put("stern_water_valid", s_sw);
  d.put("stern_trans_ground_kn", stern_g, d.usable(s_sg));
  d.put("stern_ground_valid", s_sg);
  return Reject::none;
}

Reject mwv(Dec& d) {
  Num angle, speed;
  Word ref, unit;
  Tri status;
  GV_TRY(d.number(0, "wind_angle_deg", kDirection, angle));
  GV_TRY(d.code(1, "reference", kWindRef, ref));
  GV_TRY(d.number(2, "wind_speed", kNonNeg, speed));
  GV_TRY(d.code(3, "wind_speed_unit", kWindUnit, unit));
  GV_TRY(d.status(4, "valid", status));
  if (d.options().strict && speed.has == Has::value && unit.has != Has::value)
    return d.bad(3, "wind_speed_unit", "unit letter missing");
  const bool ok = d.usable(status);
  d.put("wind_angle_deg", angle, ok);
  d.put("reference", ref);
  d.put(unit.has == Has::value ? unit.word : std::string_view("wind_speed_kn"), speed, ok);
  d.put("valid", status);
  return Reject::none;
}

Reject dpt(Dec& d) {
  Num depth, offset, range;
  GV_TRY(d.number(0, "depth_below_transducer_m", kNonNeg, depth));
  GV_TRY(d.number(1, "offset_m", kAny, offset));
  GV_TRY(d.number(2, "max_range_m", kNonNeg, range));
  d.put("depth_below_transducer_m", depth);
  d.put("offset_m", offset);
  d.put("max_range_m", range);
  return Reject::none;
}

// HTC and the first 13 fields of HTD.
Reject htc(Dec& d) {
  Tri override_in_use;
  Num rudder, rudder_limit, off_heading, radius, rate, heading, off_track, track;
  Word dir, steering, turn, href;
  GV_TRY(d.status(0, "override", override_in_use));
  GV_TRY(d.number(1, "commanded_rudder_deg", kRudder, rudder));
  GV_TRY(d.code(2, "commanded_rudder_direction", kRudderDir, dir));
  GV_TRY(d.code(3, "steering_mode", kSteeringMode, steering));
  GV_TRY(d.code(4, "turn_mode", kTurnMode, turn));
  GV_TRY(d.number(5, "rudder_limit_deg", kMagnitude180, rudder_limit));
  GV_TRY(d.number(6, "off_heading_limit_deg", kMagnitude180, off_heading));
  GV_TRY(d.number(7, "radius_nm", kNonNeg, radius));
  GV_TRY(d.number(8, "rate_of_turn_deg_per_min", kAny, rate));
  GV_TRY(d.number(9, "heading_to_steer_deg", kDirection, heading));
  GV_TRY(d.number(10, "off_track_limit_nm", kNonNeg, off_track));
  GV_TRY(d.number(11, "commanded_track_deg", kDirection, track));
  GV_TRY(d.code(12, "heading_reference", kTrueMagnetic, href));
  // Rudder to port is negative, as in RSA; the letter gives the side, the number the magnitude
  // (a signed number with a letter, "-5,L", is still 5 degrees to port).
  if (rudder.has == Has::value && dir.letter == 'L') rudder.v = -std::abs(rudder.v);
  if (rudder.has == Has::value && dir.letter == 'R') rudder.v = std::abs(rudder.v);
  d.put("override", override_in_use);
  d.put("commanded_rudder_deg", rudder);
  d.put("commanded_rudder_direction", dir);
  d.put("steering_mode", steering);
  d.put("turn_mode", turn);
  d.put("rudder_limit_deg", rudder_limit);
  d.put("off_heading_limit_deg", off_heading);
  d.put("radius_nm", radius);
  d.put("rate_of_turn_deg_per_min", rate);
  d.put("heading_to_steer_deg", heading);
  d.put("off_track_limit_nm", off_track);
  d.put("commanded_track_deg", track);
  d.put("heading_reference", href);
  return Reject::none;
}

Reject htd(Dec& d) {
  Tri rudder_ok, heading_ok, track_ok;
  Num vessel_heading;
  // The HTD tail is checked before htc() stages anything, so a bad tail still emits nothing.
  GV_TRY(d.status(13, "rudder_limit_ok", rudder_ok));
  GV_TRY(d.status(14, "off_heading_limit_ok", heading_ok));
  GV_TRY(d.status(15, "off_track_limit_ok", track_ok));
  GV_TRY(d.number(16, "vessel_heading_deg", kDirection, vessel_heading));
  GV_TRY(htc(d));
  d.put("rudder_limit_ok", rudder_ok);
  d.put("off_heading_limit_ok", heading_ok);
  d.put("off_track_limit_ok", track_ok);
  d.put("vessel_heading_deg", vessel_heading);
  return Reject::none;
}

// Key for a TTM distance or speed by its unit letter (N, K, S; empty -> N).
std::string_view ttm_key(const Word& unit, std::string_view n, std::string_view k,
                         std::string_view s) {
  return unit.letter == 'K' ? k : unit.letter == 'S' ? s : n;
}

Reject ttm(Dec& d) {
  Int target;
  Num dist, bearing, speed, course, cpa, tcpa;
  Word bref, cref, unit, status, reference, acq;
  Time t;
  GV_TRY(d.integer(0, "target_number", 0, 999, target));
  GV_TRY(d.number(1, "distance", kNonNeg, dist));
  GV_TRY(d.number(2, "bearing_deg", kDirection, bearing));
  GV_TRY(d.code(3, "bearing_reference", kTrueRelative, bref));
  GV_TRY(d.number(4, "speed", kNonNeg, speed));
  GV_TRY(d.number(5, "course_deg", kDirection, course));
  GV_TRY(d.code(6, "course_reference", kTrueRelative, cref));
  GV_TRY(d.number(7, "cpa", kNonNeg, cpa));
  GV_TRY(d.number(8, "tcpa_min", kAny, tcpa));
  GV_TRY(d.code(9, "unit", kTtmUnit, unit));
  GV_TRY(d.code(11, "status", kTargetStatus, status));
  GV_TRY(d.code(12, "reference_target", kReference, reference));
  GV_TRY(d.time(13, "time_utc", t));
  GV_TRY(d.code(14, "acquisition", kAcquisition, acq));
  d.put("target_number", target);
  d.put(ttm_key(unit, "distance_nm", "distance_km", "distance_sm"), dist);
  d.put(bref.letter == 'R' ? "bearing_relative_deg" : "bearing_true_deg", bearing);
  d.put(ttm_key(unit, "speed_kn", "speed_kmh", "speed_mph"), speed);
  d.put(cref.letter == 'R' ? "course_relative_deg" : "course_true_deg", course);
  d.put(ttm_key(unit, "cpa_nm", "cpa_km", "cpa_sm"), cpa);
  d.put("tcpa_min", tcpa);
  d.put_text("name", 10);
  d.put("status", status);
  // Empty means "not the reference target", so it is false rather than null.
  if (reference.has != Has::absent)
    d.out().boolean("reference_target", reference.has == Has::value);
  d.put("time_utc", t);
  d.put("acquisition", acq);
  return Reject::none;
}

Reject wpl(Dec& d) {
  Num lat, lon;
  GV_TRY(d.position(0, true, lat));
  GV_TRY(d.position(2, false, lon));
  d.put("lat_deg", lat);
  d.put("lon_deg", lon);
  d.put_text("name", 4);
  return Reject::none;
}

Reject rte(Dec& d) {
  const Fields fields = d.fields();
  Int total, number;
  Word mode;
  GV_TRY(d.integer(0, "total_sentences", 1, 999, total));
  GV_TRY(d.integer(1, "sentence_number", 1, 999, number));
  GV_TRY(d.code(2, "mode", kRouteMode, mode));
  if (total.has == Has::value && number.has == Has::value && number.v > total.v)
    return d.bad_range(1, "sentence_number", 1, static_cast<double>(total.v));
  d.put("total_sentences", total);
  d.put("sentence_number", number);
  d.put("mode", mode);
  d.put_text("route_id", 3);
  d.out().list("waypoints", fields.size() > 4 ? fields.subspan(4) : Fields{});
  return Reject::none;
}

// XDR keys "xdr1_type" .. "xdr64_name", built at compile time so they outlive every call.
constexpr std::size_t kXdrMax = 64;
struct XdrKeys {
  std::array<std::array<std::array<char, 12>, 4>, kXdrMax> text{};
  std::array<std::array<std::uint8_t, 4>, kXdrMax> len{};
};
constexpr XdrKeys make_xdr_keys() {
  XdrKeys k;
  constexpr std::string_view kSuffix[4] = {"_type", "_value", "_unit", "_name"};
  for (std::size_t n = 0; n < kXdrMax; ++n) {
    for (std::size_t j = 0; j < 4; ++j) {
      auto& s = k.text[n][j];
      std::size_t p = 0;
      s[p++] = 'x';
      s[p++] = 'd';
      s[p++] = 'r';
      const std::size_t num = n + 1;
      if (num >= 10) s[p++] = static_cast<char>('0' + num / 10);
      s[p++] = static_cast<char>('0' + num % 10);
      for (const char c : kSuffix[j]) s[p++] = c;
      k.len[n][j] = static_cast<std::uint8_t>(p);
    }
  }
  return k;
}
constexpr XdrKeys kXdrKeys = make_xdr_keys();

std::string_view xdr_key(std::size_t n, std::size_t j) {
  return {kXdrKeys.text[n][j].data(), kXdrKeys.len[n][j]};
}

Reject xdr(Dec& d) {
  const std::size_t groups = std::min(d.size() / 4, kXdrMax);
  // Check every value first: the staging below cannot fail.
  for (std::size_t n = 0; n < groups; ++n) {
    Num v;
    GV_TRY(d.number(4 * n + 1, xdr_key(n, 1), kAny, v));
  }
  d.out().integer("transducer_count", static_cast<std::int64_t>(groups));
  for (std::size_t n = 0; n < groups; ++n) {
    Num v;
    (void)d.number(4 * n + 1, xdr_key(n, 1), kAny, v);
    d.put_text(xdr_key(n, 0), 4 * n);
    d.put(xdr_key(n, 1), v);
    d.put_text(xdr_key(n, 2), 4 * n + 2);
    d.put_text(xdr_key(n, 3), 4 * n + 3);
  }
  return Reject::none;
}

Reject vhw(Dec& d) {
  Num ht, hm, kn, kmh;
  GV_TRY(d.number(0, "heading_true_deg", kDirection, ht));
  GV_TRY(d.label(1, 'T'));
  GV_TRY(d.number(2, "heading_magnetic_deg", kDirection, hm));
  GV_TRY(d.label(3, 'M'));
  GV_TRY(d.number(4, "stw_kn", kAny, kn));
  GV_TRY(d.label(5, 'N'));
  GV_TRY(d.number(6, "stw_kmh", kAny, kmh));
  GV_TRY(d.label(7, 'K'));
  d.put("heading_true_deg", ht);
  d.put("heading_magnetic_deg", hm);
  d.put("stw_kn", kn);
  d.put("stw_kmh", kmh);
  return Reject::none;
}

// DBT and DBS share the layout: feet 'f', metres 'M', fathoms 'F'.
Reject depth_triple(Dec& d, std::string_view k_ft, std::string_view k_m, std::string_view k_fa) {
  Num ft, m, fa;
  GV_TRY(d.number(0, k_ft, kNonNeg, ft));
  GV_TRY(d.label(1, 'f'));
  GV_TRY(d.number(2, k_m, kNonNeg, m));
  GV_TRY(d.label(3, 'M'));
  GV_TRY(d.number(4, k_fa, kNonNeg, fa));
  GV_TRY(d.label(5, 'F'));
  d.put(k_ft, ft);
  d.put(k_m, m);
  d.put(k_fa, fa);
  return Reject::none;
}

Reject dbt(Dec& d) {
  return depth_triple(d, "depth_below_transducer_ft", "depth_below_transducer_m",
                      "depth_below_transducer_fathoms");
}

Reject dbs(Dec& d) {
  return depth_triple(d, "depth_below_surface_ft", "depth_below_surface_m",
                      "depth_below_surface_fathoms");
}

Reject mtw(Dec& d) {
  Num t;
  GV_TRY(d.number(0, "water_temperature_c", kAny, t));
  GV_TRY(d.label(1, 'C'));
  d.put("water_temperature_c", t);
  return Reject::none;
}

// ---------------------------------------------------------------------------------------------
// Dispatch table. min_fields: fewer is too_few_fields. They are set to the shortest variant seen
// in real logs or older editions, not the 4.x length, so that old equipment still decodes.

using DecodeFn = Reject (*)(Dec&);

struct Sentence {
  std::string_view formatter;
  std::uint8_t min_fields;
  DecodeFn fn;
};

// clang-format off
constexpr Sentence kSentences[] = {
    {"GGA", 6, gga},    // time, position, quality; older receivers stop soon after
    {"GLL", 4, gll},    // NMEA 1.5 GLL: position only
    {"RMC", 9, rmc},    // up to the date; variation, mode and nav status came later
    {"VTG", 4, vtg},    // pre-2.0 four-field form
    {"ZDA", 4, zda},    // time and date; some receivers omit the zone
    {"HDT", 1, hdt},
    {"HDM", 1, hdm},
    {"HDG", 1, hdg},
    {"ROT", 1, rot},
    {"RSA", 2, rsa},    // single rudder without the port pair
    {"RPM", 3, rpm},
    {"VBW", 3, vbw},    // water speeds; the 6-field pre-3.0 form is the common old one
    {"MWV", 4, mwv},    // no status field in old sensors
    {"DPT", 2, dpt},    // pre-3.0: depth and offset
    {"HTC", 13, htc},
    {"HTD", 17, htd},
    {"TTM", 10, ttm},   // up to the unit letter; name, status, time, acquisition optional
    {"WPL", 5, wpl},
    {"RTE", 3, rte},
    {"XDR", 4, xdr},    // one quadruple
    {"VHW", 6, vhw},
    {"DBT", 4, dbt},
    {"DBS", 4, dbs},
    {"MTW", 1, mtw},
};
// clang-format on

const Sentence* find(std::string_view formatter) {
  if (formatter.size() != 3) return nullptr;
  for (const Sentence& s : kSentences)
    if (s.formatter == formatter) return &s;
  return nullptr;
}

}  // namespace

#undef GV_TRY

Reject decode_nmea_sentence(std::string_view formatter, std::span<const std::string_view> fields,
                            FieldSink& sink, std::string* detail,
                            const NmeaDecodeOptions& options) {
  const Sentence* s = find(formatter);
  if (!s) {
    if (detail) detail->assign("unknown formatter '").append(formatter).append("'");
    return Reject::unknown_sentence;
  }
  Staged staged;
  Dec d(fields, staged, detail, options);
  if (fields.size() < s->min_fields) return d.too_few(s->formatter, s->min_fields);
  if (const Reject r = s->fn(d); r != Reject::none) return r;
  staged.flush(sink);
  return Reject::none;
}

bool is_known_formatter(std::string_view formatter) { return find(formatter) != nullptr; }

}  // namespace voyage
