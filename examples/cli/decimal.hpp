// The numbers of the CLI's text inputs (CSV tables and grids, diff's and
// animate's CSVs): decimal, finite, written out.
#ifndef CHUTEDYN_EXAMPLES_CLI_DECIMAL_HPP
#define CHUTEDYN_EXAMPLES_CLI_DECIMAL_HPP

#include <cmath>
#include <cstdlib>

namespace chutedyn::host {

// Reads a decimal number at p (after any spaces or tabs): an optional sign,
// digits with an optional point, an optional exponent; finite. Returns the
// first character after it, or nullptr if there is none there. strtod alone
// also takes hexadecimal ("0x5"), "inf", "infinity" and "nan", which no
// input of the tool means; they are refused here.
inline const char* parse_decimal(const char* p, double& out) {
  while (*p == ' ' || *p == '\t')
    ++p;
  const char* q = p;
  if (*q == '+' || *q == '-') ++q;
  const bool digit = *q >= '0' && *q <= '9';
  const bool point_digit = *q == '.' && q[1] >= '0' && q[1] <= '9';
  if (!digit && !point_digit) return nullptr;
  if (q[0] == '0' && (q[1] == 'x' || q[1] == 'X')) return nullptr;
  char* end = nullptr;
  out = std::strtod(p, &end);
  if (end == p || !std::isfinite(out)) return nullptr;
  return end;
}

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_DECIMAL_HPP
