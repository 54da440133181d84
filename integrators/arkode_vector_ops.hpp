#pragma once
// drumdem's own implementations of the serial N_Vector operations that ARKODE's ERKStep runs every
// step (issue #14, docs/performance.md). The stock serial vector (SUNDIALS 6.4, built for any x86-64)
// runs each operation as a scalar loop, its sums as one dependent chain, and, with the fused
// operations disabled, assembles a stage of k terms from k separate passes. Here each operation is
// one vectorised pass (`omp simd`, compiled for the build machine): a stage or the final update is
// one pass over the state however many terms it has. The results are those of the stock operations
// (SUNDIALS User Guide, "Description of the NVECTOR operations") but for rounding: a sum is
// accumulated in a different order, and the build may contract a product and a sum into one
// multiply-add.
//
// install_fast_serial_ops(v) sets them in v's operation table; vectors cloned from v (every vector
// ARKODE allocates from its template y0) inherit the table.
#include <nvector/nvector_serial.h>

namespace drumdem::arkode_ops {

void install_fast_serial_ops(N_Vector v);

// What error_weights reads: the per-component absolute tolerances and the relative tolerance.
struct ErrorWeightData {
  N_Vector abs_tol = nullptr;
  double rel_tol = 0;
};

// w = 1 / (rel_tol |y_i| + abs_tol_i) in one pass, for ERKStepWFtolerances: the error weights of
// ERKStepSVtolerances (ARKODE User Guide, "Error weight function") without its four passes (abs,
// scale-and-add, the positivity check, the inverse). Returns -1 when a weight is not positive.
int error_weights(N_Vector y, N_Vector w, const ErrorWeightData& e);

}  // namespace drumdem::arkode_ops
