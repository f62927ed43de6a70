#include "server/store/sqlite/database_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace aeroresp::server {

pid_t flock_holder(dev_t device, ino_t inode) {
  // Lines like "1: FLOCK  ADVISORY  WRITE 4242 08:01:1234567 0 EOF" (maj:min:inode in hex:hex:dec).
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, type, advisory, mode, pid_text, id;
    if (!(fields >> number >> type)) continue;
    if (type == "->") {  // a waiter: "1: -> FLOCK ..."
      continue;
    }
    if (!(fields >> advisory >> mode >> pid_text >> id) || type != "FLOCK") continue;
    unsigned major_number = 0, minor_number = 0;
    unsigned long long inode_number = 0;
    if (std::sscanf(id.c_str(), "%x:%x:%llu", &major_number, &minor_number, &inode_number) != 3) continue;
    if (makedev(major_number, minor_number) == device && inode_number == static_cast<unsigned long long>(inode)) {
      return static_cast<pid_t>(std::strtol(pid_text.c_str(), nullptr, 10));
    }
  }
  return 0;
}

DatabaseLock::DatabaseLock(const std::string& database_path) {
  int fd = ::open(database_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0 && (errno == EROFS || errno == EACCES || errno == EPERM)) {
    fd = ::open(database_path.c_str(), O_RDONLY | O_CLOEXEC);  // a read-only directory or file
  }
  if (fd < 0) return;  // nothing to lock: the store's open reports the problem with the file
  struct stat identity {};
  if (::fstat(fd, &identity) != 0) {
    const int error = errno;
    ::close(fd);
    throw DatabaseLockError("cannot stat the database " + database_path + ": " + std::strerror(error));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) {
      const pid_t holder = flock_holder(identity.st_dev, identity.st_ino);
      std::string name;
      if (holder > 0) name = " (pid " + std::to_string(holder) + ")";
      throw DatabaseLockError("the database " + database_path + " (device " + std::to_string(major(identity.st_dev)) +
                              ":" + std::to_string(minor(identity.st_dev)) + ", inode " +
                              std::to_string(identity.st_ino) + ") is in use by another aeroresp-server" + name +
                              ", whatever path or link it was opened by. One server per database file: stop the "
                              "other one or use another --db");
    }
    throw DatabaseLockError("cannot lock the database " + database_path + ": " + std::strerror(error));
  }
  fd_ = fd;
  locked_file_ = database_path;
  device_ = identity.st_dev;
  inode_ = identity.st_ino;
}

DatabaseLock::~DatabaseLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock (after the store has closed: see the header)
}

}  // namespace aeroresp::server
