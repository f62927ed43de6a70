#include "api/jobs/lifting_surface/lifting_surface_tables.hpp"

#include "api/outputs/deferred_result.hpp"

namespace aeroresp::api::csv {

// lifting_surface: the span load, Q_ij(k) one row per (k, i, j), the convergence levels and the
// pressure jumps one row per box of the plotted strips.
std::vector<Table> lifting_surface_tables(const json& result) {
  std::vector<Table> tables;
  tables.push_back({"span_load", [&result](CsvWriter& w) {
    const json& rows = member(result, "span_load");
    const std::vector<std::string> columns = columns_of(rows, {"y_m", "chord_m", "ccl_per_rad", "cl_per_rad"});
    std::vector<std::string> header;
    for (const std::string& c : columns) header.push_back(field_header(result, c));
    w.header(header);
    write_objects(w, rows, columns);
  }});
  tables.push_back({"generalized_forces", [&result](CsvWriter& w) {
    w.header({"reduced_frequency", "force_mode", "motion_mode", "Q_real [m^2]", "Q_imag [m^2]"});
    const json& names = member(result, "modes");
    for (const json& q : elements_of(member(result, "generalized_forces"))) {
      const json& re = member(q, "Q_real");
      const json& im = member(q, "Q_imag");
      for (std::size_t i = 0; i < re.size(); ++i) {
        json re_storage, im_storage;  // rows left in a large stored result
        const json& re_row = whole_array(re.at(i), re_storage);
        const json& im_row = whole_array(im.at(i), im_storage);
        for (std::size_t j = 0; j < re_row.size(); ++j) {
          w.cell(q.value("reduced_frequency", json()));
          w.cell(i < names.size() ? names.at(i) : json(i));
          w.cell(j < names.size() ? names.at(j) : json(j));
          w.cell(re_row.at(j));
          w.cell(im_row.at(j));
          w.end_row();
        }
      }
    }
  }});
  tables.push_back({"convergence", [&result](CsvWriter& w) {
    w.header({"spanwise_boxes", "cl_alpha_per_rad", "cm_alpha_per_rad", "center_of_pressure [m]"});
    const json& c = member(result, "convergence");
    for (const json& level : elements_of(member(c, "levels"))) {
      for (const char* key : {"spanwise_boxes", "cl_alpha_per_rad", "cm_alpha_per_rad", "center_of_pressure_m"}) w.cell(member(level, key));
      w.end_row();
    }
    const json& e = member(c, "extrapolated");
    if (e.is_object()) {
      w.field("extrapolated");
      for (const char* key : {"cl_alpha_per_rad", "cm_alpha_per_rad", "center_of_pressure_m"}) w.cell(member(e, key));
      w.end_row();
    }
  }});
  tables.push_back({"pressure_jump", [&result](CsvWriter& w) {
    w.header({"reduced_frequency", "motion", "y [m]", "x [m]", "dcp_real", "dcp_imag"});
    for (const json& p : elements_of(member(result, "pressure_jump"))) {
      for (const json& strip : elements_of(member(p, "strips"))) {
        json x_storage, real_storage, imag_storage;  // arrays left in a large stored result
        const json& x = whole_array(member(strip, "x_m"), x_storage);
        const json& dcp_real = whole_array(member(strip, "dcp_real"), real_storage);
        const json& dcp_imag = whole_array(member(strip, "dcp_imag"), imag_storage);
        for (std::size_t i = 0; i < x.size(); ++i) {
          w.cell(p.value("reduced_frequency", json()));
          w.cell(p.value("motion", json()));
          w.cell(member(strip, "y_m"));
          w.cell(x.at(i));
          w.cell(dcp_real.at(i));
          w.cell(dcp_imag.at(i));
          w.end_row();
        }
      }
    }
  }});
  return tables;
}

}  // namespace aeroresp::api::csv
