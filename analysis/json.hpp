#pragma once
// A small hand-written JSON writer (no dependency) and the documents of `thicken analyze --json`:
// per-frame figures (SampleResult) and per-run figures (RunSummary), plus the spectrum.
// Numbers are written in the shortest form that reads back to the same double; NaN and infinities,
// which JSON lacks, become null.
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/results.hpp"
#include "analysis/welch.hpp"

namespace thicken::analysis {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& os) : os_(os) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();
  JsonWriter& newline();  // whitespace between elements, for readable arrays of frames
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }
  static std::string escape(std::string_view s);

 private:
  void separate();
  std::ostream& os_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

void write_json(JsonWriter& w, const KResult& r);
void write_json(JsonWriter& w, const SampleResult& r);
void write_json(JsonWriter& w, const Estimate& e);
void write_json(JsonWriter& w, const KSummary& s);
void write_json(JsonWriter& w, const RunSummary& s);
void write_json(JsonWriter& w, const Spectrum& s);
void write_json(JsonWriter& w, const AnalysisOptions& o);

// {"sources": [...], "options": {...}, "frames": [...], "summary": {...}} and a final newline.
void write_analysis_json(std::ostream& os, std::span<const std::string> sources, const AnalysisOptions& options,
                         std::span<const SampleResult> frames, const RunSummary& summary);

}  // namespace thicken::analysis
