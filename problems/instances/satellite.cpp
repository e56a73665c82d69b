// The DDP solver of SatelliteModel, compiled once for JetDDP's own build (declared extern in
// problems/satellite_tracking.hpp).
#include "problems/satellite_tracking.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {

template class DdpSolver<SatelliteModel>;

}  // namespace jetddp
