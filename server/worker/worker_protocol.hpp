#pragma once
// The framed messages between the supervisor (the server process) and a worker process, over
// one AF_UNIX stream socketpair. A frame is
//
//   u8 type | u32 field count | per field: u64 length, bytes
//
// in host byte order (both ends are the same binary on the same machine). The supervisor sends
// a job and answers the worker's questions; the worker reports progress, asks the cache, and
// ends every job with exactly one of result / problem / cancelled.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aeroresp::server::worker_protocol {

enum class Type : std::uint8_t {
  // supervisor -> worker
  kJob = 'J',        // [request JSON text]
  kGo = 'G',         // answer to kProgress: carry on
  kStop = 'S',       // answer to kProgress: stop (DELETE, or the shutdown grace is over)
  kCacheHit = 'H',   // answer to kCacheFind: [bytes, their checksum], or [] for the held bytes
  kCacheMiss = 'M',  // answer to kCacheFind
  // worker -> supervisor
  kReady = 'R',      // once after start: [pid]
  kProgress = 'P',   // [fraction as text]; waits for kGo / kStop
  kCacheFind = 'F',  // [kind, key material(, checksum of the bytes held)]; waits for kCacheHit / kCacheMiss
  kCacheStore = 'W', // [kind, key material, bytes]; no answer
  kResult = 'D',     // [result JSON text]
  kProblem = 'E',    // [problem JSON text, "retire" or ""]: the worker exits after "retire"
  kCancelled = 'C',  // the job stopped on kStop
  // Every kHeartbeatInterval while a job runs, from a thread of its own: [CPU time of the
  // thread running the job, ns, as u64]. No answer. A worker that sends nothing (stopped, hung)
  // or whose job thread gets no CPU for the supervisor's silence limit is killed.
  kHeartbeat = 'B',
};

inline constexpr std::chrono::milliseconds kHeartbeatInterval{1000};

// A field received into an unlinked temporary file instead of memory: the result of a job, of
// up to --max-result-mb, is never held whole by the supervisor. It can be read again (a write
// to the store that must be retried), and the file goes with the last reference.
class SpooledField {
 public:
  SpooledField(int fd, std::uint64_t size) noexcept : fd_(fd), size_(size) {}
  ~SpooledField();
  SpooledField(const SpooledField&) = delete;
  SpooledField& operator=(const SpooledField&) = delete;

  std::uint64_t size() const noexcept { return size_; }
  // Bytes [offset, offset + n); false past the end or on a read error.
  bool read(std::uint64_t offset, char* out, std::size_t n) const;

 private:
  int fd_;
  std::uint64_t size_;
};

// A result frame's field, or a cache entry's bytes, above this is spooled (TMPDIR, else /tmp) in pieces of this size; when
// no temporary file can be made or written (a full disk) it is read into memory as before.
inline constexpr std::uint64_t kSpoolResultsAbove = std::uint64_t{1} << 20;

struct Frame {
  Frame() = default;
  Frame(Type frame_type, std::vector<std::string> frame_fields) : type(frame_type), fields(std::move(frame_fields)) {}

  Type type{};
  std::vector<std::string> fields;
  // A kResult frame whose field was spooled (fields[0] is then empty), or a kCacheStore frame
  // whose bytes were (fields[2] empty).
  std::shared_ptr<const SpooledField> spooled;
};

// The peer closed the socket or the bytes are not a frame.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A frame larger than this is refused (a result of the largest admitted job is far below).
inline constexpr std::uint64_t kMaxFrameBytes = std::uint64_t{2} << 30;

// Writes the whole frame (retrying on EINTR, MSG_NOSIGNAL: a dead peer is an error, not
// SIGPIPE). Throws ProtocolError when the peer is gone.
void write_frame(int fd, const Frame& frame);

// Reads one frame. With a timeout: nothing when no byte arrived within it (once the first
// byte is there the rest is read to the end). Throws ProtocolError at end of stream.
Frame read_frame(int fd);
std::optional<Frame> read_frame(int fd, std::chrono::milliseconds timeout);

}  // namespace aeroresp::server::worker_protocol
