// The SQLite observation store (voyage/store/observation_store.hpp): an exact round trip (NaN as
// NULL, doubles bit for bit), one row set per content (a second add is skipped), files merged in
// time order, the (mmsi, time) index, refusal of files that are not ours, no partial file after a
// failed write or a process killed mid-transaction, and the Hakefjord log stored and read back.
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "test_support.hpp"
#include "voyage/analysis/observations.hpp"
#include "voyage/store/observation_store.hpp"

using namespace voyage_test;
namespace va = voyage::analysis;
namespace vs = voyage::store;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A directory of its own for each test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("voyage_store_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// A plain sqlite3 connection, to look at the database without the store.
class RawDb {
 public:
  explicit RawDb(const std::string& path, int flags = SQLITE_OPEN_READWRITE) {
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    INFO(path << ": " << sqlite3_errmsg(db_));
    REQUIRE(rc == SQLITE_OK);
  }
  ~RawDb() { sqlite3_close(db_); }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;

  // Every row of a query, each column as text ("" for NULL).
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    const int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr);
    INFO(sql << ": " << sqlite3_errmsg(db_));
    REQUIRE(rc == SQLITE_OK);
    std::vector<std::vector<std::string>> out;
    int step = 0;
    while ((step = sqlite3_step(s)) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(s, i));
        row.emplace_back(t ? t : "");
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(s);
    REQUIRE(step == SQLITE_DONE);
    return out;
  }
  std::int64_t number(const std::string& sql) {
    const auto r = rows(sql);
    REQUIRE(r.size() == 1);
    return std::stoll(r[0].at(0));
  }
  void exec(const std::string& sql) {
    INFO(sql << ": " << sqlite3_errmsg(db_));
    REQUIRE(sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  }

 private:
  sqlite3* db_ = nullptr;
};

const std::vector<std::string> kTables = {"files",   "unused_records", "fixes",         "headings",    "rates",
                                          "rudders", "speeds",         "ais_positions", "ais_statics", "rejects"};

// Rows per table.
std::map<std::string, std::int64_t> table_counts(const std::string& path) {
  RawDb db(path, SQLITE_OPEN_READONLY);
  std::map<std::string, std::int64_t> out;
  for (const auto& t : kTables) out[t] = db.number("SELECT count(*) FROM " + t);
  return out;
}

// The store's promise: both NaN, or the same bits, or both zero (-0.0 reads back as +0.0).
bool exact(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (a == 0.0 && b == 0.0);
}

bool same(const va::OwnFix& a, const va::OwnFix& b) {
  return exact(a.t, b.t) && exact(a.lat_deg, b.lat_deg) && exact(a.lon_deg, b.lon_deg) && exact(a.sog_mps, b.sog_mps) &&
         exact(a.cog_rad, b.cog_rad) && a.source == b.source && a.line == b.line;
}
bool same(const va::HeadingObs& a, const va::HeadingObs& b) {
  return exact(a.t, b.t) && exact(a.heading_rad, b.heading_rad) && a.source == b.source;
}
bool same(const va::RateObs& a, const va::RateObs& b) { return exact(a.t, b.t) && exact(a.rot_radps, b.rot_radps); }
bool same(const va::RudderObs& a, const va::RudderObs& b) { return exact(a.t, b.t) && exact(a.rudder_rad, b.rudder_rad); }
bool same(const va::SpeedObs& a, const va::SpeedObs& b) { return exact(a.t, b.t) && exact(a.stw_mps, b.stw_mps); }
bool same(const va::AisPosition& a, const va::AisPosition& b) {
  return exact(a.t, b.t) && a.mmsi == b.mmsi && a.type == b.type && a.own_ship == b.own_ship &&
         exact(a.lat_deg, b.lat_deg) && exact(a.lon_deg, b.lon_deg) && exact(a.sog_mps, b.sog_mps) &&
         exact(a.cog_rad, b.cog_rad) && exact(a.heading_rad, b.heading_rad) && a.line == b.line;
}
bool same(const va::AisStatic& a, const va::AisStatic& b) {
  return a.mmsi == b.mmsi && exact(a.length_m, b.length_m) && exact(a.beam_m, b.beam_m) && a.ship_type == b.ship_type &&
         a.name == b.name;
}

// Index of the first element that differs; -1 when none does (sizes checked first).
template <class T>
long first_difference(const std::vector<T>& a, const std::vector<T>& b) {
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end(),
                                      [](const T& x, const T& y) { return same(x, y); });
  return ia == a.end() && ib == b.end() ? -1 : static_cast<long>(ia - a.begin());
}

bool same_counts(const va::ObservationCounts& a, const va::ObservationCounts& b) {
  return a.records == b.records && a.used == b.used && a.no_time == b.no_time && a.no_position == b.no_position &&
         a.time_backwards == b.time_backwards && a.unused == b.unused;
}

void check_same(const va::Observations& want, const va::Observations& got) {
  CHECK(got.fixes.size() == want.fixes.size());
  CHECK(first_difference(want.fixes, got.fixes) == -1);
  CHECK(got.headings.size() == want.headings.size());
  CHECK(first_difference(want.headings, got.headings) == -1);
  CHECK(got.rates.size() == want.rates.size());
  CHECK(first_difference(want.rates, got.rates) == -1);
  CHECK(got.rudders.size() == want.rudders.size());
  CHECK(first_difference(want.rudders, got.rudders) == -1);
  CHECK(got.speeds.size() == want.speeds.size());
  CHECK(first_difference(want.speeds, got.speeds) == -1);
  CHECK(got.ais.size() == want.ais.size());
  CHECK(first_difference(want.ais, got.ais) == -1);
  REQUIRE(got.statics.size() == want.statics.size());
  for (const auto& [mmsi, st] : want.statics) {
    INFO("statics " << mmsi);
    REQUIRE(got.statics.count(mmsi) == 1);
    CHECK(same(st, got.statics.at(mmsi)));
  }
  CHECK(got.vdo_mmsi == want.vdo_mmsi);
  CHECK(same_counts(got.counts, want.counts));
}

// A hand-built file: every field set, NaN where the structs allow it, awkward doubles (a
// subnormal, the largest double, 0.1, 1/3, whole numbers that SQLite keeps as integers on disk).
va::Observations sample(double t0 = 1437384131.25) {
  va::Observations o;
  o.fixes.push_back({t0, 57.991234567890123, 11.7512345678901, 3.0, 0.1, "GPRMC", 1});
  o.fixes.push_back({t0 + 1.0 / 3.0, -33.5, -179.999999, va::kNaN, va::kNaN, "GPGGA", 2});
  o.fixes.push_back({t0 - 0.5, 0.0, 180.0, 1.7976931348623157e308, 6.283185307179586, "IIRMC", 7});  // a step back
  o.headings.push_back({t0 + 0.25, 5e-324, "IIHDG"});
  o.headings.push_back({t0 + 2.0, 3.141592653589793, "HEHDT"});
  o.rates.push_back({t0 + 0.125, -0.0123456789});
  o.rates.push_back({t0 + 3.0, 2.0});
  o.rudders.push_back({t0 + 0.5, 0.0872664625997165});
  o.speeds.push_back({t0 + 0.75, 5.144444444444445});
  o.speeds.push_back({t0 + 4.0, 0.0});
  o.ais.push_back({t0 + 1.0, 265599690, 1, true, 57.99, 11.75, 2.5, 1.5, 1.25, 3});
  o.ais.push_back({t0 + 1.5, 219000001, 18, false, -0.5, -0.25, va::kNaN, va::kNaN, va::kNaN, 4});
  o.ais.push_back({t0 + 1.5, 999999999, 27, false, 89.9, -179.9, 0.1, va::kNaN, 6.0, 18446744073709ull});
  o.statics[219000001] = {219000001, 12.0, 4.0, 37, "SEA BREEZE"};
  o.statics[265599690] = {265599690, va::kNaN, va::kNaN, 0, ""};
  o.vdo_mmsi = 265599690;
  o.counts.records = 20;
  o.counts.used = 12;
  o.counts.no_time = 3;
  o.counts.no_position = 2;
  o.counts.time_backwards = 1;
  o.counts.unused = {{"MTW", 2}, {"AIS type 4", 1}};
  return o;
}

std::vector<vs::StoredReject> sample_rejects() {
  return {{5, "bad_checksum", "checksum given 3A, computed 3B", "$GPRMC,1*3A", 11},
          {6, "no_start", "no '$', '!' or tag block", std::string("no\0se\xff", 6), 300},
          {9, "truncated", "ends before its checksum", "", 0}};
}

double min_time(const va::Observations& o) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& f : o.fixes) t = std::min(t, f.t);
  for (const auto& h : o.headings) t = std::min(t, h.t);
  for (const auto& r : o.rates) t = std::min(t, r.t);
  for (const auto& r : o.rudders) t = std::min(t, r.t);
  for (const auto& s : o.speeds) t = std::min(t, s.t);
  for (const auto& p : o.ais) t = std::min(t, p.t);
  return t;
}

double max_time(const va::Observations& o) {
  double t = -std::numeric_limits<double>::infinity();
  for (const auto& f : o.fixes) t = std::max(t, f.t);
  for (const auto& h : o.headings) t = std::max(t, h.t);
  for (const auto& r : o.rates) t = std::max(t, r.t);
  for (const auto& r : o.rudders) t = std::max(t, r.t);
  for (const auto& s : o.speeds) t = std::max(t, s.t);
  for (const auto& p : o.ais) t = std::max(t, p.t);
  return t;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  REQUIRE(out.good());
}

// Records to the collector, rejects and skips kept as the store keeps them.
class TeeSink final : public voyage::RecordSink {
 public:
  explicit TeeSink(va::ObservationCollector& c) : c_(c) {}
  std::vector<vs::StoredReject> rejects;

  void begin_record(const voyage::RecordHeader& h) override { c_.begin_record(h); }
  void end_record() override { c_.end_record(); }
  void cancel_record() override { c_.cancel_record(); }
  void rejected(const voyage::RejectEvent& e) override { rejects.push_back(vs::StoredReject::from(e)); }
  void integer(std::string_view k, std::int64_t v) override { c_.integer(k, v); }
  void real(std::string_view k, double v, int d) override { c_.real(k, v, d); }
  void text(std::string_view k, std::string_view v) override { c_.text(k, v); }
  void boolean(std::string_view k, bool v) override { c_.boolean(k, v); }
  void null(std::string_view k) override { c_.null(k); }
  void text_list(std::string_view k, std::span<const std::string_view> v) override { c_.text_list(k, v); }

 private:
  va::ObservationCollector& c_;
};

}  // namespace

TEST_CASE("fnv1a64 gives the published FNV-1a 64-bit test vectors", "[voyage][store]") {
  CHECK(vs::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(vs::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(vs::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("store: every field round-trips exactly, NaN stored as NULL and read back as NaN", "[voyage][store]") {
  TempDir dir;
  const std::string db = dir.file("obs.sqlite");
  const va::Observations obs = sample();
  const auto rejects = sample_rejects();
  const std::string content = "the log's bytes\r\n";
  {
    vs::ObservationStore store(db);
    const auto w = store.add_file("a.log", content, obs, rejects);
    CHECK(w.written);
    CHECK(w.reason.empty());
    CHECK(w.file_id == 1);

    check_same(obs, store.read_observations());
    check_same(obs, store.read_observations(w.file_id));
    CHECK(store.rejects(w.file_id) == rejects);
    CHECK_THROWS_AS(store.read_observations(42), vs::StoreError);

    const auto files = store.files();
    REQUIRE(files.size() == 1);
    const vs::FileRow& f = files[0];
    CHECK(f.id == 1);
    CHECK(f.name == "a.log");
    CHECK(f.content_fnv1a64 == vs::fnv1a64(content));
    CHECK(f.size_bytes == content.size());
    CHECK(f.first_t == min_time(obs));  // the log's own span, not when it was stored
    CHECK(f.last_t == max_time(obs));
    CHECK(f.vdo_mmsi == obs.vdo_mmsi);
    CHECK(same_counts(f.counts, obs.counts));
  }
  // On disk: NULL where the value was NaN, REAL values, and the same again from a fresh read-only open.
  RawDb raw(db, SQLITE_OPEN_READONLY);
  CHECK(raw.number("SELECT count(*) FROM fixes WHERE sog_mps IS NULL AND cog_rad IS NULL") == 1);
  CHECK(raw.number("SELECT count(*) FROM ais_positions WHERE heading_rad IS NULL") == 1);
  CHECK(raw.number("SELECT count(*) FROM ais_positions WHERE cog_rad IS NULL") == 2);
  CHECK(raw.number("SELECT count(*) FROM ais_statics WHERE length_m IS NULL AND beam_m IS NULL") == 1);
  CHECK(raw.number("SELECT count(*) FROM fixes WHERE typeof(t_utc_s) <> 'real' OR typeof(lat_deg) <> 'real'") == 0);
  CHECK(raw.rows("SELECT content_fnv1a64 FROM files") ==
        std::vector<std::vector<std::string>>{{[&] {
          char buf[17];
          std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(vs::fnv1a64(content)));
          return std::string(buf);
        }()}});
  const vs::ObservationStore again(db, vs::OpenMode::read_only);
  check_same(obs, again.read_observations());
  CHECK(again.rejects(1) == rejects);
}

TEST_CASE("store: -0.0 reads back as +0.0 (SQLite writes whole REALs as integers), as documented", "[voyage][store]") {
  TempDir dir;
  vs::ObservationStore store(dir.file("z.sqlite"));
  va::Observations z;
  z.rates.push_back({1.0, -0.0});
  z.rates.push_back({2.0, -2.0});  // other negative whole numbers keep their sign
  REQUIRE(store.add_file("z", "z", z, {}).written);
  const auto back = store.read_observations();
  REQUIRE(back.rates.size() == 2);
  CHECK(back.rates[0].rot_radps == 0.0);
  CHECK_FALSE(std::signbit(back.rates[0].rot_radps));
  CHECK(back.rates[1].rot_radps == -2.0);
}

TEST_CASE("store: a second add of the same content is skipped; other content is added", "[voyage][store]") {
  TempDir dir;
  const std::string db = dir.file("obs.sqlite");
  const std::string content(1000, 'x');
  vs::ObservationStore store(db);
  REQUIRE(store.add_file("a.log", content, sample(), sample_rejects()).written);
  const auto once = table_counts(db);
  CHECK(once.at("fixes") == 3);
  CHECK(once.at("rejects") == 3);

  const auto again = store.add_file("renamed.log", content, sample(), sample_rejects());
  CHECK_FALSE(again.written);
  CHECK(again.file_id == 1);
  CHECK_THAT(again.reason, Contains("file 1") && Contains("a.log"));
  CHECK(table_counts(db) == once);
  {
    // The key is in the database, not in the object.
    vs::ObservationStore reopened(db);
    CHECK_FALSE(reopened.add_file("a.log", content, sample(), {}).written);
  }
  CHECK(table_counts(db) == once);

  std::string one_byte_changed = content;
  one_byte_changed[500] = 'y';  // same size, other hash
  const auto b = store.add_file("a.log", one_byte_changed, sample(1437390000.0), {});
  CHECK(b.written);
  CHECK(b.file_id == 2);
  const auto c = store.add_file("c.log", content + "\n", sample(1437400000.0), {});  // other size
  CHECK(c.written);
  CHECK(c.file_id == 3);
  CHECK(store.files().size() == 3);
  CHECK(table_counts(db).at("fixes") == 9);
  CHECK(table_counts(db).at("rejects") == 3);
}

TEST_CASE("store: files merge in time order, each file's own order kept; statics, VDO and counts merged", "[voyage][store]") {
  // File 1 steps back half a second (98 after 100); file 2 starts earlier, so it leads.
  va::Observations f1, f2;
  f1.fixes = {{100, 1, 1, va::kNaN, va::kNaN, "F1", 1}, {98, 1, 1, va::kNaN, va::kNaN, "F1", 2}, {130, 1, 1, va::kNaN, va::kNaN, "F1", 3}};
  f2.fixes = {{90, 2, 2, va::kNaN, va::kNaN, "F2", 1}, {110, 2, 2, va::kNaN, va::kNaN, "F2", 2}, {120, 2, 2, va::kNaN, va::kNaN, "F2", 3}};
  f1.ais = {{120, 7, 1, false, 0, 0, va::kNaN, va::kNaN, va::kNaN, 10}};
  f2.ais = {{120, 7, 1, false, 0, 0, va::kNaN, va::kNaN, va::kNaN, 20}};  // the same time: file 2 (earlier start) first
  f1.rates = {{99, 0.5}};
  f1.statics[7] = {7, va::kNaN, va::kNaN, 70, "ALPHA"};
  f2.statics[7] = {7, 50.0, 10.0, 0, ""};
  f2.statics[8] = {8, 20.0, 5.0, 30, "BRAVO"};
  f1.vdo_mmsi = 111;
  f1.counts.records = 10;
  f1.counts.used = 4;
  f1.counts.unused = {{"MTW", 2}, {"DPT", 1}};
  f2.counts.records = 5;
  f2.counts.used = 3;
  f2.counts.time_backwards = 1;
  f2.counts.unused = {{"MTW", 3}};

  TempDir dir;
  va::Observations merged;
  {
    vs::ObservationStore store(dir.file("a.sqlite"));
    REQUIRE(store.add_file("one.log", "one", f1, {}).written);
    REQUIRE(store.add_file("two.log", "two", f2, {}).written);
    merged = store.read_observations();
    check_same(f1, store.read_observations(1));  // a single file reads back as written
  }
  std::vector<std::pair<std::string, double>> fixes;
  for (const auto& f : merged.fixes) fixes.emplace_back(f.source, f.t);
  CHECK(fixes == std::vector<std::pair<std::string, double>>{{"F2", 90}, {"F1", 100}, {"F1", 98}, {"F2", 110}, {"F2", 120}, {"F1", 130}});
  REQUIRE(merged.ais.size() == 2);
  CHECK(merged.ais[0].line == 20);
  CHECK(merged.ais[1].line == 10);
  CHECK(merged.rates.size() == 1);
  REQUIRE(merged.statics.size() == 2);
  // File 2 first, then file 1's name and type over it; file 1 has no dimensions, so file 2's stay.
  CHECK(same(merged.statics.at(7), va::AisStatic{7, 50.0, 10.0, 70, "ALPHA"}));
  CHECK(same(merged.statics.at(8), f2.statics.at(8)));
  CHECK(merged.vdo_mmsi == 111u);  // file 2 has none
  CHECK(merged.counts.records == 15);
  CHECK(merged.counts.used == 7);
  CHECK(merged.counts.time_backwards == 1);
  CHECK(merged.counts.unused == std::map<std::string, std::uint64_t>{{"MTW", 5}, {"DPT", 1}});

  // Stored the other way round, the voyage reads back the same.
  vs::ObservationStore other(dir.file("b.sqlite"));
  REQUIRE(other.add_file("two.log", "two", f2, {}).written);
  REQUIRE(other.add_file("one.log", "one", f1, {}).written);
  check_same(merged, other.read_observations());
}

TEST_CASE("store: the schema has its version, the (mmsi, time) index on AIS positions and cascading file deletes", "[voyage][store]") {
  TempDir dir;
  const std::string db = dir.file("obs.sqlite");
  {
    vs::ObservationStore store(db);
    store.add_file("a.log", "a", sample(), sample_rejects());
  }
  RawDb raw(db);
  CHECK(raw.rows("SELECT format, version FROM schema_version") ==
        std::vector<std::vector<std::string>>{{"voyage-observations", "1"}});
  CHECK(raw.rows("SELECT tbl_name FROM sqlite_master WHERE type = 'index' AND name = 'ais_positions_mmsi_time'") ==
        std::vector<std::vector<std::string>>{{"ais_positions"}});
  CHECK(raw.rows("SELECT name FROM pragma_index_info('ais_positions_mmsi_time') ORDER BY seqno") ==
        std::vector<std::vector<std::string>>{{"mmsi"}, {"t_utc_s"}});
  bool uses_index = false;
  for (const auto& r : raw.rows("EXPLAIN QUERY PLAN SELECT * FROM ais_positions WHERE mmsi = 219000001 AND t_utc_s > 0"))
    uses_index = uses_index || r.back().find("ais_positions_mmsi_time") != std::string::npos;
  CHECK(uses_index);

  raw.exec("PRAGMA foreign_keys = ON");
  raw.exec("DELETE FROM files WHERE id = 1");
  for (const auto& t : kTables) {
    INFO(t);
    CHECK(raw.number("SELECT count(*) FROM " + t) == 0);
  }
}

TEST_CASE("store: a file that is not one of ours is refused, naming the path, and left as it was", "[voyage][store]") {
  TempDir dir;

  SECTION("a text file") {
    const std::string path = dir.file("log.txt");
    const std::string text = "$GPRMC,092211.00,A,5759.44,N,01145.07,E,5.0,90.0,200715,,*00\r\n";
    write_bytes(path, text);
    CHECK_THROWS_AS(vs::ObservationStore(path), vs::NotAStoreError);
    CHECK_THROWS_WITH(vs::ObservationStore(path), Contains(path) && Contains("not an SQLite database"));
    CHECK_THROWS_WITH(vs::ObservationStore(path, vs::OpenMode::read_only), Contains(path));
    CHECK(read_bytes(path) == text);
  }
  SECTION("another program's SQLite database") {
    const std::string path = dir.file("other.sqlite");
    {
      RawDb raw(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      raw.exec("CREATE TABLE t (x INTEGER)");
    }
    CHECK_THROWS_WITH(vs::ObservationStore(path), Contains(path) && Contains("not a voyage observation store"));
    RawDb raw(path, SQLITE_OPEN_READONLY);
    CHECK(raw.rows("SELECT name FROM sqlite_master") == std::vector<std::vector<std::string>>{{"t"}});
  }
  SECTION("a store of another schema version") {
    const std::string path = dir.file("v2.sqlite");
    { vs::ObservationStore store(path); }
    {
      RawDb raw(path);
      raw.exec("UPDATE schema_version SET version = 2");
    }
    CHECK_THROWS_WITH(vs::ObservationStore(path), Contains(path) && Contains("schema version 2"));
  }
  SECTION("read-only: a missing store is not created, and nothing can be added") {
    const std::string path = dir.file("missing.sqlite");
    CHECK_THROWS_WITH(vs::ObservationStore(path, vs::OpenMode::read_only), Contains(path));
    CHECK_FALSE(fs::exists(path));
    { vs::ObservationStore store(path); }
    vs::ObservationStore ro(path, vs::OpenMode::read_only);
    CHECK_THROWS_AS(ro.add_file("a", "a", sample(), {}), vs::StoreError);
    CHECK(ro.files().empty());
  }
}

TEST_CASE("store: a write that fails part-way leaves nothing of that file", "[voyage][store]") {
  TempDir dir;
  const std::string db = dir.file("obs.sqlite");
  vs::ObservationStore store(db);
  REQUIRE(store.add_file("good.log", "good", sample(), sample_rejects()).written);
  const auto before = table_counts(db);

  SECTION("a NaN time in the last AIS report: the fixes, headings ... before it are rolled back") {
    va::Observations bad = sample(1437500000.0);
    bad.ais.back().t = va::kNaN;
    CHECK_THROWS_WITH(store.add_file("bad.log", "bad", bad, sample_rejects()),
                      Contains(db) && Contains("ais_positions") && Contains("NOT NULL"));
    CHECK(table_counts(db) == before);
    // The same content, repaired, is not taken for a duplicate of the failed write.
    bad.ais.back().t = 1437500001.0;
    CHECK(store.add_file("bad.log", "bad", bad, {}).written);
  }
  SECTION("a statics entry filed under another MMSI (written after every vector)") {
    va::Observations bad = sample(1437500000.0);
    bad.statics[1] = {2, 1.0, 1.0, 0, "WRONG KEY"};
    CHECK_THROWS_AS(store.add_file("bad.log", "bad", bad, {}), vs::StoreError);
    CHECK(table_counts(db) == before);
  }
  SECTION("a process killed mid-transaction: its hot journal is rolled back on the next open") {
    const std::string path = dir.file("killed.sqlite");
    { vs::ObservationStore s(path); s.add_file("good.log", "good", sample(), {}); }
    const auto committed = table_counts(path);
    const auto size_before = fs::file_size(path);
    // The child writes as add_file does, with a tiny page cache so that pages reach the database
    // file before the commit, and dies without committing.
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      sqlite3* raw = nullptr;
      bool ok = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK &&
                sqlite3_exec(raw, "PRAGMA cache_size = 2; BEGIN IMMEDIATE; INSERT INTO files (name, content_fnv1a64, "
                                  "size_bytes, records, used, no_time, no_position, time_backwards) VALUES "
                                  "('half.log', '0123456789abcdef', 4, 0, 0, 0, 0, 0)", nullptr, nullptr, nullptr) == SQLITE_OK;
      for (int i = 0; ok && i < 20000; ++i)
        ok = sqlite3_exec(raw, ("INSERT INTO fixes VALUES (2, " + std::to_string(i) + ", 1.5, 57.5, 11.5, NULL, NULL, "
                                "'GPRMC', 1)").c_str(), nullptr, nullptr, nullptr) == SQLITE_OK;
      ::_exit(ok ? 0 : 1);
    }
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    CHECK(fs::exists(path + "-journal"));  // what the killed writer left,
    CHECK(fs::file_size(path) > size_before);  // with uncommitted pages in the database file
    const vs::ObservationStore reopened(path);
    CHECK(reopened.files().size() == 1);
    CHECK(table_counts(path) == committed);
    RawDb raw(path, SQLITE_OPEN_READONLY);
    CHECK(raw.rows("PRAGMA integrity_check") == std::vector<std::vector<std::string>>{{"ok"}});
  }
}

TEST_CASE("store: the Hakefjord log decoded, stored and read back gives the same observations", "[voyage][store][corpus]") {
  CORPUS_OR_SKIP(dir, "voyages");
  const fs::path log = dir / "vdrplayer_Hakefjord.txt";
  const std::string bytes = read_bytes(log);
  va::ObservationCollector collector;
  TeeSink tee(collector);
  voyage::VoyageDecoder decoder(tee);
  for (const auto& line : read_lines(log)) decoder.feed(line);
  decoder.finish();
  const va::Observations obs = collector.take();
  REQUIRE(obs.fixes.size() > 0);
  REQUIRE(obs.ais.size() > 0);
  REQUIRE(obs.statics.size() > 0);
  REQUIRE(tee.rejects.size() > 0);  // its proprietary and undecoded sentences (skips)

  TempDir tmp;
  vs::ObservationStore store(tmp.file("hakefjord.sqlite"));
  const auto w = store.add_file(log.string(), bytes, obs, tee.rejects);
  REQUIRE(w.written);
  check_same(obs, store.read_observations());
  CHECK(store.rejects(w.file_id) == tee.rejects);
  const auto files = store.files();
  REQUIRE(files.size() == 1);
  CHECK(files[0].size_bytes == bytes.size());
  CHECK(files[0].content_fnv1a64 == vs::fnv1a64(bytes));
  CHECK(files[0].first_t == min_time(obs));
  CHECK(files[0].last_t == max_time(obs));
  CHECK_FALSE(store.add_file("copy.txt", bytes, obs, tee.rejects).written);
  CHECK(store.files().size() == 1);
}

TEST_CASE("store: AIS reports read row by row and spilled come in the same order as merged in memory", "[voyage][store][spill]") {
  // Two files whose reports interleave in time, with ties and a step back in file 1; 15 MMSIs.
  va::Observations f1, f2;
  for (int k = 0; k < 300; ++k) {
    const double t = 1000.0 + k - (k % 50 == 7 ? 3.0 : 0.0);
    f1.ais.push_back({t, static_cast<std::uint32_t>(219000000 + k % 15), 1, false, 57.0, 11.0, 1.0, 0.5, va::kNaN,
                      static_cast<std::uint64_t>(k)});
    f2.ais.push_back({1000.5 + k - (k % 3 == 0 ? 0.5 : 0.0), static_cast<std::uint32_t>(219000000 + (k * 7) % 15), 18,
                      false, 57.1, 11.1, 2.0, 1.0, va::kNaN, static_cast<std::uint64_t>(100000 + k)});
  }
  TempDir dir;
  va::Observations whole, spilled;
  {
    vs::ObservationStore store(dir.file("s.sqlite"));
    REQUIRE(store.add_file("one.log", "one", f1, {}).written);
    REQUIRE(store.add_file("two.log", "two", f2, {}).written);
    whole = store.read_observations();
    spilled = store.read_observations_spilling(0.002);  // 31 reports held: spilled many times
  }
  REQUIRE(whole.ais.size() == 600);
  CHECK(whole.ais_spill.empty());
  CHECK(spilled.ais.empty());  // all in the files once anything spilled
  CHECK(spilled.ais_spill.size() == 600);
  CHECK(spilled.counts.ais_positions == 600);
  CHECK(whole.counts.ais_positions == 600);
  // Per bucket (so per MMSI), the same reports in the same order as the in-memory merge.
  for (std::size_t b = 0; b < va::AisSpill::kBuckets; ++b) {
    std::vector<std::uint64_t> a, c;
    for (const auto& r : va::ais_bucket(whole, b)) a.push_back(r.line);
    for (const auto& r : va::ais_bucket(spilled, b)) c.push_back(r.line);
    INFO("bucket " << b);
    CHECK(a == c);
  }
  CHECK(spilled.fixes.size() == whole.fixes.size());
}
