#pragma once
// JSON of the matrices results carry (state-space F and G, generalized forces Q and A).

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace aeroresp::api {

// [[m(0,0), m(0,1), ...], [m(1,0), ...], ...]: one array per row.
inline nlohmann::json matrix_rows_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace aeroresp::api
