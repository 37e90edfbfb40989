// Degrees of freedom of the mixed element and the equations they map to. Every node carries
// the displacement (x, y); corner nodes also carry the pore pressure and, in the erosion
// element, the porosity, the fluidised-fines concentration and the Darcy flux (thesis Eq 7.18):
// `corner_fields` values per corner node, numbered together after all displacements.
// Constraints act on this numbering: a fixed dof keeps its prescribed value and has no
// equation; tied dofs (a rigid plate's vertical displacement) share one equation, so they
// move together and the plate's resultant force is what balances there.
#pragma once

#include <vector>

#include "suffusion/fem/mesh.hpp"

namespace suffusion::fem {

class DofMap {
 public:
  explicit DofMap(const Mesh& mesh, int corner_fields = 1);

  int displacement(int node, int component) const { return 2 * node + component; }
  int corner(int node, int field) const;  // throws for a mid-side node
  int pressure(int node) const { return corner(node, 0); }
  // 0 for a displacement, 1 + field for a corner field.
  int field_of(int dof) const { return dof < 2 * nodes_ ? 0 : 1 + (dof - 2 * nodes_) % corner_fields_; }
  int corner_fields() const { return corner_fields_; }
  int size() const { return size_; }
  int nodes() const { return nodes_; }

  void fix(int dof, double value);
  void tie(const std::vector<int>& dofs);  // dofs not fixed; each in one tie at most
  bool fixed(int dof) const { return fixed_[static_cast<std::size_t>(dof)]; }
  double fixed_value(int dof) const { return value_[static_cast<std::size_t>(dof)]; }
  const std::vector<int>& fixed_dofs() const { return fixed_list_; }

  // The equation of each dof, -1 for a fixed one (numbered on first use after a change).
  int equation(int dof) const;
  int equations() const;
  // Changes whenever the equations are renumbered (a dof newly fixed or tied).
  long numbering() const { return numbering_; }

 private:
  void number() const;
  int nodes_;
  int corner_fields_;
  int size_;
  std::vector<int> corner_base_;  // first corner dof of each node, -1 for mid-side nodes
  std::vector<bool> fixed_;
  std::vector<double> value_;
  std::vector<int> fixed_list_;
  std::vector<int> tie_of_;            // tie index or -1
  int ties_ = 0;
  mutable std::vector<int> equation_;
  mutable int equations_ = -1;
  long numbering_ = 0;
};

}  // namespace suffusion::fem
