// The DDP solver of PendulumModel, compiled once for JetDDP's own build (declared extern in
// problems/pendulum_swingup.hpp).
#include "problems/pendulum_swingup.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<PendulumModel>;

}  // namespace jetddp
