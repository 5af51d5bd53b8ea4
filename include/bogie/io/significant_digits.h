// A double written with P significant digits, exactly as printf's "%.Pg" (and
// std::to_chars(..., std::chars_format::general, P)) writes it, several times faster.
//
// The output files write every state and contact quantity at every output step (98 numbers per
// 1 ms output of the reference model); std::to_chars with a precision takes ~67 ns a number,
// a fifth of a `bogie simulate` run. For P <= 12 and 1e-98 <= |x| < 1e98 the P digits are found
// in double arithmetic: |x| times the double nearest 10^(P-1-E) (E the decimal exponent, from the
// binary one and one comparison), two roundings, so within 2 10^P 2^-53 (2.3e-4 for P = 12) of
// the exact scaled value; when that value lies within 1e-3 of a rounding tie, and for every other
// x or P, std::to_chars decides. The digits, the dropped trailing zeros and the three layouts
// (d.ddde+XX, ddd.ddd, 0.000ddd) then come from integer and SSE2 arithmetic without loops (on a
// target without SSE2 every number goes to std::to_chars). The result is therefore the same
// characters as std::to_chars for every input (tests/io: SignificantDigits.*, against
// std::to_chars on millions of values, near-ties, trailing zeros, powers of two and of ten).
//
// Units: those of the number.
#pragma once

namespace bogie {

// Write x into [first, last) (at least 32 characters) with `digits` significant digits in
// %g style; return one past the last character written (no terminating NUL).
char* writeSignificantDigits(char* first, char* last, double x, int digits);

}  // namespace bogie
