#pragma once
/// @file
/// S1002 wheel profile (UIC 510-2 / EN 13715) from the standard's sections A-H.
///
/// Formula and coefficients: the DLR routine (H. Netter), as tabulated in
/// ../shared/reference/wheel-rail-contact.md section 1. Standard's coordinates: s [mm] lateral,
/// s = 0 at the measuring circle, growing towards the field side, flange back at s = -70 mm;
/// F(s) [mm] the radius increase over the measuring-circle radius (positive towards the flange
/// tip). Flange height 28 mm, flange thickness 32.5 mm.
///
/// The Profile built from it follows bogie's convention (profile.h): y = s, z = -F.

#include "bogie/profiles/profile.h"

namespace bogie {

/// F(s), dF/ds and d2F/ds2 of S1002 in the standard's units (s, F in mm, F'' in 1/mm).
/// Valid for -70 <= s <= 60 (the slope is infinite at s = -70).
struct S1002Value {
    double F_mm = 0;
    double dF = 0;
    double d2F_1pmm = 0;
};
S1002Value s1002(double s_mm);

/// Lateral range of the Profile made by makeS1002Profile [mm]: the flange back is cut where its
/// slope passes about 77 deg (it never touches the rail).
constexpr double kS1002SMin_mm = -69.5;
constexpr double kS1002SMax_mm = 60.0;

/// S1002 as a Profile (bogie convention, metres), sampled on the default grid.
Profile makeS1002Profile();

}  // namespace bogie
