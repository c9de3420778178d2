// Traceable results: the "provenance" block of metrics.json and shol.json,
// enough to re-run a result exactly and to tell whether an input changed.
//
//   {"program": "bladesail", "version": "0.1.0",
//    "date_utc": "2026-12-17T21:40:05Z",      (when the inputs were read)
//    "inputs": [{"path": "/abs/case.json", "xxh3_128": "<32 hex digits>"}, ...],
//    "completed": {"case": {...}, "rotor": {...}, "airfoil": {...}}}
//
// "inputs" lists every file read for the result, in the order read (the
// case or SHOL file first, then the rotor, the airfoil descriptor and tables,
// profile, airwake and spectrum tables), each once; "completed" holds the
// JSON documents with every default filled in, as the run used them.
// Nothing is collected globally: each loader returns its files with what it
// built (SourceFile lists on Rotor, Airfoil, Operation, EnvironmentSpec).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_file.hpp"

namespace bladesail::analysis {

struct Provenance {
  std::string date_utc;  ///< ISO 8601, seconds, "Z".
  std::vector<SourceFile> inputs;
  nlohmann::json completed = nlohmann::json::object();
};

/// `when` as "YYYY-MM-DDThh:mm:ssZ".
std::string iso8601_utc(std::chrono::system_clock::time_point when);

/// The provenance block (program, version, date_utc, inputs, completed).
nlohmann::json provenance_json(const Provenance& p);

}  // namespace bladesail::analysis
