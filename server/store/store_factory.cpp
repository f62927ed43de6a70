// open_job_store: the backend a --store location names.

#include <memory>
#include <string>

#include "server/store/job_store.hpp"
#include "server/store/postgresql/pg_job_store.hpp"
#include "server/store/sqlite/sqlite_job_store.hpp"

namespace aeroresp::server {

bool is_postgresql_location(const std::string& location) {
  return location.rfind("postgresql://", 0) == 0 || location.rfind("postgres://", 0) == 0;
}

std::unique_ptr<JobStore> open_job_store(const std::string& location, const StoreOptions& options) {
  if (is_postgresql_location(location)) return std::make_unique<PgJobStore>(location, options);
  const std::string path = location.rfind("sqlite:", 0) == 0 ? location.substr(7) : location;
  return std::make_unique<SqliteJobStore>(path, options);
}

}  // namespace aeroresp::server
