#pragma once
// One server per database: an exclusive lock held for the life of the process, so a
// second aeroresp-server started on the same SQLite file exits with a clear error instead of
// re-queuing (and running again) the jobs the first one is running.
//
// The lock is flock(LOCK_EX | LOCK_NB) on "<database>.lock" next to the database, which holds
// the owner's pid. A sidecar file rather than the database itself: SQLite's own POSIX locks on
// the database are dropped when any descriptor of that file is closed in the process. Only when
// the directory cannot take a new file (read-only) is the database file itself flocked (flock
// and POSIX locks do not interact on Linux). The descriptor is close-on-exec, so worker
// processes never hold it. The PostgreSQL store, which has no file, needs its own node identity.

#include <stdexcept>
#include <string>

namespace aeroresp::server {

class DatabaseLockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DatabaseLock {
 public:
  // Takes the lock or throws DatabaseLockError naming the database, the lock file and, when it
  // can be read, the pid of the process holding it.
  explicit DatabaseLock(const std::string& database_path);
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  // The file that is locked ("" when neither it nor the database could be opened: then the
  // store cannot open the database either and says why).
  const std::string& locked_file() const noexcept { return locked_file_; }

 private:
  int fd_ = -1;
  std::string locked_file_;
};

}  // namespace aeroresp::server
