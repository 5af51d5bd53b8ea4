// Optimised dense matrix and dense LU operations for SUNDIALS (internal to bogie_models).
//
// Like NVECTOR_SERIAL (serial_vector_ops.h), Debian 12's SUNMATRIX_DENSE and SUNLINSOL_DENSE
// (SUNDIALS 6.4.1) are compiled without optimisation; in a BDF or SDIRK run of the reference model
// the Newton iterations' LU back-substitutions took a quarter of the time. useOptimisedDenseOps
// replaces the operations of one dense matrix (zero, copy, c A + I, c A + B, A x) and of one dense
// linear solver (LU factorisation with partial pivoting, the solve with its factors) by ours.
//
// The algorithms are SUNDIALS' own, step by step: Doolittle elimination by columns, the pivot the
// first row of largest magnitude, the multipliers scaled by one reciprocal of the pivot, columns
// updated only where a(k,j) != 0, then the permutation, the forward and the backward sweep in the
// same order. Results are bit-identical (tests/models: DenseSolverOps.*), so no solver result
// changes. Units: none.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace bogie {

// Replace the operations of a SUNMATRIX_DENSE matrix A and of a SUNLINSOL_DENSE solver LS
// (either may be null). Matrices SUNDIALS clones from A get Debian's operations again; they are
// only copied to and from, which is exact either way.
void useOptimisedDenseOps(SUNMatrix A, SUNLinearSolver LS);

}  // namespace bogie
