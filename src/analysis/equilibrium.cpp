#include "bogie/analysis/equilibrium.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "bogie/common/errors.h"

namespace bogie {

Jacobian finiteDifferenceJacobian(BogieModel& model, double t, const StateVector& y, double h) {
    Jacobian J;
    StateVector yp = y, ym = y, fp, fm;
    for (int j = 0; j < kNumStates; ++j) {
        yp[j] = y[j] + h;
        ym[j] = y[j] - h;
        model.rhs(t, yp, fp);
        model.rhs(t, ym, fm);
        J.col(j) = (fp - fm) / (2 * h);
        yp[j] = y[j];
        ym[j] = y[j];
    }
    return J;
}

EquilibriumResult findEquilibrium(BogieModel& model, double t, const StateVector& y0,
                                  const NewtonSettings& s) {
    EquilibriumResult r;
    r.y = y0;
    StateVector f;
    model.rhs(t, r.y, f);
    double fnorm = f.lpNorm<Eigen::Infinity>();
    for (r.iterations = 1; r.iterations <= s.maxIterations; ++r.iterations) {
        const Jacobian J = finiteDifferenceJacobian(model, t, r.y);
        const Eigen::PartialPivLU<Jacobian> lu(J);
        const StateVector dy = lu.solve(-f);
        if (!dy.allFinite()) break;
        // Backtracking: accept the first of 1, 1/2, 1/4, ... that reduces |f|.
        double lambda = 1.0;
        StateVector yTry, fTry;
        double fTryNorm = 0;
        for (int k = 0; k < 12; ++k) {
            yTry = r.y + lambda * dy;
            model.rhs(t, yTry, fTry);
            fTryNorm = fTry.lpNorm<Eigen::Infinity>();
            if (fTryNorm < fnorm || k == 11) break;
            lambda *= 0.5;
        }
        r.y = yTry;
        f = fTry;
        fnorm = fTryNorm;
        r.lastStepNorm = (lambda * dy).lpNorm<Eigen::Infinity>();
        if (r.lastStepNorm < s.stepTolerance || fnorm < 1e-14) {
            r.converged = fnorm < s.residualTolerance;
            break;
        }
    }
    r.residualNorm = fnorm;
    if (!r.converged) {
        std::ostringstream m;
        m << "Newton's method did not converge to an equilibrium after " << r.iterations
          << " iterations (residual |f| = " << fnorm << ", last step " << r.lastStepNorm
          << "); the state may be oscillating (hunting) rather than settled: start from a longer "
             "settled run, or check that the speed is below the critical speed";
        throw SolverError(m.str());
    }
    return r;
}

}  // namespace bogie
