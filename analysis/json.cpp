#include "analysis/json.hpp"

#include <fmt/format.h>

#include <cmath>

namespace thicken::analysis {

std::string JsonWriter::escape(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (c < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += ch;  // UTF-8 passes through unchanged
    }
  }
  out += '"';
  return out;
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) os_ << ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  os_ << '{';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  first_.pop_back();
  os_ << '}';
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  separate();
  os_ << '[';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  first_.pop_back();
  os_ << ']';
  return *this;
}
JsonWriter& JsonWriter::key(std::string_view k) {
  separate();
  os_ << escape(k) << ':';
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  separate();
  if (std::isfinite(v))
    os_ << fmt::format("{}", v);  // shortest round-trip form
  else
    os_ << "null";
  return *this;
}
JsonWriter& JsonWriter::value(std::int64_t v) {
  separate();
  os_ << v;
  return *this;
}
JsonWriter& JsonWriter::value(bool v) {
  separate();
  os_ << (v ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::value(std::string_view v) {
  separate();
  os_ << escape(v);
  return *this;
}
JsonWriter& JsonWriter::null() {
  separate();
  os_ << "null";
  return *this;
}
JsonWriter& JsonWriter::newline() {
  os_ << '\n';
  return *this;
}

namespace {

void axes(JsonWriter& w, std::string_view k, const std::array<bool, 3>& a) {
  w.key(k).begin_array().value(a[0]).value(a[1]).value(a[2]).end_array();
}

}  // namespace

void write_json(JsonWriter& w, const KResult& r) {
  w.begin_object();
  w.field("k", r.k);
  w.field("n_kparticles", r.n_kparticles);
  w.field("n_clusters", r.n_clusters);
  w.field("percolating", r.percolating);
  axes(w, "percolating_axes", r.percolating_axes);
  w.field("percolating_slab", r.percolating_slab);
  axes(w, "slab_axes", r.slab_axes);
  w.field("percolating_wrap", r.percolating_wrap);
  axes(w, "wrap_axes", r.wrap_axes);
  w.field("wrap_rank", r.wrap_rank);
  w.field("n_percolating_clusters", r.n_percolating_clusters);
  w.field("n_percolating_particles", r.n_percolating_particles);
  w.field("P", r.P);
  w.field("P_k", r.P_k);
  w.field("S", r.S);
  w.field("S_max", r.S_max);
  w.field("largest", r.largest);
  // histogram as [[size, count], ...]
  w.key("cluster_sizes").begin_array();
  for (const SizeCount& sc : r.cluster_sizes) w.begin_array().value(sc.size).value(sc.count).end_array();
  w.end_array();
  w.key("percolating_sizes").begin_array();
  for (const std::int64_t s : r.percolating_sizes) w.value(s);
  w.end_array();
  w.end_object();
}

void write_json(JsonWriter& w, const SampleResult& r) {
  w.begin_object();
  w.field("strain", r.strain);
  w.field("time", r.time);
  w.field("n_particles", r.n_particles);
  w.field("n_contacts", r.n_contacts);
  w.field("mean_degree", r.mean_degree);
  w.key("kneighbour").begin_array();
  for (const KResult& k : r.kneighbour) write_json(w, k);
  w.end_array();
  if (!r.kcore.empty()) {
    w.key("kcore").begin_array();
    for (const KResult& k : r.kcore) write_json(w, k);
    w.end_array();
  }
  w.end_object();
}

void write_json(JsonWriter& w, const Estimate& e) {
  w.begin_object();
  w.field("mean", e.mean).field("error", e.error).field("n", e.n).field("block", e.block);
  w.field("method", std::string_view(e.method));
  w.end_object();
}

void write_json(JsonWriter& w, const KSummary& s) {
  w.begin_object();
  w.field("k", s.k);
  s.for_each_estimate([&](const char* name, const Estimate& e) {
    w.key(name);
    write_json(w, e);
  });
  w.end_object();
}

void write_json(JsonWriter& w, const RunSummary& s) {
  w.begin_object();
  w.field("strain_min", s.strain_min);
  w.field("n_samples", s.n_samples);
  w.field("criterion", std::string_view(s.criterion));
  w.key("kneighbour").begin_array();
  for (const KSummary& k : s.kneighbour) write_json(w, k);
  w.end_array();
  if (!s.kcore.empty()) {
    w.key("kcore").begin_array();
    for (const KSummary& k : s.kcore) write_json(w, k);
    w.end_array();
  }
  w.end_object();
}

void write_json(JsonWriter& w, const Spectrum& s) {
  w.begin_object();
  w.field("fs", s.fs).field("segment", s.segment).field("overlap", s.overlap);
  w.field("n_segments", s.n_segments);
  w.field("window", std::string_view(s.window)).field("detrend", std::string_view(s.detrend));
  w.field("scaling", std::string_view(s.scaling));
  w.key("frequency").begin_array();
  for (const double f : s.frequency) w.value(f);
  w.end_array();
  w.key("psd").begin_array();
  for (const double p : s.psd) w.value(p);
  w.end_array();
  w.end_object();
}

void write_json(JsonWriter& w, const AnalysisOptions& o) {
  w.begin_object();
  w.key("k").begin_array();
  for (const int k : o.k) w.value(k);
  w.end_array();
  w.field("slab_width", o.slab_width);
  w.field("criterion", to_string(o.criterion));
  w.field("kcore", o.kcore);
  w.end_object();
}

void write_analysis_json(std::ostream& os, std::span<const std::string> sources, const AnalysisOptions& options,
                         std::span<const SampleResult> frames, const RunSummary& summary) {
  JsonWriter w(os);
  w.begin_object();
  w.key("sources").begin_array();
  for (const std::string& s : sources) w.value(std::string_view(s));
  w.end_array();
  w.key("options");
  write_json(w, options);
  w.key("frames").begin_array();
  for (const SampleResult& f : frames) {
    w.newline();
    write_json(w, f);
  }
  w.end_array().newline();
  w.key("summary");
  write_json(w, summary);
  w.end_object().newline();
}

}  // namespace thicken::analysis
