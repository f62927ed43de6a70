#include "server/worker/worker_protocol.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace aeroresp::server::worker_protocol {

namespace {

void append_raw(std::string& out, const void* bytes, std::size_t n) {
  out.append(static_cast<const char*>(bytes), n);
}

void send_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      throw ProtocolError(std::string("worker socket: send: ") + std::strerror(errno));
    }
    data += sent;
    n -= static_cast<std::size_t>(sent);
  }
}

void receive_all(int fd, char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t got = ::recv(fd, data, n, 0);
    if (got == 0) throw ProtocolError("worker socket: end of stream");
    if (got < 0) {
      if (errno == EINTR) continue;
      throw ProtocolError(std::string("worker socket: recv: ") + std::strerror(errno));
    }
    data += got;
    n -= static_cast<std::size_t>(got);
  }
}

template <typename T>
T receive_value(int fd) {
  T value{};
  receive_all(fd, reinterpret_cast<char*>(&value), sizeof value);
  return value;
}

// An unlinked temporary file for a spooled field; -1 when none can be made.
int open_spool_file() {
  const char* dir = std::getenv("TMPDIR");
  const std::string where = dir != nullptr && *dir != '\0' ? dir : "/tmp";
#ifdef O_TMPFILE
  const int fd = ::open(where.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
#endif
  std::string path = where + "/aeroresp-result-XXXXXX";
  const int named = ::mkostemp(path.data(), O_CLOEXEC);
  if (named >= 0) ::unlink(path.c_str());
  return named;
}

bool write_spool(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t written = ::write(fd, data, n);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    n -= static_cast<std::size_t>(written);
  }
  return true;
}

// Receives a field of `length` bytes into a temporary file, 256 KiB at a time. Nothing when no
// file could be made or written: then `field` holds the bytes (those already spooled are read
// back) and the rest is received into it.
std::shared_ptr<const SpooledField> receive_spooled(int fd, std::uint64_t length, std::string& field) {
  const int file = open_spool_file();
  if (file < 0) return nullptr;
  auto spooled = std::make_shared<const SpooledField>(file, length);
  constexpr std::size_t kPiece = std::size_t{256} << 10;
  std::string piece(kPiece, '\0');
  std::uint64_t done = 0;
  while (done < length) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kPiece, length - done));
    receive_all(fd, piece.data(), n);
    if (!write_spool(file, piece.data(), n)) {
      field.resize(static_cast<std::size_t>(length));
      if (done > 0 && !spooled->read(0, field.data(), static_cast<std::size_t>(done))) {
        throw ProtocolError("worker socket: a spooled result could not be read back");
      }
      std::copy(piece.data(), piece.data() + n, field.data() + done);
      done += n;
      receive_all(fd, field.data() + done, static_cast<std::size_t>(length - done));
      return nullptr;
    }
    done += n;
  }
  return spooled;
}

}  // namespace

SpooledField::~SpooledField() {
  if (fd_ >= 0) ::close(fd_);
}

bool SpooledField::read(std::uint64_t offset, char* out, std::size_t n) const {
  if (offset > size_ || n > size_ - offset) return false;
  while (n > 0) {
    const ssize_t got = ::pread(fd_, out, n, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    offset += static_cast<std::uint64_t>(got);
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

void write_frame(int fd, const Frame& frame) {
  // Header and small fields in one send; big fields (results, cache entries) straight from
  // their strings so they are not copied.
  std::string head;
  const auto type = static_cast<std::uint8_t>(frame.type);
  const auto count = static_cast<std::uint32_t>(frame.fields.size());
  append_raw(head, &type, sizeof type);
  append_raw(head, &count, sizeof count);
  for (const std::string& field : frame.fields) {
    const auto length = static_cast<std::uint64_t>(field.size());
    append_raw(head, &length, sizeof length);
    if (field.size() <= 4096) {
      head += field;
    } else {
      send_all(fd, head.data(), head.size());
      head.clear();
      send_all(fd, field.data(), field.size());
    }
  }
  if (!head.empty()) send_all(fd, head.data(), head.size());
}

Frame read_frame(int fd) {
  Frame frame;
  frame.type = static_cast<Type>(receive_value<std::uint8_t>(fd));
  const auto count = receive_value<std::uint32_t>(fd);
  if (count > 16) throw ProtocolError("worker socket: frame with " + std::to_string(count) + " fields");
  std::uint64_t total = 0;
  frame.fields.resize(count);
  for (std::size_t index = 0; index < frame.fields.size(); ++index) {
    std::string& field = frame.fields[index];
    const auto length = receive_value<std::uint64_t>(fd);
    total += length;
    if (length > kMaxFrameBytes || total > kMaxFrameBytes) {
      throw ProtocolError("worker socket: frame of more than " + std::to_string(kMaxFrameBytes) + " bytes");
    }
    const bool bulk = (frame.type == Type::kResult && count == 1) ||
                      (frame.type == Type::kCacheStore && count == 3 && index == 2);
    if (bulk && length > kSpoolResultsAbove) {
      frame.spooled = receive_spooled(fd, length, field);
      continue;
    }
    field.resize(static_cast<std::size_t>(length));
    receive_all(fd, field.data(), field.size());
  }
  return frame;
}

std::optional<Frame> read_frame(int fd, std::chrono::milliseconds timeout) {
  pollfd p{fd, POLLIN, 0};
  while (true) {
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, timeout.count())));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw ProtocolError(std::string("worker socket: poll: ") + std::strerror(errno));
    if (ready == 0) return std::nullopt;
    return read_frame(fd);  // POLLHUP/POLLERR: the read reports the end of the stream
  }
}

}  // namespace aeroresp::server::worker_protocol
