#include "optim/recorder.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstdint>

#include "core/content_hash.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace bladesail::optim {

namespace {

// "blds": PRAGMA application_id of a bladesail record, so that another
// program's SQLite file is refused instead of being written into.
constexpr std::int32_t kApplicationId = 0x626c6473;
constexpr std::int64_t kFormatVersion = 1;  // PRAGMA user_version

std::string reason(sqlite3* db, int code) {
  std::string why = db ? sqlite3_errmsg(db) : sqlite3_errstr(code);
  if ((code & 0xff) == SQLITE_BUSY) why += " (another bladesail run is using this record)";
  return why;
}

/// A prepared statement; every failure throws OutputError naming the file.
class Statement {
 public:
  Statement(sqlite3* db, const std::filesystem::path& file, const char* sql)
      : db_(db), file_(file) {
    const int rc = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) fail("cannot read", rc);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& text) {
    check(sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT),
          "cannot write");
  }
  void bind(int i, double v) { check(sqlite3_bind_double(stmt_, i, v), "cannot write"); }
  /// True while a row is available; false when done.
  bool step(const char* what) {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail(what, rc);
    return false;
  }
  std::string text(int column) const {
    const unsigned char* t = sqlite3_column_text(stmt_, column);
    return t ? std::string(reinterpret_cast<const char*>(t),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
             : std::string();
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }

 private:
  void check(int rc, const char* what) {
    if (rc != SQLITE_OK) fail(what, rc);
  }
  [[noreturn]] void fail(const char* what, int rc) {
    throw OutputError(std::string(what) + " the evaluation record " + file_.string() + ": " +
                      reason(db_, rc));
  }
  sqlite3* db_;
  const std::filesystem::path& file_;
  sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const std::filesystem::path& file, const char* sql, const char* what) {
  Statement s(db, file, sql);
  while (s.step(what)) {
  }
}

std::int64_t pragma_integer(sqlite3* db, const std::filesystem::path& file, const char* sql) {
  Statement s(db, file, sql);
  if (!s.step("cannot read")) return 0;
  return s.integer(0);
}

/// A new file gets its tables; an existing one must be a record of ours.
void check_or_create_schema(sqlite3* db, const std::filesystem::path& file) {
  const std::int64_t id = pragma_integer(db, file, "PRAGMA application_id");
  const std::int64_t tables = pragma_integer(db, file, "SELECT count(*) FROM sqlite_master");
  if (id == 0 && tables == 0) {
    exec(db, file, "BEGIN IMMEDIATE", "cannot lock");
    const std::string set_id = "PRAGMA application_id = " + std::to_string(kApplicationId);
    exec(db, file, set_id.c_str(), "cannot write");
    const std::string set_version = "PRAGMA user_version = " + std::to_string(kFormatVersion);
    exec(db, file, set_version.c_str(), "cannot write");
    exec(db, file,
         "CREATE TABLE evaluations ("
         " key TEXT PRIMARY KEY NOT NULL,"
         " status TEXT NOT NULL CHECK (status IN ('completed', 'failed')),"
         " failure TEXT NOT NULL,"
         " payload TEXT NOT NULL,"
         " wall_time_s REAL NOT NULL,"
         " program_version TEXT NOT NULL,"
         " recorded_utc TEXT NOT NULL)",
         "cannot write");
    exec(db, file, "COMMIT", "cannot write");
    return;
  }
  if (id != kApplicationId) {
    throw OutputError(file.string() +
                      ": not a bladesail evaluation record (a SQLite file of another program); "
                      "move it away or choose another --out folder");
  }
  const std::int64_t version = pragma_integer(db, file, "PRAGMA user_version");
  if (version != kFormatVersion) {
    throw OutputError(file.string() + ": evaluation record format " + std::to_string(version) +
                      ", this program reads format " + std::to_string(kFormatVersion));
  }
  // Takes the exclusive lock now (kept until close, locking_mode=EXCLUSIVE),
  // so a second process is refused at open rather than at its first write.
  exec(db, file, "BEGIN EXCLUSIVE", "cannot lock");
  exec(db, file, "COMMIT", "cannot lock");
}

const char* status_text(EvaluationStatus s) {
  return s == EvaluationStatus::kCompleted ? "completed" : "failed";
}

}  // namespace

std::string evaluation_key(const nlohmann::json& inputs) {
  const nlohmann::json doc{{"bladesail_version", program_version()}, {"inputs", inputs}};
  return content_hash(doc.dump());
}

EvaluationRecorder::EvaluationRecorder(const std::filesystem::path& file) : file_(file) {
  const int rc =
      sqlite3_open_v2(file.c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
  try {
    if (rc != SQLITE_OK) {
      throw OutputError("cannot open the evaluation record " + file.string() + ": " +
                        reason(db_, rc));
    }
    sqlite3_extended_result_codes(db_, 1);
    exec(db_, file_, "PRAGMA locking_mode = EXCLUSIVE", "cannot open");
    {
      Statement s(db_, file_, "PRAGMA journal_mode = WAL");
      if (!s.step("cannot open") || s.text(0) != "wal") {
        throw OutputError("cannot open the evaluation record " + file.string() +
                          ": the WAL journal could not be enabled");
      }
    }
    exec(db_, file_, "PRAGMA synchronous = FULL", "cannot open");
    check_or_create_schema(db_, file_);
  } catch (...) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw;
  }
}

EvaluationRecorder::~EvaluationRecorder() { sqlite3_close_v2(db_); }

void EvaluationRecorder::record(const RecordedEvaluation& e) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, file_,
              "INSERT OR REPLACE INTO evaluations (key, status, failure, payload, wall_time_s, "
              "program_version, recorded_utc) VALUES (?1, ?2, ?3, ?4, ?5, ?6, "
              "strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
  s.bind(1, e.key);
  s.bind(2, std::string(status_text(e.status)));
  s.bind(3, e.failure);
  s.bind(4, e.payload.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  s.bind(5, std::isfinite(e.wall_time_s) ? e.wall_time_s : 0.0);
  s.bind(6, std::string(program_version()));
  s.step("cannot write to");
}

std::optional<RecordedEvaluation> EvaluationRecorder::lookup(const std::string& key) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, file_,
              "SELECT status, failure, payload, wall_time_s FROM evaluations WHERE key = ?1");
  s.bind(1, key);
  if (!s.step("cannot read")) return std::nullopt;
  RecordedEvaluation e;
  e.key = key;
  const std::string status = s.text(0);
  e.status = status == "failed" ? EvaluationStatus::kFailed : EvaluationStatus::kCompleted;
  e.failure = s.text(1);
  e.payload = nlohmann::json::parse(s.text(2), nullptr, false);
  e.wall_time_s = s.real(3);
  if ((status != "completed" && status != "failed") || e.payload.is_discarded()) {
    throw OutputError(file_.string() + ": the evaluation recorded under " + key +
                      " is corrupt (bad status or payload); move the file away to start over");
  }
  return e;
}

std::size_t EvaluationRecorder::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<std::size_t>(pragma_integer(db_, file_, "SELECT count(*) FROM evaluations"));
}

}  // namespace bladesail::optim
