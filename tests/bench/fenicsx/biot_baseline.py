#!/usr/bin/python3
"""FEniCSx baseline of fem_newton_bench: the same 2-D Biot consolidation step.

A 20 m square of n x n quadrilaterals, displacement on 8-node serendipity functions and pore
pressure on bilinear ones (the unknowns of our Q8/Q4 element; 9-node Lagrange with
--lagrange), E = 10 MPa, nu = 0.3, k = 1e-6 m/s, gamma_w = 9810 N/m^3, a 50 kPa load on the top,
drained top, fixed bottom, rollers on the sides; backward-Euler steps of 1 day, each assembled
and solved by PETSc's LU (MUMPS when PETSc has it), the factorisation's pattern reused.

    /usr/bin/python3 tests/bench/fenicsx/biot_baseline.py N [STEPS] [--lagrange]

prints the unknowns and the mean assembly and solve seconds per step after the first
(Debian package python3-dolfinx, FEniCSx 0.5).
"""
import sys
import time

import numpy as np
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, set_bc
from mpi4py import MPI
from petsc4py import PETSc


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    n = int(args[0]) if args else 32
    steps = int(args[1]) if len(args) > 1 else 4
    family = "Lagrange" if "--lagrange" in sys.argv else "S"
    E, nu, k, gamma_w, load, dt = 1e7, 0.3, 1e-6, 9810.0, 50e3, 86400.0
    mu, lam = E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))
    domain = mesh.create_rectangle(MPI.COMM_WORLD, [np.array([0.0, 0.0]), np.array([20.0, 20.0])], [n, n],
                                   mesh.CellType.quadrilateral)
    cell = domain.ufl_cell()
    W = fem.FunctionSpace(domain, ufl.MixedElement([ufl.VectorElement(family, cell, 2),
                                                    ufl.FiniteElement("Lagrange", cell, 1)]))
    (u, p), (v, q) = ufl.TrialFunctions(W), ufl.TestFunctions(W)
    old = fem.Function(W)
    u_old, _ = ufl.split(old)

    def eps(w):
        return ufl.sym(ufl.grad(w))

    def sigma(w):
        return 2 * mu * eps(w) + lam * ufl.tr(eps(w)) * ufl.Identity(2)

    fdim = domain.topology.dim - 1
    top = mesh.locate_entities_boundary(domain, fdim, lambda x: np.isclose(x[1], 20.0))
    tags = mesh.meshtags(domain, fdim, top, np.full(len(top), 1, dtype=np.int32))
    ds = ufl.Measure("ds", domain=domain, subdomain_data=tags)
    traction = fem.Constant(domain, PETSc.ScalarType((0.0, -load)))
    a = (ufl.inner(sigma(u), eps(v)) - p * ufl.div(v) + ufl.div(u) * q
         + dt * k / gamma_w * ufl.inner(ufl.grad(p), ufl.grad(q))) * ufl.dx
    L = ufl.dot(traction, v) * ds(1) + ufl.div(u_old) * q * ufl.dx

    def facets(where):
        return mesh.locate_entities_boundary(domain, fdim, where)

    def fixed(space, where):  # zero on the facets `where` selects (serendipity: no point evaluation)
        collapsed, _ = space.collapse()
        dofs = fem.locate_dofs_topological((space, collapsed), fdim, facets(where))
        return fem.dirichletbc(fem.Function(collapsed), dofs, space)

    sides = lambda x: np.isclose(x[0], 0.0) | np.isclose(x[0], 20.0)
    bottom = lambda x: np.isclose(x[1], 0.0)
    bcs = [fixed(W.sub(0).sub(0), sides), fixed(W.sub(0).sub(0), bottom), fixed(W.sub(0).sub(1), bottom),
           fixed(W.sub(1), lambda x: np.isclose(x[1], 20.0))]

    a_form, L_form = fem.form(a), fem.form(L)
    A = assemble_matrix(a_form, bcs=bcs)
    A.assemble()
    solver = PETSc.KSP().create(domain.comm)
    solver.setType("preonly")
    solver.getPC().setType("lu")
    try:
        solver.getPC().setFactorSolverType("mumps")
        lu = "mumps"
    except PETSc.Error:
        lu = "petsc"
    solution = fem.Function(W)
    unknowns = W.dofmap.index_map.size_global * W.dofmap.index_map_bs
    assembly, solve = [], []
    for step in range(steps):
        t0 = time.perf_counter()
        A.zeroEntries()
        assemble_matrix(A, a_form, bcs=bcs)
        A.assemble()
        b = assemble_vector(L_form)
        apply_lifting(b, [a_form], [bcs])
        b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        set_bc(b, bcs)
        t1 = time.perf_counter()
        solver.setOperators(A)
        solver.solve(b, solution.vector)
        solution.x.scatter_forward()
        t2 = time.perf_counter()
        old.x.array[:] = solution.x.array
        if step > 0:
            assembly.append(t1 - t0)
            solve.append(t2 - t1)
    print(f"fenicsx n={n} family={family} unknowns={unknowns} lu={lu} "
          f"assembly_s={np.mean(assembly):.4f} solve_s={np.mean(solve):.4f}")


if __name__ == "__main__":
    main()
