#pragma once
/// @file
/// Reading wheel and rail profiles from files, and the one entry point that turns a profile
/// argument (a built-in name or a file) into a Profile in bogie's convention (profile.h).
///
/// Formats (chosen from the file name unless given):
/// - Plain (`.txt`, `.csv`, `.dat`, `.prof`): two columns y, z in mm (whitespace or comma), '#'
///   comment lines. The header must state the convention with three lines:
///       # profile: wheel            (or rail)
///       # lateral: mm, positive towards field      (or: towards flange / gauge)
///       # vertical: mm, positive up                (or: down)
///   and, for rails, optionally `# inclined: no` if the rail is upright (it is then canted by the
///   set-up's inclination; default yes, i.e. given as laid in the track).
///   Wheel z is measured from the measuring circle (z = -F), so the rolling radius is r0 - z.
/// - SIMPACK `.prw` (wheel) / `.prr` (rail): the points between `point.begin` and `point.end`,
///   processed by the header's `shift.y/z`, then `mirror.y/z`, and `units.len.f` (a non-zero
///   `rotate` is rejected); SIMPACK profile
///   coordinates are then y towards the field side, z down (checked on the Manchester benchmark
///   files, whose S1002 matches the standard's formula to 1e-6 mm). `.prr` rails are taken as laid.
/// - MiniProf `.ban` (rail): `key=value` header up to `ColumnDef=X,Y`, then X, Y in mm; MiniProf's
///   X is positive towards the gauge side and Y positive down (checked: MBench_UIC60_v3.ban is the
///   `.prr` file mirrored). Leading `"` marks on point lines are ignored. Taken as laid.
/// - EN 15302 reference files: `RUIC519*` wheels (s [mm], -F [mm]) and `SUIC519*` rails (y [mm]
///   towards the field side, z [mm] up, already inclined).
///
/// Checks (each an InputError naming the file and line): unreadable file, unknown format, fewer
/// than 10 points, non-numeric or non-finite values, lateral coordinate not strictly monotone.
///
/// From points to a Profile: the points are converted to metres and to the convention; an upright
/// rail is canted; the gauge point (rails) is found on the raw outline; the near-vertical ends
/// (segments steeper than `maxSlope_deg`, such as the flange back and the rail flank) are cut off,
/// since the vertical-gap contact search cannot use them; the rest is fitted by the cubic
/// smoothing spline of smoothing_spline.h (cut-off wavelength `smoothing_m`) and sampled on the
/// Profile grid.

#include <string>

#include "bogie/profiles/profile.h"

namespace bogie {

enum class ProfileFormat { Auto, Plain, Simpack, MiniProf, En15302 };

/// Points read from a file, in bogie's convention (metres).
struct RawProfile {
    std::string source;
    ProfileKind kind = ProfileKind::Wheel;
    bool inclined = true;  ///< rails: already canted as laid in the track
    ProfilePoints points;
};

struct ProfileOptions {
    double smoothing_m = 1e-3;        ///< cut-off wavelength of the smoothing spline (0: interpolate)
    double maxSlope_deg = 80.0;       ///< ends steeper than this are cut off
    double gaugeDepth_m = 0.014;      ///< gauge point below TOR
    double railInclination = 1.0 / 40.0;  ///< tan(alpha): cant of 60E1 and of upright file rails
};

/// The format a file name implies. @throws InputError for an unknown extension.
ProfileFormat profileFormatFromName(const std::string& path);

/// Reads the points of a profile file. @throws InputError (file and line).
RawProfile readProfilePoints(const std::string& path, ProfileFormat format = ProfileFormat::Auto);

/// Builds a Profile from points (see the file comment).
Profile profileFromPoints(const RawProfile& raw, const ProfileOptions& options = {});

/// A profile argument: "S1002" (wheel) or "60E1" / "UIC60" (rail), case-insensitive, or a file.
/// @throws InputError if the file holds the other kind (wheel for rail or vice versa).
Profile loadProfile(const std::string& spec, ProfileKind expected,
                    const ProfileOptions& options = {});

}  // namespace bogie
