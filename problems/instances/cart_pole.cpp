// The DDP solver of CartPoleModel, compiled once for JetDDP's own build (declared extern in
// problems/cart_pole_swingup.hpp).
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<CartPoleModel>;

}  // namespace jetddp
