#include "suffusion/fem/dof_map.hpp"

#include <stdexcept>
#include <string>

#include "suffusion/assert.hpp"

namespace suffusion::fem {

DofMap::DofMap(const Mesh& mesh, int corner_fields)
    : nodes_(static_cast<int>(mesh.node_count())), corner_fields_(corner_fields) {
  if (corner_fields_ < 1) {
    throw std::invalid_argument("dof map: corner_fields " + std::to_string(corner_fields_) + "; accepted >= 1");
  }
  const std::vector<bool> corner = mesh.corner_nodes();
  int next = 2 * nodes_;
  corner_base_.assign(mesh.node_count(), -1);
  for (std::size_t n = 0; n < corner.size(); ++n) {
    if (corner[n]) {
      corner_base_[n] = next;
      next += corner_fields_;
    }
  }
  size_ = next;
  fixed_.assign(static_cast<std::size_t>(size_), false);
  value_.assign(static_cast<std::size_t>(size_), 0.0);
  tie_of_.assign(static_cast<std::size_t>(size_), -1);
}

int DofMap::corner(int node, int field) const {
  const int base = corner_base_.at(static_cast<std::size_t>(node));
  if (base < 0) throw std::invalid_argument("node " + std::to_string(node) + " is a mid-side node: it carries no pressure");
  if (field < 0 || field >= corner_fields_) {
    throw std::invalid_argument("corner field " + std::to_string(field) + ": accepted 0 to " + std::to_string(corner_fields_ - 1));
  }
  return base + field;
}

void DofMap::fix(int dof, double value) {
  const auto k = static_cast<std::size_t>(dof);
  if (tie_of_.at(k) >= 0) throw std::invalid_argument("dof " + std::to_string(dof) + " is tied: it cannot be fixed");
  if (!fixed_[k]) {
    fixed_list_.push_back(dof);
    equations_ = -1;
    ++numbering_;
  }
  fixed_[k] = true;
  value_[k] = value;
}

void DofMap::tie(const std::vector<int>& dofs) {
  for (const int dof : dofs) {
    const auto k = static_cast<std::size_t>(dof);
    if (fixed_.at(k)) throw std::invalid_argument("dof " + std::to_string(dof) + " is fixed: it cannot be tied");
    if (tie_of_[k] >= 0) throw std::invalid_argument("dof " + std::to_string(dof) + " is tied already");
    tie_of_[k] = ties_;
  }
  ++ties_;
  equations_ = -1;
  ++numbering_;
}

void DofMap::number() const {
  equation_.assign(static_cast<std::size_t>(size_), -1);
  std::vector<int> of_tie(static_cast<std::size_t>(ties_), -1);
  int next = 0;
  for (std::size_t k = 0; k < equation_.size(); ++k) {
    if (fixed_[k]) continue;
    const int tie = tie_of_[k];
    if (tie < 0) {
      equation_[k] = next++;
    } else {
      int& shared = of_tie[static_cast<std::size_t>(tie)];
      if (shared < 0) shared = next++;
      equation_[k] = shared;
    }
  }
  equations_ = next;
}

int DofMap::equation(int dof) const {
  SUFFUSION_ASSERT(dof >= 0 && dof < size_, "dof %d of a map of %d", dof, size_);
  if (equations_ < 0) number();
  return equation_[static_cast<std::size_t>(dof)];
}

int DofMap::equations() const {
  if (equations_ < 0) number();
  return equations_;
}

}  // namespace suffusion::fem
