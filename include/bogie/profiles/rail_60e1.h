#pragma once
/// @file
/// 60E1 (UIC60) rail head (EN 13674-1) from its arc chain, inclined (canted) for the track.
///
/// Geometry (../shared/reference/wheel-rail-contact.md section 2), upright rail frame (u lateral
/// from the centre line, v up, v = 0 at the crown), for u > 0 and mirrored:
///   crown R300 centred (0, -300)              for |u| <= 10.228 mm
///   shoulder R80 centred (7.500533, -80.127896) to |u| = 26.0265 mm
///   gauge corner R13 centred (23.016030, -14.949147) until its tangent is 1:20 (v = -14.299958)
///   flank, straight at 1:20, down to v = -30 mm (above the under-head fillet at v = -37.5).
/// Inclination: the head is rotated by alpha = atan(inclination) so that its crown tangent rises
/// towards the field side (a rail inclined inwards, as laid): (y, z) = R(alpha) (u, v) with u, y
/// positive towards the field side. The TOR is then at y = 300 sin(alpha) (7.50 mm for 1:40).
/// Every element is an arc or a line, and so it stays after the rotation: z(y), z'(y), z''(y) are
/// evaluated exactly. Units: metres (mm in the constants above).

#include "bogie/profiles/profile.h"

namespace bogie {

/// 60E1 as a Profile (bogie convention), inclined by atan(inclination) (1/40 for 1:40, 0 for an
/// upright rail), with its gauge point `gaugeDepth_m` below TOR recorded.
Profile make60E1Profile(double inclination = 1.0 / 40.0, double gaugeDepth_m = 0.014);

}  // namespace bogie
