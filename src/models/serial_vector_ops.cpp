// Optimised serial vector operations for SUNDIALS; see serial_vector_ops.h for why and for the
// bit-identity contract (same expression per element, same order, same special cases).

#include "serial_vector_ops.h"

#include <nvector/nvector_serial.h>

#include <cmath>

namespace bogie {

namespace {

using Index = sunindextype;

inline double* data(N_Vector v) { return NV_DATA_S(v); }
inline Index length(N_Vector v) { return NV_LENGTH_S(v); }

// y <- a x + y, with NVECTOR_SERIAL's a = +-1 cases (y + x, y - x)
void axpy(double a, N_Vector x, N_Vector y) {
    const Index n = length(x);
    const double* xd = data(x);
    double* yd = data(y);
    if (a == 1.0) {
        for (Index i = 0; i < n; ++i) yd[i] += xd[i];
    } else if (a == -1.0) {
        for (Index i = 0; i < n; ++i) yd[i] -= xd[i];
    } else {
        for (Index i = 0; i < n; ++i) yd[i] += a * xd[i];
    }
}

void linearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
    if (b == 1.0 && z == y) return axpy(a, x, y);
    if (a == 1.0 && z == x) return axpy(b, y, x);
    const Index n = length(x);
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    if (a == 1.0 && b == 1.0) {
        for (Index i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    } else if (a == 1.0 && b == -1.0) {
        for (Index i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    } else if (a == -1.0 && b == 1.0) {
        for (Index i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    } else if (a == 1.0) {  // b y + x
        for (Index i = 0; i < n; ++i) zd[i] = (b * yd[i]) + xd[i];
    } else if (b == 1.0) {  // a x + y
        for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) + yd[i];
    } else if (a == -1.0) {  // b y - x
        for (Index i = 0; i < n; ++i) zd[i] = (b * yd[i]) - xd[i];
    } else if (b == -1.0) {  // a x - y
        for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) - yd[i];
    } else if (a == b) {
        for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    } else if (a == -b) {
        for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    } else {
        for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
    }
}

void constant(double c, N_Vector z) {
    const Index n = length(z);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    if (z == x) {
        for (Index i = 0; i < n; ++i) zd[i] *= c;
    } else if (c == 1.0) {
        for (Index i = 0; i < n; ++i) zd[i] = xd[i];
    } else if (c == -1.0) {
        for (Index i = 0; i < n; ++i) zd[i] = -xd[i];
    } else {
        for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
    }
}

void absolute(N_Vector x, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void addConstant(N_Vector x, double b, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

double dotProduct(N_Vector x, N_Vector y) {
    const Index n = length(x);
    const double* xd = data(x);
    const double* yd = data(y);
    double sum = 0.0;
    for (Index i = 0; i < n; ++i) sum += xd[i] * yd[i];
    return sum;
}

double maxNorm(N_Vector x) {
    const Index n = length(x);
    const double* xd = data(x);
    double largest = 0.0;
    for (Index i = 0; i < n; ++i)
        if (std::fabs(xd[i]) > largest) largest = std::fabs(xd[i]);
    return largest;
}

double weightedSquareSum(N_Vector x, N_Vector w) {
    const Index n = length(x);
    const double* xd = data(x);
    const double* wd = data(w);
    double sum = 0.0;
    for (Index i = 0; i < n; ++i) {
        const double p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

double weightedRmsNorm(N_Vector x, N_Vector w) {
    return std::sqrt(weightedSquareSum(x, w) / static_cast<double>(length(x)));
}

double minimum(N_Vector x) {
    const Index n = length(x);
    const double* xd = data(x);
    double smallest = xd[0];
    for (Index i = 1; i < n; ++i)
        if (xd[i] < smallest) smallest = xd[i];
    return smallest;
}

void compare(double c, N_Vector x, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

sunbooleantype inverseTest(N_Vector x, N_Vector z) {
    const Index n = length(x);
    const double* xd = data(x);
    double* zd = data(z);
    sunbooleantype noZero = SUNTRUE;
    for (Index i = 0; i < n; ++i) {
        if (xd[i] == 0.0)
            noZero = SUNFALSE;
        else
            zd[i] = 1.0 / xd[i];
    }
    return noZero;
}

// z = sum_i c_i X_i as SUNDIALS' generic N_VLinearCombination computes it when a vector has no
// fused operation (Debian's vectors: fused operations off): z = c_0 X_0, then z += c_i X_i term
// by term (N_VLinearSum(c_i, X_i, 1, z, z), an axpy). NVECTOR_SERIAL's own fused version differs
// for two terms with c_0 = +-c_1 (it takes N_VLinearSum's c (x +- y) cases); this one keeps what
// the solvers computed before. Computed in one pass, four elements side by side: element k's
// terms in that order, z_k = ((c_0 x_0k + c_1 x_1k) + c_2 x_2k) + ..., the same operations as the
// term-by-term passes (their c = +-1 cases, copy, negation, y + x and y - x, give the same bits
// as c x and y + c x), z written once instead of once per term (twice as fast for ARKODE's
// stages). z may be one of the X: element k of every X is read before z_k is written.
int linearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
    if (nvec < 1) return -1;
    if (nvec == 1) {
        scale(c[0], X[0], z);
        return 0;
    }
    constexpr int kMaxTerms = 16;  // ARKODE's explicit tables have at most 13 stages
    if (nvec > kMaxTerms) {
        scale(c[0], X[0], z);
        for (int i = 1; i < nvec; ++i) axpy(c[i], X[i], z);
        return 0;
    }
    const double* x[kMaxTerms];
    for (int i = 0; i < nvec; ++i) x[i] = data(X[i]);
    const Index n = length(z);
    double* zd = data(z);
    constexpr Index kBlock = 4;  // elements summed side by side (two SSE2 registers; 8 spill)
    Index k = 0;
    for (; k + kBlock <= n; k += kBlock) {
        double s[kBlock];
        for (Index e = 0; e < kBlock; ++e) s[e] = c[0] * x[0][k + e];
        for (int i = 1; i < nvec; ++i)
            for (Index e = 0; e < kBlock; ++e) s[e] += c[i] * x[i][k + e];
        for (Index e = 0; e < kBlock; ++e) zd[k + e] = s[e];
    }
    for (; k < n; ++k) {
        double s = c[0] * x[0][k];
        for (int i = 1; i < nvec; ++i) s += c[i] * x[i][k];
        zd[k] = s;
    }
    return 0;
}

// Z_i = a_i x + Y_i
int scaleAddMulti(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    if (nvec < 1) return -1;
    if (nvec == 1) {
        linearSum(a[0], x, 1.0, Y[0], Z[0]);
        return 0;
    }
    const Index n = length(x);
    const double* xd = data(x);
    for (int i = 0; i < nvec; ++i) {
        const double* yd = data(Y[i]);
        double* zd = data(Z[i]);
        const double ai = a[i];
        if (Y == Z) {
            for (Index j = 0; j < n; ++j) zd[j] += ai * xd[j];
        } else {
            for (Index j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
        }
    }
    return 0;
}

}  // namespace

void useOptimisedSerialOps(N_Vector v) {
    N_Vector_Ops ops = v->ops;
    ops->nvlinearsum = linearSum;
    ops->nvconst = constant;
    ops->nvprod = product;
    ops->nvdiv = quotient;
    ops->nvscale = scale;
    ops->nvabs = absolute;
    ops->nvinv = inverse;
    ops->nvaddconst = addConstant;
    ops->nvdotprod = dotProduct;
    ops->nvmaxnorm = maxNorm;
    ops->nvwrmsnorm = weightedRmsNorm;
    ops->nvmin = minimum;
    ops->nvcompare = compare;
    ops->nvinvtest = inverseTest;
    ops->nvlinearcombination = linearCombination;
    ops->nvscaleaddmulti = scaleAddMulti;
    // local reductions (a serial vector's are its global ones)
    ops->nvdotprodlocal = dotProduct;
    ops->nvmaxnormlocal = maxNorm;
    ops->nvminlocal = minimum;
    ops->nvinvtestlocal = inverseTest;
    ops->nvwsqrsumlocal = weightedSquareSum;
}

}  // namespace bogie
