// Seconds per Newton iteration of the plane-strain Biot problem against its unknowns, split
// into assembly and linear solve, and the sparse direct solvers we could use: the model's
// (MUMPS' LDL^T of the sign-flipped system, mixed_system_solver.hpp), Eigen's simplicial LDL^T,
// Eigen's SparseLU (COLAMD, AMD orderings) and UMFPACK through Eigen's SuiteSparse support. The problem: a square of n x n
// Q8/Q4 elements, a uniform load on the top, drained top, fixed bottom, rollers on the sides,
// one consolidation step of 1 day.
//
//   build/ci/tests/fem_newton_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>

#include "suffusion/fem/mixed_system_solver.hpp"
#include "suffusion/fem/poroelastic_model.hpp"

namespace {

using namespace suffusion::fem;

Mesh square(int n) {
  RectangleMeshSpec spec;
  spec.width_m = spec.height_m = 20.0;
  spec.nx = spec.ny = n;
  return rectangle_mesh(spec);
}

// Loaded undrained, then drained at the top.
void set_up(PoroelasticModel& model) {
  model.fix_displacement("left", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 0);
  model.fix_displacement("bottom", 1);
  model.add_traction("top", {0.0, -50e3});
  model.step(0.0);
  model.fix_pressure("top");
}

void set_counters(benchmark::State& state, const PoroelasticModel& model) {
  state.counters["unknowns"] = static_cast<double>(model.dofs().equations());
  state.counters["nonzeros"] = static_cast<double>(model.jacobian().nonZeros());
}

// A whole step (one assembly, one factorisation and solve, one checking assembly) with the
// model's own solver, and the split.
void BM_NewtonStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PoroelasticModel model(square(n), PoroelasticMaterial{}, static_cast<int>(state.range(1)));
  set_up(model);
  model.step(86400.0);  // the pattern's first analysis is not timed (nor is FEniCSx' first step)
  double assembly = 0.0, solve = 0.0;
  for (auto _ : state) {
    const StepReport r = model.step(86400.0);
    assembly += r.assembly_s;
    solve += r.solve_s;
  }
  set_counters(state, model);
  state.counters["assembly_s"] = assembly / static_cast<double>(state.iterations());
  state.counters["solve_s"] = solve / static_cast<double>(state.iterations());
}

// +1 for a displacement equation, -1 for a pressure equation.
Eigen::VectorXd equation_signs(const PoroelasticModel& model) {
  Eigen::VectorXd signs = Eigen::VectorXd::Ones(model.dofs().equations());
  for (int k = 2 * model.dofs().nodes(); k < model.dofs().size(); ++k) {
    if (model.dofs().equation(k) >= 0) signs[model.dofs().equation(k)] = -1.0;
  }
  return signs;
}

template <class Solver>
void factorise_and_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PoroelasticModel model(square(n), PoroelasticMaterial{});
  set_up(model);
  model.step(86400.0);
  const Eigen::SparseMatrix<double>& A = model.jacobian();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  Solver solver;
  solver.analyzePattern(A);
  for (auto _ : state) {
    solver.factorize(A);
    Eigen::VectorXd x = solver.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  set_counters(state, model);
}

void BM_SparseLU_COLAMD(benchmark::State& state) { factorise_and_solve<Eigen::SparseLU<Eigen::SparseMatrix<double>>>(state); }
void BM_SparseLU_AMD(benchmark::State& state) {
  factorise_and_solve<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::AMDOrdering<int>>>(state);
}
// The model's own choice: MUMPS' LDL^T of the sign-flipped system, with the sign flip.
void BM_MixedSystemLDLT(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PoroelasticModel model(square(n), PoroelasticMaterial{});
  set_up(model);
  model.step(86400.0);
  const Eigen::SparseMatrix<double>& A = model.jacobian();
  MixedSystemSolver solver;
  solver.set_equation_signs(equation_signs(model));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  for (auto _ : state) {
    if (!solver.factorize(A)) state.SkipWithError("LDL^T failed");
    Eigen::VectorXd x = solver.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  set_counters(state, model);
}

// The previous choice: Eigen's simplicial LDL^T of the sign-flipped (quasi-definite) system.
void BM_SimplicialLDLT(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PoroelasticModel model(square(n), PoroelasticMaterial{});
  set_up(model);
  model.step(86400.0);
  const Eigen::SparseMatrix<double> A = equation_signs(model).asDiagonal() * model.jacobian();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.analyzePattern(A);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  for (auto _ : state) {
    solver.factorize(A);
    Eigen::VectorXd x = solver.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  set_counters(state, model);
}

void BM_UmfPack(benchmark::State& state) { factorise_and_solve<Eigen::UmfPackLU<Eigen::SparseMatrix<double>>>(state); }

}  // namespace

// n = 32, 64, 120, 378: 7.2e3, 2.9e4, 1.0e5, 1.0e6 unknowns (FEniCSx beside them:
// tests/bench/fenicsx/).
BENCHMARK(BM_NewtonStep)
    ->Args({32, 1})->Args({32, 2})->Args({64, 1})->Args({120, 1})->Args({120, 2})->Args({378, 1})->Args({378, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SparseLU_COLAMD)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SparseLU_AMD)->Arg(32)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MixedSystemLDLT)->Arg(32)->Arg(64)->Arg(120)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimplicialLDLT)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UmfPack)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
