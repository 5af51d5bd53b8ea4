// Optimised serial vector operations for SUNDIALS (internal to bogie_models).
//
// Debian 12's SUNDIALS 6.4.1 (libsundials-dev) is compiled without optimisation: its
// NVECTOR_SERIAL loops run at -O0 (frame-pointer spills on every element, measured with
// `objdump -d libsundials_nvecserial.so.6`), and for the reference model's 30 states a
// Runge-Kutta stage's vector sums cost as much as a right-hand side. useOptimisedSerialOps
// replaces the operations of one serial N_Vector (and of every vector SUNDIALS later clones from
// it) by ours, compiled with the project's flags.
//
// Each operation computes, per element, the same IEEE expression in the same order as
// NVECTOR_SERIAL's, including its special cases (e.g. a x + b y with a == b is c (x + y), not
// a x + a y) and its sequential reductions; the fused N_VLinearCombination and N_VScaleAddMulti
// compute what SUNDIALS' generic fallbacks (a scale and axpys, fused operations off, as Debian's
// vectors had them) computed. So results are bit-identical: this file is compiled with
// -ffp-contract=off and the project without -ffast-math, checked by comparing states.csv of
// every model and solver before and after (tests/models: SerialVectorOps.*).
//
// Units: none (the vectors are a solver's state, weights and stage derivatives).
#pragma once

#include <sundials/sundials_nvector.h>

namespace bogie {

// Replace v's operations (v must be an NVECTOR_SERIAL vector) by the optimised ones. The fused
// operations N_VLinearCombination and N_VScaleAddMulti are enabled (a Runge-Kutta stage in one
// loop); SUNDIALS' vector-array operations stay off (their generic fallbacks call ours).
void useOptimisedSerialOps(N_Vector v);

}  // namespace bogie
