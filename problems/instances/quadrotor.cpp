// The DDP solver of Quadrotor, compiled once for JetDDP's own build (declared extern in
// problems/quadrotor_flight.hpp).
#include "problems/quadrotor_flight.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<Quadrotor>;

}  // namespace jetddp
