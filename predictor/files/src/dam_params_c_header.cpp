#include "suffusion/element_files/dam_params_c_header.hpp"

#include <cctype>
#include <cmath>

#include "dam_params_fields.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {

namespace {

using dam_fields::Field;

using dam_fields::exact_number;

std::string entry(const std::string& designator, const std::string& value) {
  return "    ." + designator + " = " + value + ",\n";
}

template <class Owner, std::size_t N>
std::string entries(const std::string& prefix, const Field<Owner> (&fields)[N], const Owner& owner) {
  std::string text;
  for (const Field<Owner>& f : fields) text += entry(prefix + f.c_field, exact_number(owner.*f.member));
  return text;
}

std::string params_initialiser(const DamModelParams& m) {
  const DamSoilParams& soil = m.soil;
  std::string text = entries("", dam_fields::soil, soil);
  text += entry("permeability_law", soil.permeability.law == PermeabilityLaw::porosity
                                        ? "SUFFUSION_PERMEABILITY_POROSITY"
                                        : "SUFFUSION_PERMEABILITY_FINES_CONTENT");
  text += entries("", dam_fields::permeability, soil.permeability);
  text += entries("", dam_fields::erosion, soil.erosion);
  // The table's C fields are those of suffusion_soil_params under `soil.`.
  for (const CriticalStateParameterEntry& p : critical_state_parameters) {
    text += entry(p.c_field, exact_number(soil.critical_state.*p.member));
  }
  text += entry("suffusion_strains", soil.suffusion_strains ? "1" : "0");
  text += entry("cell_count", std::to_string(m.cell_count));
  for (int i = 0; i < m.cell_count; ++i) {
    text += entries("cells[" + std::to_string(i) + "].", dam_fields::cells, m.cells[i]);
  }
  text += entry("point_count", std::to_string(m.point_count));
  for (int j = 0; j < m.point_count; ++j) {
    const std::string point = "points[" + std::to_string(j) + "].";
    text += entries(point, dam_fields::points, m.points[j]);
    for (const Field<DamPointParams, dam_fields::Weights>& w : dam_fields::weights) {
      for (int i = 0; i < m.cell_count; ++i) {
        text += entry(point + w.c_field + "[" + std::to_string(i) + "]", exact_number((m.points[j].*w.member)[i]));
      }
    }
    text += entry(point + "fines_cell", std::to_string(m.points[j].fines_cell));
  }
  return text + entries("", dam_fields::model, m);
}

}  // namespace

std::string dam_params_c_name(const std::string& set_name) {
  std::string name = "suffusion_dam_params_" + set_name;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::string dam_params_c_header(const DamParamsFile& file) {
  const std::string params = dam_params_c_name(file.name);
  const std::string suffix = params.substr(std::string("suffusion_dam_params_").size());
  std::string guard = "SUFFUSION_DAM_PARAMS_" + suffix + "_H";
  for (char& c : guard) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string text = "/* The dam parameter set \"" + file.name +
                     "\" for suffusion/dam.h, written by `suffusion export --c-header`\n"
                     " * from its dam_params file; generated, do not edit. */\n"
                     "#ifndef " + guard + "\n#define " + guard + "\n\n#include <suffusion/dam.h>\n\n";
  if (!file.point_names.empty()) {
    text += "static const char* const suffusion_dam_point_names_" + suffix + "[] = {";
    for (std::size_t j = 0; j < file.point_names.size(); ++j) text += (j > 0 ? ", \"" : "\"") + file.point_names[j] + "\"";
    text += "};\n\n";
  }
  text += "static const suffusion_dam_params " + params + " = {\n" + params_initialiser(file.model) + "};\n\n";
  text += "static const suffusion_dam_settings suffusion_dam_settings_" + suffix + " = {\n" +
          entries("", dam_fields::settings, file.settings) + "};\n\n#endif\n";
  return text;
}

}  // namespace suffusion
