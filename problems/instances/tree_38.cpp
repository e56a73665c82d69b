// The DDP solver of JointSpaceDoubleIntegrator<38>, compiled once for JetDDP's own build
// (declared extern in problems/tree_reach.hpp).
#include "problems/tree_reach.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<JointSpaceDoubleIntegrator<38>>;

}  // namespace jetddp
