// bogie's dense matrix and dense LU operations against Debian's SUNMATRIX_DENSE and
// SUNLINSOL_DENSE, bit for bit.
//
// dense_solver_ops.h promises SUNDIALS' algorithms step by step (pivot choice, elimination order,
// sweeps), so that no BDF or SDIRK result changes when they are swapped in. Tolerance: none
// (memcmp). The matrices are random, with rows that need pivoting, a column that meets the
// a(k,j) == 0 shortcut, and a singular one (the zero-pivot flag).

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstring>
#include <random>

#include "models/dense_solver_ops.h"

namespace {

class DenseSolverOps : public ::testing::Test {
  protected:
    static constexpr int n = 17;

    void SetUp() override {
        ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
        for (int k = 0; k < 2; ++k) {
            A[k] = SUNDenseMatrix(n, n, ctx);
            B[k] = SUNDenseMatrix(n, n, ctx);
            x[k] = N_VNew_Serial(n, ctx);
            b[k] = N_VNew_Serial(n, ctx);
            LS[k] = SUNLinSol_Dense(x[k], A[k], ctx);
        }
        bogie::useOptimisedDenseOps(A[1], LS[1]);
    }
    void TearDown() override {
        for (int k = 0; k < 2; ++k) {
            SUNLinSolFree(LS[k]);
            SUNMatDestroy(A[k]);
            SUNMatDestroy(B[k]);
            N_VDestroy(x[k]);
            N_VDestroy(b[k]);
        }
        SUNContext_Free(&ctx);
    }

    // the same random contents in both copies; row 0 small so that the first step pivots;
    // column 5 zero but on its diagonal and row 5 small elsewhere, so that the elimination steps
    // before 5 meet a(k,5) == 0 (+-0: the shortcut that skips the column; without it the signed
    // zeros below differ, which memcmp sees)
    void fill() {
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                double v = u(rng);
                if (i == 0 || i == 5) v *= 1e-3;
                if (j == 5) v = i == 5 ? 3.0 : 0.0;
                SM_ELEMENT_D(A[0], i, j) = SM_ELEMENT_D(A[1], i, j) = v;
                SM_ELEMENT_D(B[0], i, j) = SM_ELEMENT_D(B[1], i, j) = u(rng);
            }
            NV_Ith_S(b[0], j) = NV_Ith_S(b[1], j) = u(rng);
        }
    }
    bool sameMatrices() const {
        return std::memcmp(SM_DATA_D(A[0]), SM_DATA_D(A[1]), n * n * sizeof(double)) == 0;
    }
    bool sameVectors(N_Vector const (&v)[2]) const {
        return std::memcmp(N_VGetArrayPointer(v[0]), N_VGetArrayPointer(v[1]),
                           n * sizeof(double)) == 0;
    }

    SUNContext ctx = nullptr;
    SUNMatrix A[2]{}, B[2]{};
    N_Vector x[2]{}, b[2]{};
    SUNLinearSolver LS[2]{};
    std::mt19937_64 rng{1222};
};

TEST_F(DenseSolverOps, TheOptimisedOperationsAreInUse) {
    EXPECT_NE(A[1]->ops->copy, A[0]->ops->copy);
    EXPECT_NE(A[1]->ops->scaleaddi, A[0]->ops->scaleaddi);
    EXPECT_NE(LS[1]->ops->setup, LS[0]->ops->setup);
    EXPECT_NE(LS[1]->ops->solve, LS[0]->ops->solve);
}

TEST_F(DenseSolverOps, LuFactorsPivotsAndSolutionsAreBitIdentical) {
    for (int trial = 0; trial < 20; ++trial) {
        fill();
        // as a Newton iteration matrix: I - gamma J
        for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNMatScaleAddI(-0.37, A[k]), 0);
        EXPECT_TRUE(sameMatrices()) << "c A + I";
        for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNLinSolSetup(LS[k], A[k]), SUNLS_SUCCESS);
        EXPECT_TRUE(sameMatrices()) << "LU factors, trial " << trial;
        const auto* p0 = static_cast<SUNLinearSolverContent_Dense>(LS[0]->content)->pivots;
        const auto* p1 = static_cast<SUNLinearSolverContent_Dense>(LS[1]->content)->pivots;
        EXPECT_EQ(std::memcmp(p0, p1, n * sizeof(*p0)), 0) << "pivots";
        for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNLinSolSolve(LS[k], A[k], x[k], b[k], 0.0), 0);
        EXPECT_TRUE(sameVectors(x)) << "solution, trial " << trial;
    }
}

TEST_F(DenseSolverOps, MatrixOperationsAreBitIdentical) {
    fill();
    for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNMatScaleAdd(0.61, A[k], B[k]), 0);
    EXPECT_TRUE(sameMatrices()) << "c A + B";
    for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNMatMatvec(A[k], b[k], x[k]), 0);
    EXPECT_TRUE(sameVectors(x)) << "A x";
    fill();
    for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNMatCopy(A[k], B[k]), 0);  // A's copy: ours in [1]
    EXPECT_EQ(std::memcmp(SM_DATA_D(B[1]), SM_DATA_D(A[1]), n * n * sizeof(double)), 0) << "copy";
    EXPECT_EQ(std::memcmp(SM_DATA_D(B[0]), SM_DATA_D(B[1]), n * n * sizeof(double)), 0) << "copy";
    for (int k = 0; k < 2; ++k) ASSERT_EQ(SUNMatZero(A[k]), 0);
    EXPECT_TRUE(sameMatrices()) << "zero";
}

TEST_F(DenseSolverOps, ASingularMatrixIsReportedAtTheSameStep) {
    fill();
    for (int k = 0; k < 2; ++k) {
        for (int i = 0; i < n; ++i) SM_ELEMENT_D(A[k], i, 4) = 0.0;  // column 4 zero
    }
    for (int k = 0; k < 2; ++k) EXPECT_EQ(SUNLinSolSetup(LS[k], A[k]), SUNLS_LUFACT_FAIL);
    EXPECT_EQ(SUNLinSolLastFlag(LS[0]), 5);
    EXPECT_EQ(SUNLinSolLastFlag(LS[1]), SUNLinSolLastFlag(LS[0]));
}

}  // namespace
