// A double written with P significant digits, exactly as printf's "%.Pg" (and
// std::to_chars(..., std::chars_format::general, P)) writes it, several times faster.
//
// The output files write every state and contact quantity at every output step (98 numbers per
// 1 ms output of the reference model); std::to_chars with a precision takes ~67 ns a number,
// a fifth of a `bogie simulate` run. For P <= 12 and 1e-11 <= |x| < 1e33 the P digits are
// found in double arithmetic: |x| 10^(P-1-E) with 10^(P-1-E) an exact power of ten (|k| <= 22),
// one rounding, so within 10^P 2^-53 (1.1e-4 for P = 12) of the exact scaled value; when that
// value lies within 1e-3 of a rounding tie, and for every other x or P, std::to_chars decides.
// The result is therefore the same characters as std::to_chars for every input
// (tests/io: SignificantDigits.*, against std::to_chars on millions of values and near-ties).
//
// Units: those of the number.
#pragma once

namespace bogie {

// Write x into [first, last) (at least 32 characters) with `digits` significant digits in
// %g style; return one past the last character written (no terminating NUL).
char* writeSignificantDigits(char* first, char* last, double x, int digits);

}  // namespace bogie
