#include "tests/support/catalog_fixtures.hpp"

#include <stdexcept>
#include <string>

#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"

namespace aeroresp::testing {

std::shared_ptr<const vehicle::Vehicle> catalog_vehicle(std::string_view name) {
  auto v = api::catalog_vehicle(name);
  if (!v) throw std::invalid_argument("no catalog vehicle '" + std::string(name) + "'");
  return v;
}

std::shared_ptr<const wind::WindProfile> catalog_wind(std::string_view name) {
  auto w = api::catalog_wind(name);
  if (!w) throw std::invalid_argument("no catalog wind '" + std::string(name) + "'");
  return w;
}

}  // namespace aeroresp::testing
