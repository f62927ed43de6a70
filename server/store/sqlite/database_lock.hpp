#pragma once
// One server per database file: an exclusive lock held for the life of the process, so a
// second aeroresp-server started on the same SQLite file -- by the same path, a symlink, a
// hardlink or any other name -- exits with a clear error before it opens the store, instead of
// re-queuing (and running again) the jobs the first one is running.
//
// The lock is flock(LOCK_EX | LOCK_NB) on the database file itself, so it belongs to the file's
// identity (its inode), not to a name: every path that reaches the file meets it, and there is
// no sidecar file whose deletion would lift it. flock and SQLite's own POSIX (fcntl) locks do
// not interact on Linux. Because closing any descriptor of a file drops the process's POSIX
// locks on it, the lock's descriptor stays open until after the store has closed (the lock
// must outlive the store). The descriptor is close-on-exec, so worker processes never hold it.
// The PostgreSQL store, which has no file, tells its nodes apart by node identity instead.

#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace aeroresp::server {

class DatabaseLockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DatabaseLock {
 public:
  // Creates the file when missing (SQLite takes an empty file as a new database), takes the
  // lock or throws DatabaseLockError naming the database, its identity and, when /proc/locks
  // tells, the pid of the process that holds it.
  explicit DatabaseLock(const std::string& database_path);
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  // The file that is locked ("" when it could not be opened: then the store cannot open the
  // database either and says why).
  const std::string& locked_file() const noexcept { return locked_file_; }
  // The identity of the locked file (device and inode), 0 when nothing is locked.
  dev_t device() const noexcept { return device_; }
  ino_t inode() const noexcept { return inode_; }

 private:
  int fd_ = -1;
  std::string locked_file_;
  dev_t device_ = 0;
  ino_t inode_ = 0;
};

// The pid of a process holding a flock on the file (device, inode), per /proc/locks; 0 if none
// is found.
pid_t flock_holder(dev_t device, ino_t inode);

}  // namespace aeroresp::server
