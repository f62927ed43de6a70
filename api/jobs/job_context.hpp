#pragma once
// What a running job may ask of whoever runs it (the CLI or a server worker): to report how far
// it has got — and so learn that it was cancelled — and to reuse expensive intermediate results
// (impulse responses, growth functions) through a content-addressed cache.

#include <cstdint>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace aeroresp::api {

// Thrown from JobContext::progress when the job's owner asked it to stop; the worker that ran
// the job records the cancellation instead of a result.
class JobCancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "job cancelled"; }
};

// A byte store keyed by a canonical description of what the bytes are. `key_material` is the
// whole canonical text (parameters, representation, input, numerics), not a name, so that a
// changed vehicle can never find a stale entry; implementations hash it for the index and keep
// it to rule out collisions.
class ResultCache {
 public:
  virtual ~ResultCache() = default;
  virtual std::optional<std::string> find(std::string_view kind, std::string_view key_material) = 0;
  virtual void store(std::string_view kind, std::string_view key_material, std::string_view bytes) = 0;
};

struct CacheUsage {
  std::int64_t hits = 0;
  std::int64_t misses = 0;
};

class JobContext {
 public:
  // Called with the finished fraction (0..1); returns false when the job should stop.
  using ProgressSink = std::function<bool(double fraction)>;

  JobContext() = default;
  JobContext(ProgressSink sink, ResultCache* cache) : sink_(std::move(sink)), cache_(cache) {}

  // Reports that `fraction` of the job is done (handlers call it as bands, representations,
  // wavelengths or Mach numbers finish). Throws JobCancelled if the owner wants the job stopped.
  void progress(double fraction) {
    if (sink_ && !sink_(fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction))) throw JobCancelled();
  }

  // Looks `key_material` up in the cache (a miss when there is none) and counts the outcome.
  std::optional<std::string> cache_find(std::string_view kind, std::string_view key_material) {
    std::optional<std::string> bytes;
    if (cache_ != nullptr) bytes = cache_->find(kind, key_material);
    if (bytes) ++usage_.hits; else ++usage_.misses;
    return bytes;
  }
  void cache_store(std::string_view kind, std::string_view key_material, std::string_view bytes) {
    if (cache_ != nullptr) cache_->store(kind, key_material, bytes);
  }

  // Whether there is a cache at all: without one (the CLI) a lookup is a miss whatever its key,
  // so callers need not build key material or encode what they would store.
  bool has_cache() const { return cache_ != nullptr; }

  const CacheUsage& cache_usage() const { return usage_; }

 private:
  ProgressSink sink_;
  ResultCache* cache_ = nullptr;
  CacheUsage usage_;
};

}  // namespace aeroresp::api
