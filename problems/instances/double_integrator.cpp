// The DDP solver of DoubleIntegratorModel, compiled once for JetDDP's own build (declared extern
// in problems/double_integrator_reach.hpp).
#include "problems/double_integrator_reach.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<DoubleIntegratorModel>;

}  // namespace jetddp
