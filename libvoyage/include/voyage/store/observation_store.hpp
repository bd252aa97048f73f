// Decoded voyage observations in an SQLite database (issue 13 section 4): `voyage decode --sqlite
// FILE` stores each input file's Observations and rejects, `voyage analyse --sqlite FILE` reads
// them back. The sqlite3 C API directly (prepared statements, every return code checked).
//
// One file, one transaction. add_file writes the file's row and all its rows between BEGIN
// IMMEDIATE and COMMIT: an exception (a refused value, a full disk) rolls back, and a process that
// dies in between leaves a hot journal that SQLite rolls back the next time the database is
// opened (the default rollback journal, not WAL). A database therefore holds whole files only.
//
// Duplicates: a file is known by its content, the 64-bit FNV-1a hash of its bytes (fnv1a64) with
// its size in bytes, UNIQUE in `files`. add_file of content already stored (whatever the name)
// writes nothing and says so (WriteResult::written false, with the file id holding it). Two
// different contents of one size colliding in 64 bits would make the second one skipped: a risk
// of about n^2 / 2^65 for n files of a size, accepted. The same name with new content is a new
// file. The key holds only if one store holds one decoding: decoder or collector options are not
// part of it (delete the database to store a log decoded differently).
//
// Values: REAL columns hold the doubles bit for bit (SQLite REAL is an IEEE 754 double), with two
// exceptions. NaN (the "not available" of sog, cog, AIS heading, length, beam) is stored as NULL
// and read back as NaN; in the columns marked NOT NULL (times, positions, heading, rate, rudder,
// speed through the water: never NaN from the collector) a NaN is refused, and nothing of that file
// is written. And -0.0 reads back as +0.0: SQLite writes a REAL with no fractional part as an
// integer on disk, which has no signed zero (they compare equal). Times are UtcSeconds (POSIX
// seconds as a double), angles radians, speeds m/s, as in Observations. The reject text is a BLOB:
// the log's bytes as they were, not necessarily UTF-8.
//
// Schema version 1 (exactly what the store creates; `seq` is the 0-based index in the file's
// vector, so a file reads back in the order it was written):
//
//   CREATE TABLE schema_version (
//     format  TEXT    NOT NULL,  -- 'voyage-observations'
//     version INTEGER NOT NULL   -- 1
//   );
//   CREATE TABLE files (
//     id              INTEGER PRIMARY KEY,  -- 1, 2, ... in the order stored
//     name            TEXT    NOT NULL,     -- as given to add_file (the path on the command line)
//     content_fnv1a64 TEXT    NOT NULL,     -- FNV-1a 64 of the bytes, 16 lower-case hex digits
//     size_bytes      INTEGER NOT NULL,
//     first_t_utc_s   REAL,                 -- earliest observation time in the file (NULL: none);
//     last_t_utc_s    REAL,                 -- latest; the log's own times, not when it was decoded
//     vdo_mmsi        INTEGER,              -- the own ship's MMSI (VDO sender); NULL: no VDO
//     records         INTEGER NOT NULL,     -- ObservationCounts of the file
//     used            INTEGER NOT NULL,
//     no_time         INTEGER NOT NULL,
//     no_position     INTEGER NOT NULL,
//     time_backwards  INTEGER NOT NULL,
//     UNIQUE (content_fnv1a64, size_bytes)
//   );
//   CREATE TABLE unused_records (          -- ObservationCounts::unused
//     file_id   INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     formatter TEXT    NOT NULL,          -- "MTW", "AIS type 4"
//     records   INTEGER NOT NULL,
//     PRIMARY KEY (file_id, formatter)
//   );
//   CREATE TABLE fixes (
//     file_id INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq     INTEGER NOT NULL,
//     t_utc_s REAL    NOT NULL,
//     lat_deg REAL    NOT NULL,
//     lon_deg REAL    NOT NULL,
//     sog_mps REAL,                        -- NULL: not in the sentence
//     cog_rad REAL,                        -- true, [0, 2 pi); NULL: not in the sentence
//     source  TEXT    NOT NULL,            -- "GPRMC"
//     line    INTEGER NOT NULL,            -- 1-based line in the file
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE TABLE headings (
//     file_id     INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq         INTEGER NOT NULL,
//     t_utc_s     REAL    NOT NULL,
//     heading_rad REAL    NOT NULL,        -- true, [0, 2 pi)
//     source      TEXT    NOT NULL,        -- "IIHDG"
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE TABLE rates (
//     file_id   INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq       INTEGER NOT NULL,
//     t_utc_s   REAL    NOT NULL,
//     rot_radps REAL    NOT NULL,          -- + = to starboard
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE TABLE rudders (
//     file_id    INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq        INTEGER NOT NULL,
//     t_utc_s    REAL    NOT NULL,
//     rudder_rad REAL    NOT NULL,         -- + = to starboard
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE TABLE speeds (
//     file_id INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq     INTEGER NOT NULL,
//     t_utc_s REAL    NOT NULL,
//     stw_mps REAL    NOT NULL,            -- speed through the water
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE TABLE ais_positions (
//     file_id      INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq          INTEGER NOT NULL,
//     t_utc_s      REAL    NOT NULL,
//     mmsi         INTEGER NOT NULL,
//     message_type INTEGER NOT NULL,       -- 1, 2, 3, 18, 19, 27
//     own_ship     INTEGER NOT NULL,       -- 1: VDO, 0: VDM
//     lat_deg      REAL    NOT NULL,
//     lon_deg      REAL    NOT NULL,
//     sog_mps      REAL,                   -- NULL: not available
//     cog_rad      REAL,                   -- true, [0, 2 pi); NULL: not available
//     heading_rad  REAL,                   -- true; NULL: not available (511)
//     line         INTEGER NOT NULL,
//     PRIMARY KEY (file_id, seq)
//   );
//   CREATE INDEX ais_positions_mmsi_time ON ais_positions (mmsi, t_utc_s);
//   CREATE TABLE ais_statics (             -- merged per MMSI within the file
//     file_id   INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     mmsi      INTEGER NOT NULL,
//     ship_type INTEGER NOT NULL,          -- 0: not available
//     name      TEXT    NOT NULL,          -- empty: not given
//     length_m  REAL,                      -- NULL: not given
//     beam_m    REAL,
//     PRIMARY KEY (file_id, mmsi)
//   );
//   CREATE TABLE rejects (
//     file_id     INTEGER NOT NULL REFERENCES files(id) ON DELETE CASCADE,
//     seq         INTEGER NOT NULL,
//     line        INTEGER NOT NULL,        -- 1-based line in the file
//     reason      TEXT    NOT NULL,        -- voyage::to_string(Reject): "bad_checksum"
//     detail      TEXT    NOT NULL,
//     text        BLOB    NOT NULL,        -- the offending bytes (at most kMaxRejectText)
//     text_length INTEGER NOT NULL,        -- their full length
//     PRIMARY KEY (file_id, seq)
//   );
//
// The store opens with PRAGMA foreign_keys=ON (so `DELETE FROM files WHERE id = N` in the sqlite3
// shell, with that pragma, removes a file whole).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "voyage/analysis/observations.hpp"
#include "voyage/voyage_decoder.hpp"

namespace voyage::store {

inline constexpr std::string_view kStoreFormat = "voyage-observations";  // schema_version.format
inline constexpr int kSchemaVersion = 1;                                 // schema_version.version

// 64-bit FNV-1a of the bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(std::string_view bytes);

// Any failure: what() is "<path>: <what failed> (SQLite: <its message>)" (the SQLite part when
// SQLite reported it).
class StoreError : public std::runtime_error {
 public:
  StoreError(const std::string& path, const std::string& message, int sqlite_code = 0);
  const std::string& path() const noexcept { return path_; }
  int sqlite_code() const noexcept { return sqlite_code_; }  // extended result code; 0: not from SQLite

 private:
  std::string path_;
  int sqlite_code_ = 0;
};

// The file is not an SQLite database, or one that is not ours (no schema_version table, another
// format or version): nothing was changed in it.
class NotAStoreError : public StoreError {
 public:
  using StoreError::StoreError;
};

// One reject (or skip) as the decoder reported it, owned.
struct StoredReject {
  std::uint64_t line = 0;         // 1-based input line
  std::string reason;             // voyage::to_string(Reject): "bad_checksum", "proprietary"
  std::string detail;             // what was wrong
  std::string text;               // the offending bytes (RejectEvent::text, at most kMaxRejectText)
  std::uint64_t text_length = 0;  // their full length (larger than text.size() when cut)

  static StoredReject from(const RejectEvent& e);  // copies the event's views
  bool operator==(const StoredReject&) const = default;
};

// One row of `files`, with its counts.
struct FileRow {
  std::int64_t id = 0;                     // files.id
  std::string name;                        // as given to add_file
  std::uint64_t content_fnv1a64 = 0;       // fnv1a64 of the content
  std::uint64_t size_bytes = 0;            // size of the content
  analysis::UtcSeconds first_t = analysis::kNaN;  // earliest observation time; NaN: no observation
  analysis::UtcSeconds last_t = analysis::kNaN;   // latest observation time
  std::optional<std::uint32_t> vdo_mmsi;   // the file's VDO sender, if any
  analysis::ObservationCounts counts;      // the file's counts (unused included)
};

enum class OpenMode : std::uint8_t {
  read_write,  // creates the file and the schema when absent (an empty file gets the schema too)
  read_only,   // the store must exist; add_file throws
};

class ObservationStore {
 public:
  // Opens (or creates) the store. Throws NotAStoreError for a file that is not an SQLite database
  // or not one of ours, StoreError when it cannot be opened (missing in read_only mode, a
  // directory that does not exist, no permission).
  explicit ObservationStore(const std::string& path, OpenMode mode = OpenMode::read_write);
  ~ObservationStore();
  ObservationStore(ObservationStore&&) noexcept;
  ObservationStore& operator=(ObservationStore&&) noexcept;

  struct WriteResult {
    bool written = false;      // false: this content was stored already, nothing written
    std::string reason;        // why not written ("same content as file 1 ..."); empty when written
    std::int64_t file_id = 0;  // the new files.id, or the one already holding this content
  };
  // Stores one decoded file in one transaction: `content` is the file's bytes (hashed with its
  // size as the key, not stored), `obs` what one ObservationCollector took from that file alone,
  // `rejects` what the caller wants kept (the decoder's rejects, skips too if wanted). Throws
  // StoreError, having written nothing, for a value the schema refuses (NaN in a NOT NULL column,
  // a statics entry whose mmsi is not its key, a count over 2^63 - 1) or an SQLite failure.
  WriteResult add_file(const std::string& name, std::string_view content, const analysis::Observations& obs,
                       const std::vector<StoredReject>& rejects = {});

  // Every file's observations as one voyage. The files are taken in order of their first
  // observation time (files without one last, ties by id), so the result does not depend on the
  // order they were stored in. Each vector is a k-way merge by time of the files' vectors: each
  // file's own order is kept (a file reads back exactly as written, its small clock steps back
  // included), across files the earlier time comes first, equal times in file order. Statics are
  // merged per MMSI in file order as the collector merges reports (a later file's name, ship type,
  // length and beam replace earlier ones when given); vdo_mmsi is the first file's that has one;
  // counts are summed (unused per formatter).
  analysis::Observations read_observations() const { return read_observations_spilling(0.0); }
  // The same, with the AIS position reports read row by row, held up to ais_memory_mb and spilled
  // beyond it (Observations::ais_spill, as the collector's ObservationOptions::ais_memory_mb), in
  // the same order; ais_memory_mb <= 0: all in memory.
  analysis::Observations read_observations_spilling(double ais_memory_mb) const;
  // One file's observations exactly as stored; throws StoreError for an unknown id.
  analysis::Observations read_observations(std::int64_t file_id) const;
  std::vector<FileRow> files() const;                             // by id
  std::vector<StoredReject> rejects(std::int64_t file_id) const;  // in the order written

  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voyage::store
