// bogie's optimised serial vector operations against Debian's NVECTOR_SERIAL, bit for bit.
//
// serial_vector_ops.h promises the same IEEE expression per element, in the same order and with
// the same special cases, so that solver results do not change by one bit when the operations are
// swapped in. Tolerance: none (memcmp of the doubles). Every coefficient pattern that selects a
// special case in NVECTOR_SERIAL (+-1, a == b, a == -b, aliasing of z with x or y) is exercised.

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "models/serial_vector_ops.h"

namespace {

class SerialVectorOps : public ::testing::Test {
  protected:
    static constexpr int n = 31;

    void SetUp() override { ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0); }
    void TearDown() override {
        for (N_Vector v : owned) N_VDestroy(v);
        SUNContext_Free(&ctx);
    }

    // A Debian vector and our vector with the same random contents.
    std::pair<N_Vector, N_Vector> pair() {
        N_Vector a = N_VNew_Serial(n, ctx);
        N_Vector b = N_VNew_Serial(n, ctx);
        bogie::useOptimisedSerialOps(b);
        for (int i = 0; i < n; ++i) {
            const double v = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
            NV_Ith_S(a, i) = NV_Ith_S(b, i) = (i == 3) ? 0.0 : v;  // one exact zero
        }
        owned.push_back(a);
        owned.push_back(b);
        return {a, b};
    }

    static bool same(N_Vector a, N_Vector b) {
        return std::memcmp(N_VGetArrayPointer(a), N_VGetArrayPointer(b), n * sizeof(double)) == 0;
    }
    static bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

    SUNContext ctx = nullptr;
    std::mt19937_64 rng{20261222};
    std::vector<N_Vector> owned;
};

const std::vector<double> coefficients = {1.0, -1.0, 0.0, 0.3, -0.3, 2.5, 1.0 / 3.0};

TEST_F(SerialVectorOps, LinearSumAndScaleAreBitIdenticalInEverySpecialCase) {
    for (double a : coefficients) {
        for (double b : coefficients) {
            for (int alias = 0; alias < 3; ++alias) {  // z separate, z == x, z == y
                auto [x0, x1] = pair();
                auto [y0, y1] = pair();
                auto [z0, z1] = pair();
                N_Vector zd = alias == 1 ? x0 : alias == 2 ? y0 : z0;
                N_Vector zo = alias == 1 ? x1 : alias == 2 ? y1 : z1;
                N_VLinearSum_Serial(a, x0, b, y0, zd);
                N_VLinearSum(a, x1, b, y1, zo);
                EXPECT_TRUE(same(zd, zo)) << "a " << a << " b " << b << " alias " << alias;
            }
        }
        for (int alias = 0; alias < 2; ++alias) {
            auto [x0, x1] = pair();
            auto [z0, z1] = pair();
            N_VScale_Serial(a, x0, alias ? x0 : z0);
            N_VScale(a, x1, alias ? x1 : z1);
            EXPECT_TRUE(same(alias ? x0 : z0, alias ? x1 : z1)) << "scale " << a;
        }
    }
}

TEST_F(SerialVectorOps, ElementwiseOperationsAndReductionsAreBitIdentical) {
    auto [x0, x1] = pair();
    auto [y0, y1] = pair();
    auto [z0, z1] = pair();
    auto [w0, w1] = pair();
    N_VAbs_Serial(w0, w0);  // weights: positive
    N_VAbs(w1, w1);
    N_VProd_Serial(x0, y0, z0);
    N_VProd(x1, y1, z1);
    EXPECT_TRUE(same(z0, z1)) << "prod";
    N_VDiv_Serial(x0, w0, z0);
    N_VDiv(x1, w1, z1);
    EXPECT_TRUE(same(z0, z1)) << "div";
    N_VAbs_Serial(x0, z0);
    N_VAbs(x1, z1);
    EXPECT_TRUE(same(z0, z1)) << "abs";
    N_VInv_Serial(w0, z0);
    N_VInv(w1, z1);
    EXPECT_TRUE(same(z0, z1)) << "inv";
    N_VAddConst_Serial(x0, 0.7, z0);
    N_VAddConst(x1, 0.7, z1);
    EXPECT_TRUE(same(z0, z1)) << "addconst";
    N_VConst_Serial(-0.25, z0);
    N_VConst(-0.25, z1);
    EXPECT_TRUE(same(z0, z1)) << "const";
    N_VCompare_Serial(1.5, x0, z0);
    N_VCompare(1.5, x1, z1);
    EXPECT_TRUE(same(z0, z1)) << "compare";
    EXPECT_EQ(N_VInvTest_Serial(x0, z0), N_VInvTest(x1, z1));  // x holds an exact zero
    EXPECT_TRUE(same(z0, z1)) << "invtest";
    EXPECT_TRUE(same(N_VDotProd_Serial(x0, y0), N_VDotProd(x1, y1))) << "dotprod";
    EXPECT_TRUE(same(N_VMaxNorm_Serial(x0), N_VMaxNorm(x1))) << "maxnorm";
    EXPECT_TRUE(same(N_VMin_Serial(x0), N_VMin(x1))) << "min";
    EXPECT_TRUE(same(N_VWrmsNorm_Serial(x0, w0), N_VWrmsNorm(x1, w1))) << "wrmsnorm";
    EXPECT_TRUE(same(N_VWSqrSumLocal_Serial(x0, w0), N_VWSqrSumLocal(x1, w1))) << "wsqrsum";
}

TEST_F(SerialVectorOps, RungeKuttaStageSumsAreBitIdenticalToTheUnfusedSums) {
    // ARKODE forms a stage as N_VLinearCombination; Debian's vectors (fused operations off) do
    // it as a scale and a sequence of N_VLinearSum: the result the solvers had before. Ours sums
    // four elements at a time in one pass (n = 31: seven blocks and a tail of three), and falls
    // back to the passes beyond 16 terms; terms of +-1 and 0 take NVECTOR_SERIAL's special cases.
    for (int nvec = 1; nvec <= 18; ++nvec) {
        for (int alias = 0; alias < 2; ++alias) {                  // z separate, z == X[0]
            for (int unitFirst = 0; unitFirst < 2; ++unitFirst) {  // c[0] == 1 or not
                for (int special = 0; special < 2; ++special) {    // terms of +-1, 0 or none
                    std::vector<N_Vector> X0, X1;
                    std::vector<double> c;
                    for (int i = 0; i < nvec; ++i) {
                        auto [a, b] = pair();
                        X0.push_back(a);
                        X1.push_back(b);
                        c.push_back(i == 0 && unitFirst
                                        ? 1.0
                                        : coefficients[(i * 5 + 3) % 7] * (special ? 1.0 : 0.9));
                    }
                    if (nvec == 2 && !unitFirst) c[1] = alias ? -c[0] : c[0];  // c0 = +-c1
                    auto [z0, z1] = pair();
                    N_Vector zd = alias ? X0[0] : z0;
                    N_Vector zo = alias ? X1[0] : z1;
                    ASSERT_EQ(N_VLinearCombination(nvec, c.data(), X0.data(), zd), 0);
                    ASSERT_EQ(N_VLinearCombination(nvec, c.data(), X1.data(), zo), 0);
                    EXPECT_TRUE(same(zd, zo)) << "nvec " << nvec << " alias " << alias;
                }
            }
        }
    }
    for (int nvec = 1; nvec <= 4; ++nvec) {
        for (int alias = 0; alias < 2; ++alias) {  // Z separate, Z == Y
            auto [x0, x1] = pair();
            std::vector<N_Vector> Y0, Y1, Z0, Z1;
            std::vector<double> a;
            for (int i = 0; i < nvec; ++i) {
                auto [p, q] = pair();
                Y0.push_back(p);
                Y1.push_back(q);
                auto [r, s] = pair();
                Z0.push_back(r);
                Z1.push_back(s);
                a.push_back(coefficients[(i * 3 + 1) % 7]);
            }
            ASSERT_EQ(
                N_VScaleAddMulti(nvec, a.data(), x0, Y0.data(), alias ? Y0.data() : Z0.data()), 0);
            ASSERT_EQ(
                N_VScaleAddMulti(nvec, a.data(), x1, Y1.data(), alias ? Y1.data() : Z1.data()), 0);
            for (int i = 0; i < nvec; ++i)
                EXPECT_TRUE(same(alias ? Y0[i] : Z0[i], alias ? Y1[i] : Z1[i]))
                    << "scaleaddmulti " << nvec;
        }
    }
}

TEST_F(SerialVectorOps, ClonesInheritTheOptimisedOperations) {
    auto [x0, x1] = pair();
    N_Vector c = N_VClone(x1);
    owned.push_back(c);
    EXPECT_EQ(c->ops->nvlinearsum, x1->ops->nvlinearsum);
    EXPECT_NE(c->ops->nvlinearsum, x0->ops->nvlinearsum);
    EXPECT_NE(c->ops->nvlinearcombination, nullptr);
}

}  // namespace
