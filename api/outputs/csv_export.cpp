#include "api/outputs/csv_export.hpp"

#include "api/outputs/csv_writer.hpp"
#include "api/jobs/job_kinds.hpp"

namespace aeroresp::api {
namespace {

std::vector<csv::Table> tables_of(const nlohmann::json& result) {
  if (!result.is_object()) return {};
  const auto it = result.find("kind");
  if (it == result.end() || !it->is_string()) return {};
  const JobKind* kind = find_job_kind(it->get<std::string>());
  if (kind == nullptr || kind->tables == nullptr) return {};
  return kind->tables(result);
}

}  // namespace

std::vector<std::string> csv_tables(const nlohmann::json& result) {
  std::vector<std::string> names;
  for (const csv::Table& t : tables_of(result)) names.push_back(t.name);
  return names;
}

std::optional<std::string> render_csv(const nlohmann::json& result, std::string_view table) {
  for (const csv::Table& t : tables_of(result)) {
    if (t.name != table) continue;
    csv::CsvWriter writer;
    t.write(writer);
    return writer.take();
  }
  return std::nullopt;
}

bool write_csv(const nlohmann::json& result, std::string_view table, const csv::CsvWriter::Sink& sink) {
  for (const csv::Table& t : tables_of(result)) {
    if (t.name != table) continue;
    csv::CsvWriter writer(sink);
    t.write(writer);
    const std::string rest = writer.take();
    if (!rest.empty()) sink(rest);
    return true;
  }
  return false;
}

}  // namespace aeroresp::api
