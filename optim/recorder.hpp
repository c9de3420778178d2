// The evaluation recorder: a SQLite file holding one row per finished
// evaluation (a SHOL transient today, a study's (design point, case) pair
// later), so that an interrupted or repeated sweep never computes the same
// evaluation twice (`bladesail shol --resume`, `bladesail study --resume`).
//
// Conventions:
//  * A row is keyed by evaluation_key(inputs): the XXH3-128 content hash
//    (core/content_hash.hpp) of the canonical JSON text (nlohmann's dump():
//    object keys sorted, no white space, numbers in their shortest round-trip
//    form) of {"bladesail_version": program_version(), "inputs": inputs},
//    where `inputs` holds every completed document the evaluation depends on
//    (rotor, case, solver settings, file hashes). Other inputs or another
//    program version give another key: a record never matches a run it was
//    not made for.
//  * Each row stores the status ("completed" or "failed"), the failure reason
//    (empty when completed), a JSON payload (the metrics, as the caller
//    defines them), the wall time and the date it was recorded.
//  * record() writes one row in its own transaction as soon as the evaluation
//    finishes. The journal is WAL with synchronous=FULL: a committed row
//    survives the process being killed (SIGKILL) and also a power loss or an
//    operating-system crash, because the WAL is fsync'ed at every commit; the
//    cost (one fsync per evaluation) is negligible beside an evaluation that
//    takes seconds. A row being written when the process dies is rolled back
//    by SQLite on the next open: the file is never half-written.
//  * The file is locked exclusively while a recorder has it open: a second
//    process recording into the same folder is refused (two runs never mix).
//  * Thread-safe: one connection guarded by a mutex; record() and lookup()
//    may be called from any thread.
//  * Every error (cannot open or create, not a bladesail record, corrupt,
//    disk full, locked by another process) throws OutputError naming the file
//    and SQLite's reason; nothing is ignored.
#pragma once

#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace bladesail::optim {

enum class EvaluationStatus { kCompleted, kFailed };

/// One finished evaluation as stored.
struct RecordedEvaluation {
  std::string key;  ///< evaluation_key() of its inputs.
  EvaluationStatus status = EvaluationStatus::kCompleted;
  std::string failure;     ///< Why it failed; empty when completed.
  nlohmann::json payload;  ///< The results (any JSON value).
  double wall_time_s = 0.0;
};

/// The content hash of `inputs` and the program version (see above): 32 hex digits.
std::string evaluation_key(const nlohmann::json& inputs);

class EvaluationRecorder {
 public:
  /// Opens `file`, creating it (and its tables) if missing; throws OutputError.
  explicit EvaluationRecorder(const std::filesystem::path& file);
  ~EvaluationRecorder();
  EvaluationRecorder(const EvaluationRecorder&) = delete;
  EvaluationRecorder& operator=(const EvaluationRecorder&) = delete;

  /// Stores `e` in its own transaction (replacing a row of the same key).
  void record(const RecordedEvaluation& e);
  /// The evaluation stored under `key`, if any.
  std::optional<RecordedEvaluation> lookup(const std::string& key) const;
  /// How many evaluations are stored.
  std::size_t size() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace bladesail::optim
