#include "suffusion/element_files/dam_params_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "dam_params_fields.hpp"
#include "suffusion/common/atomic_file.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {

namespace {

using dam_fields::Field;

// "cells.area" -> "area"; a top-level key ("name") as it is.
const char* name_in_table(const char* key) {
  const char* dot = std::strchr(key, '.');
  return dot == nullptr ? key : dot + 1;
}

using dam_fields::exact_number;

std::string list(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k > 0 ? ", " : "") + exact_number(values[k]);
  return text + "]";
}

// A TOML basic string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string line(const char* key, const std::string& value, const char* unit = "-") {
  return std::string(name_in_table(key)) + " = " + value + (std::strcmp(unit, "-") == 0 ? "" : std::string("  # ") + unit) +
         "\n";
}

template <class Owner, std::size_t N>
void read_fields(const config::SceneTable& t, const Field<Owner> (&fields)[N], Owner& owner) {
  for (const Field<Owner>& f : fields) owner.*f.member = t.real(f.key);
}

template <class Owner, std::size_t N>
std::string field_lines(const Field<Owner> (&fields)[N], const Owner& owner) {
  std::string text;
  for (const Field<Owner>& f : fields) text += line(f.key, exact_number(owner.*f.member), f.unit);
  return text;
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : " ") + name;
  return text;
}

// Names become series names and TOML words: refused here rather than written unreadable.
void require_name(const std::string& what, const std::string& name) {
  if (!config::is_file_name(name) || name.find('.') != std::string::npos) {
    throw std::invalid_argument("dam parameter file: " + what + " '" + printable(name) +
                                "'; accepted: 1 to 64 letters, digits, '_' and '-'");
  }
}

std::string cell_tables(const DamModelParams& m) {
  std::string text = "[cells]\n";
  for (const Field<DamCellParams>& f : dam_fields::cells) {
    std::vector<double> values;
    for (int i = 0; i < m.cell_count; ++i) values.push_back(m.cells[i].*f.member);
    text += line(f.key, list(values), f.unit);
  }
  return text;
}

std::string point_tables(const DamParamsFile& file) {
  const DamModelParams& m = file.model;
  std::string text = "[points]\n" + line("points.names", quoted(join(file.point_names)));
  for (const Field<DamPointParams>& f : dam_fields::points) {
    std::vector<double> values;
    for (int j = 0; j < m.point_count; ++j) values.push_back(m.points[j].*f.member);
    text += line(f.key, list(values), f.unit);
  }
  std::vector<double> fines_cells;
  for (int j = 0; j < m.point_count; ++j) fines_cells.push_back(m.points[j].fines_cell);
  text += line("points.fines_cell", list(fines_cells));
  // A row per point, named in a comment.
  for (const Field<DamPointParams, dam_fields::Weights>& f : dam_fields::weights) {
    text += std::string(name_in_table(f.key)) + " = [  # " + f.unit + ", point-major\n";
    for (int j = 0; j < m.point_count; ++j) {
      const dam_fields::Weights& row = m.points[j].*f.member;
      text += "  " + list({row.begin(), row.begin() + m.cell_count}).substr(1);
      text.back() = ',';
      text += "  # " + file.point_names[static_cast<std::size_t>(j)] + "\n";
    }
    text += "]\n";
  }
  return text;
}

std::string quality_table(const DamParamsFile& file) {
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& [name, value] : file.quality) {
    require_name("quality figure", name);
    if (!std::isfinite(value)) {
      throw std::invalid_argument("dam parameter file: quality figure '" + name + "' = " + format_number(value) +
                                  "; accepted: a finite number");
    }
    names.push_back(name);
    values.push_back(value);
  }
  return "[quality]\n" + line("quality.names", quoted(join(names))) + line("quality.values", list(values));
}

}  // namespace

DamParamsFile make_dam_params(const config::SceneTable& t) {
  DamParamsFile f;
  f.name = t.text("name");
  DamModelParams& m = f.model;
  read_fields(t, dam_fields::soil, m.soil);
  m.soil.permeability.law =
      t.text("soil.permeability_law") == "porosity" ? PermeabilityLaw::porosity : PermeabilityLaw::fines_content;
  read_fields(t, dam_fields::permeability, m.soil.permeability);
  m.soil.suffusion_strains = t.boolean("soil.suffusion_strains");
  read_fields(t, dam_fields::erosion, m.soil.erosion);
  for (const CriticalStateParameterEntry& p : critical_state_parameters) m.soil.critical_state.*p.member = t.real(p.key);
  read_fields(t, dam_fields::model, m);
  read_fields(t, dam_fields::settings, f.settings);

  m.cell_count = static_cast<int>(t.reals("cells.area").size());
  for (const Field<DamCellParams>& c : dam_fields::cells) {
    const std::vector<double>& values = t.reals(c.key);
    for (int i = 0; i < m.cell_count; ++i) m.cells[i].*c.member = values[static_cast<std::size_t>(i)];
  }
  f.point_names = dam_fields::split_names(t.text("points.names"));
  m.point_count = static_cast<int>(f.point_names.size());
  for (const Field<DamPointParams>& p : dam_fields::points) {
    const std::vector<double>& values = t.reals(p.key);
    for (int j = 0; j < m.point_count; ++j) m.points[j].*p.member = values[static_cast<std::size_t>(j)];
  }
  const std::vector<double>& fines_cells = t.reals("points.fines_cell");
  for (int j = 0; j < m.point_count; ++j) m.points[j].fines_cell = static_cast<int>(fines_cells[static_cast<std::size_t>(j)]);
  for (const Field<DamPointParams, dam_fields::Weights>& w : dam_fields::weights) {
    const std::vector<double>& values = t.reals(w.key);
    for (int j = 0; j < m.point_count; ++j) {
      for (int i = 0; i < m.cell_count; ++i) {
        (m.points[j].*w.member)[i] = values[static_cast<std::size_t>(j * m.cell_count + i)];
      }
    }
  }

  f.sweep = t.text("provenance.sweep");
  f.training_runs = t.text("provenance.training_runs");
  f.held_out_runs = t.text("provenance.held_out_runs");
  f.git_describe = t.text("provenance.git_describe");
  f.created_utc = t.text("provenance.created_utc");
  const std::vector<std::string> figures = dam_fields::split_names(t.text("quality.names"));
  for (std::size_t k = 0; k < figures.size(); ++k) f.quality.emplace_back(figures[k], t.reals("quality.values")[k]);
  return f;
}

std::string dam_params_toml(const DamParamsFile& file) {
  const DamModelParams& m = file.model;
  if (!config::is_file_name(file.name)) {
    throw std::invalid_argument("dam parameter file: name '" + printable(file.name) +
                                "'; accepted: 1 to 64 letters, digits, '.', '_' and '-'");
  }
  if (file.point_names.size() != static_cast<std::size_t>(m.point_count)) {
    throw std::invalid_argument("dam parameter file: " + std::to_string(file.point_names.size()) + " point names for " +
                                std::to_string(m.point_count) + " points; accepted: one per point");
  }
  for (const std::string& name : file.point_names) require_name("point name", name);
  const bool porosity = m.soil.permeability.law == PermeabilityLaw::porosity;
  return "# Dam reduced-order model (suffusion/dam.h); SI units; lists per cell along the flow path, per point,\n"
         "# or per point and cell (point-major).\n"
         "kind = \"dam_params\"\n" +
         line("name", quoted(file.name)) + "\n[soil]\n" + field_lines(dam_fields::soil, m.soil) +
         line("soil.permeability_law", porosity ? "\"porosity\"" : "\"fines_content\"") +
         field_lines(dam_fields::permeability, m.soil.permeability) +
         line("soil.suffusion_strains", m.soil.suffusion_strains ? "true" : "false") + "\n[erosion]\n" +
         field_lines(dam_fields::erosion, m.soil.erosion) + "\n" + critical_state_table(m.soil.critical_state) +
         "\n[model]\n" + field_lines(dam_fields::model, m) + field_lines(dam_fields::settings, file.settings) + "\n" +
         cell_tables(m) + "\n" + point_tables(file) + "\n[provenance]\n" +
         line("provenance.sweep", quoted(file.sweep)) + line("provenance.training_runs", quoted(file.training_runs)) +
         line("provenance.held_out_runs", quoted(file.held_out_runs)) +
         line("provenance.git_describe", quoted(file.git_describe)) +
         line("provenance.created_utc", quoted(file.created_utc)) + "\n" + quality_table(file);
}

void write_dam_params_file(const std::string& path, const DamParamsFile& file) {
  const std::string text = dam_params_toml(file);
  replace_atomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write the dam parameter file " + temporary.string());
  });
}

DamParamsFile read_dam_params_file(const std::string& path) {
  static const config::SchemaRegistry kind = {&config::dam_params_schema()};
  return make_dam_params(config::load_scene(path, kind));
}

}  // namespace suffusion
