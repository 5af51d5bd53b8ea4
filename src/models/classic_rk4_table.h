// The Butcher table of the explicit solver "erk4": the classic Runge-Kutta method of order 4
// (c = 0, 1/2, 1/2, 1; b = 1/6, 1/3, 1/3, 1/6) with a fifth stage at the step's end,
// f(t + h, y_n+1) (first same as last: the next step's first stage), that carries an embedded
// method of order 3, b^ = (1/6, 1/3, 1/3, 0, 1/6): it meets the four order-3 conditions
// (sum b^ = 1, sum b^ c = 1/2, sum b^ c^2 = 1/3, sum b^ A c = 1/6) and not those of order 4
// (sum b^ A c^2 = 7/72, not 1/12), so the error estimate is h (f_4 - f_5) / 6, O(h^4). Four
// evaluations a step. Its stability interval on the imaginary axis, |R(iy)| <= 1 for
// |y| <= 2 sqrt 2 = 2.83, is 0.71 a evaluation against 0.58 for Bogacki-Shampine 3(2) (sqrt 3 for
// three): the reason to use it where the step sits at the stability limit of lightly damped
// modes (the multibody model's wheelset contact modes at 230-270 Hz: 28 k evaluations for 10 s
// at 130 m/s against erk3's 38 k). Dimensionless coefficients (h in s).
// Internal to src/models (sundials_integrator.cpp) and its tests.
#pragma once

#include <arkode/arkode_butcher.h>

namespace bogie {

/// A new table (the caller frees it with ARKodeButcherTable_Free); nullptr if SUNDIALS cannot
/// allocate it.
ARKodeButcherTable makeClassicRk4Table();

}  // namespace bogie
