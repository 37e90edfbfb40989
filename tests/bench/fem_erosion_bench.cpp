// Seconds per Newton iteration of the five-field erosion model against its unknowns, split
// into assembly and linear solve (a MUMPS factorisation at every iteration, or GMRES with a
// kept one), and the direct solvers on its Jacobian: the model's, Eigen's SparseLU (COLAMD)
// and UMFPACK (each with the relative residual of its solution, since a solver may return a
// wrong one silently). The problem: a 20 m square of n x n elements eroding under downward seepage (i = 0.2) toward a
// drained bottom that discharges fines; after the undrained start and a step of 1 s, steps of
// 2 s in the seepage transient.
//
//   build/ci/tests/fem_erosion_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>

#include "suffusion/fem/erosion_model.hpp"
#include "suffusion/fem/mumps_lu.hpp"

namespace {

using namespace suffusion::fem;

ErosionMaterial material() {
  ErosionMaterial m;
  m.skeleton = {4.5e7, 0.35};
  m.permeability = {suffusion::PermeabilityLaw::porosity, 7.5e-5, 0.0, 3.0, 2.0};
  m.erosion = {2.5e3, 2.0, 0.5, 30.0e3, 0.2};
  m.dispersivity_m = 1.0;
  return m;
}

Mesh square(int n) {
  RectangleMeshSpec spec;
  spec.width_m = spec.height_m = 20.0;
  spec.nx = spec.ny = n;
  return rectangle_mesh(spec);
}

// Undrained start, then one step of 1 s into the seepage transient.
void set_up(ErosionModel& model) {
  model.fix_displacement("left", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 0);
  model.fix_displacement("bottom", 1);
  model.fix_pressure("top", 0.0);
  model.fix_pressure("bottom", -4.0e4);
  model.set_fines_outflow("bottom");
  model.set_initial_effective_stress([](const Eigen::Vector2d& x) {
    const double vertical = -9.0e3 * (20.0 - x.y());
    return InitialStress{Eigen::Vector3d(0.5 * vertical, vertical, 0.0), 0.5 * vertical};
  });
  model.add_body_force([](const Eigen::Vector2d&) { return Eigen::Vector2d(0.0, -9.0e3); });
  model.step(0.0);
  model.step(1.0);
}

// Arguments: n, threads, and the linear solves: 0 a factorisation at every Newton iteration,
// 1 GMRES with a kept factorisation (the default, erosion_model.hpp).
void BM_ErosionNewtonIteration(benchmark::State& state) {
  ErosionModel model(square(static_cast<int>(state.range(0))), material(), static_cast<int>(state.range(1)));
  set_up(model);
  ErosionNewtonSettings newton;
  if (state.range(2) == 0) newton.krylov.max_iterations = 0;
  double assembly = 0.0, solve = 0.0;
  long iterations = 0, factorisations = 0, krylov_iterations = 0;
  for (auto _ : state) {
    const ErosionStepReport r = model.step(2.0, newton);
    assembly += r.assembly_s;
    solve += r.solve_s;
    iterations += r.iterations;
    factorisations += r.factorisations;
    krylov_iterations += r.krylov_iterations;
  }
  const auto per_iteration = [&](double total) { return total / static_cast<double>(iterations); };
  state.counters["unknowns"] = static_cast<double>(model.dofs().equations());
  state.counters["newton_iterations"] = static_cast<double>(iterations);
  state.counters["assembly_s_per_iteration"] = per_iteration(assembly);
  state.counters["solve_s_per_iteration"] = per_iteration(solve);
  state.counters["factorisations_per_iteration"] = per_iteration(static_cast<double>(factorisations));
  state.counters["gmres_per_iteration"] = per_iteration(static_cast<double>(krylov_iterations));
}
template <class Solver>
void factorise_and_solve(benchmark::State& state) {
  ErosionModel model(square(static_cast<int>(state.range(0))), material(), 2);
  set_up(model);
  model.step(2.0);
  const Eigen::SparseMatrix<double>& A = model.jacobian();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  Solver solver;
  Eigen::VectorXd x;
  for (auto _ : state) {
    solver.factorize(A);
    x = solver.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["unknowns"] = static_cast<double>(A.rows());
  state.counters["nonzeros"] = static_cast<double>(A.nonZeros());
  state.counters["relative_residual"] = (A * x - b).norm() / b.norm();
}

// The Eigen solvers with the analysis in their factorize(), as the model's.
template <class Eigen_solver>
struct Analysed : Eigen_solver {
  bool factorize(const Eigen::SparseMatrix<double>& A) {
    this->compute(A);
    return this->info() == Eigen::Success;
  }
};

void BM_SparseLU(benchmark::State& state) { factorise_and_solve<Analysed<Eigen::SparseLU<Eigen::SparseMatrix<double>>>>(state); }
void BM_UmfPack(benchmark::State& state) { factorise_and_solve<Analysed<Eigen::UmfPackLU<Eigen::SparseMatrix<double>>>>(state); }
void BM_Mumps(benchmark::State& state) { factorise_and_solve<MumpsLU>(state); }
BENCHMARK(BM_Mumps)->Arg(29)->Arg(60)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_SparseLU)->Arg(29)->Arg(60)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_UmfPack)->Arg(29)->Arg(60)->Unit(benchmark::kSecond)->Iterations(2);

// unknowns about 1e4 (n = 29), 1.1e5 (100) and 1e6 (300), 1 and 2 threads; each with both
// linear solves. Ten steps a run, so that a kept factorisation ages as it does in a run.
BENCHMARK(BM_ErosionNewtonIteration)
    ->ArgsProduct({{29, 100}, {1, 2}, {0, 1}})->Args({300, 2, 0})->Args({300, 2, 1})
    ->Unit(benchmark::kSecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
