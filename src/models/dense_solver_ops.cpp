// Optimised dense matrix and dense LU operations for SUNDIALS; see dense_solver_ops.h for why and
// for the bit-identity contract.

#include "dense_solver_ops.h"

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

namespace bogie {

namespace {

using Index = sunindextype;

int zero(SUNMatrix A) {
    double* a = SM_DATA_D(A);
    const Index n = SM_LDATA_D(A);
    for (Index i = 0; i < n; ++i) a[i] = 0.0;
    return 0;
}

int copy(SUNMatrix A, SUNMatrix B) {
    if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B)) return SUNMAT_ILL_INPUT;
    const Index m = SM_ROWS_D(A);
    for (Index j = 0; j < SM_COLUMNS_D(A); ++j) {
        const double* a = SM_COLUMN_D(A, j);
        double* b = SM_COLUMN_D(B, j);
        for (Index i = 0; i < m; ++i) b[i] = a[i];
    }
    return 0;
}

// A = c A + I
int scaleAddIdentity(double c, SUNMatrix A) {
    const Index m = SM_ROWS_D(A);
    for (Index j = 0; j < SM_COLUMNS_D(A); ++j) {
        double* a = SM_COLUMN_D(A, j);
        for (Index i = 0; i < m; ++i) a[i] *= c;
        if (j < m) a[j] += 1.0;
    }
    return 0;
}

// A = c A + B
int scaleAdd(double c, SUNMatrix A, SUNMatrix B) {
    if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B)) return SUNMAT_ILL_INPUT;
    const Index m = SM_ROWS_D(A);
    for (Index j = 0; j < SM_COLUMNS_D(A); ++j) {
        double* a = SM_COLUMN_D(A, j);
        const double* b = SM_COLUMN_D(B, j);
        for (Index i = 0; i < m; ++i) a[i] = c * a[i] + b[i];
    }
    return 0;
}

// y = A x, accumulated column by column
int matvec(SUNMatrix A, N_Vector x, N_Vector y) {
    const double* xd = N_VGetArrayPointer(x);
    double* yd = N_VGetArrayPointer(y);
    if (!xd || !yd || xd == yd) return SUNMAT_MEM_FAIL;
    if (N_VGetLength(x) != SM_COLUMNS_D(A) || N_VGetLength(y) != SM_ROWS_D(A))
        return SUNMAT_ILL_INPUT;
    const Index m = SM_ROWS_D(A);
    for (Index i = 0; i < m; ++i) yd[i] = 0.0;
    for (Index j = 0; j < SM_COLUMNS_D(A); ++j) {
        const double* a = SM_COLUMN_D(A, j);
        const double xj = xd[j];
        for (Index i = 0; i < m; ++i) yd[i] += a[i] * xj;
    }
    return 0;
}

// LU factorisation with partial pivoting, in place, by columns (a[j] is column j). Returns 0, or
// k + 1 when the pivot of step k is zero.
Index luFactor(double** a, Index m, Index n, Index* p) {
    for (Index k = 0; k < n; ++k) {
        double* ck = a[k];
        Index l = k;
        for (Index i = k + 1; i < m; ++i)
            if (std::fabs(ck[i]) > std::fabs(ck[l])) l = i;
        p[k] = l;
        if (ck[l] == 0.0) return k + 1;
        if (l != k) {
            for (Index i = 0; i < n; ++i) {
                const double t = a[i][l];
                a[i][l] = a[i][k];
                a[i][k] = t;
            }
        }
        const double inversePivot = 1.0 / ck[k];
        for (Index i = k + 1; i < m; ++i) ck[i] *= inversePivot;
        for (Index j = k + 1; j < n; ++j) {
            double* cj = a[j];
            const double akj = cj[k];
            if (akj != 0.0) {
                for (Index i = k + 1; i < m; ++i) cj[i] -= akj * ck[i];
            }
        }
    }
    return 0;
}

// Solve with the factors: permute b, forward sweep (unit lower), backward sweep (upper).
void luSolve(double** a, Index n, const Index* p, double* b) {
    for (Index k = 0; k < n; ++k) {
        const Index pk = p[k];
        if (pk != k) {
            const double t = b[k];
            b[k] = b[pk];
            b[pk] = t;
        }
    }
    for (Index k = 0; k < n - 1; ++k) {
        const double* ck = a[k];
        const double bk = b[k];
        for (Index i = k + 1; i < n; ++i) b[i] -= ck[i] * bk;
    }
    for (Index k = n - 1; k > 0; --k) {
        const double* ck = a[k];
        b[k] /= ck[k];
        const double bk = b[k];
        for (Index i = 0; i < k; ++i) b[i] -= ck[i] * bk;
    }
    b[0] /= a[0][0];
}

SUNLinearSolverContent_Dense content(SUNLinearSolver S) {
    return static_cast<SUNLinearSolverContent_Dense>(S->content);
}

// setup and solve return what SUNLINSOL_DENSE 6.4.1 returns, in its order of checks
int setup(SUNLinearSolver S, SUNMatrix A) {
    if (!S || !A) return SUNLS_MEM_NULL;
    if (SUNMatGetID(A) != SUNMATRIX_DENSE) {
        content(S)->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    if (!SM_COLS_D(A) || !content(S)->pivots) {
        content(S)->last_flag = SUNLS_MEM_FAIL;
        return SUNLS_MEM_FAIL;
    }
    content(S)->last_flag =
        luFactor(SM_COLS_D(A), SM_ROWS_D(A), SM_COLUMNS_D(A), content(S)->pivots);
    return content(S)->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, double) {
    if (!S || !A || !x || !b) return SUNLS_MEM_NULL;
    N_VScale(1.0, b, x);
    double* xd = N_VGetArrayPointer(x);
    if (!SM_COLS_D(A) || !xd || !content(S)->pivots) {
        content(S)->last_flag = SUNLS_MEM_FAIL;
        return SUNLS_MEM_FAIL;
    }
    luSolve(SM_COLS_D(A), SM_ROWS_D(A), content(S)->pivots, xd);
    content(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

}  // namespace

void useOptimisedDenseOps(SUNMatrix A, SUNLinearSolver LS) {
    if (A) {
        A->ops->zero = zero;
        A->ops->copy = copy;
        A->ops->scaleaddi = scaleAddIdentity;
        A->ops->scaleadd = scaleAdd;
        A->ops->matvec = matvec;
    }
    if (LS) {
        LS->ops->setup = setup;
        LS->ops->solve = solve;
    }
}

}  // namespace bogie
