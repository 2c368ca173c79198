#include "cosim/grid/clustering.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::grid {
namespace {

// Solves sinh(d)/d = b (b > 1) or sin(d)/d = b (b < 1, d in (0, pi)) by Newton.
double vinokur_delta(double b) {
  if (b > 1.0) {
    double d = b < 2.7 ? std::sqrt(6.0 * (b - 1.0)) : std::log(2.0 * b * std::log(2.0 * b) + 1.0);
    for (int k = 0; k < 100; ++k) {
      double f = std::sinh(d) / d - b;
      double df = (std::cosh(d) * d - std::sinh(d)) / (d * d);
      double step = f / df;
      d -= step;
      if (std::abs(step) < 1e-15 * d) break;
    }
    return d;
  }
  double d = std::sqrt(6.0 * (1.0 - b));  // series start, sin(d)/d ~ 1 - d^2/6
  if (d > 3.0) d = 3.0;
  for (int k = 0; k < 100; ++k) {
    double f = std::sin(d) / d - b;
    double df = (std::cos(d) * d - std::sin(d)) / (d * d);
    double step = f / df;
    d -= step;
    if (d <= 0) d = 1e-8;
    if (d >= M_PI) d = M_PI - 1e-8;
    if (std::abs(step) < 1e-15 * d) break;
  }
  return d;
}

}  // namespace

// With xi uniform on [0, 1] and u(xi) = 1/2 (1 + tanh(d (xi - 1/2)) / tanh(d/2)),
// u'(0) = u'(1) = d / sinh(d) = 1/B; s = u / (A + (1 - A) u) has ds/du = 1/A at
// u = 0 and A at u = 1. So s'(0) = 1/(A B), s'(1) = A/B, and for end slopes
// S0 = N first, S1 = N last: A = sqrt(S1/S0), B = 1/sqrt(S0 S1).
std::vector<double> two_sided_stretching(int cells, double first, double last) {
  if (cells < 1 || !(first > 0) || !(last > 0))
    throw std::invalid_argument("two_sided_stretching: needs cells >= 1 and positive end spacings");
  const double s0 = cells * first, s1 = cells * last;
  const double A = std::sqrt(s1 / s0), B = 1.0 / std::sqrt(s0 * s1);
  std::vector<double> s(cells + 1);
  const bool uniform_u = std::abs(B - 1.0) < 1e-9;
  const double d = uniform_u ? 0.0 : vinokur_delta(B);
  for (int k = 0; k <= cells; ++k) {
    const double xi = static_cast<double>(k) / cells;
    double u;
    if (uniform_u) u = xi;
    else if (B > 1.0)
      u = 0.5 * (1.0 + std::tanh(d * (xi - 0.5)) / std::tanh(0.5 * d));
    else
      u = 0.5 * (1.0 + std::tan(d * (xi - 0.5)) / std::tan(0.5 * d));
    s[k] = u / (A + (1.0 - A) * u);
  }
  s.front() = 0.0;
  s.back() = 1.0;
  return s;
}

double geometric_ratio(double first, double length, int cells) {
  return std::exp(log_geometric_ratio(first, length, cells, NAN));
}

double log_geometric_ratio(double first, double length, int cells, double log_guess) {
  if (!(first > 0) || !(length > 0) || cells < 1)
    throw std::invalid_argument("geometric_ratio: needs positive first spacing, length and cells");
  const double target = length / first;
  if (std::abs(target - cells) < 1e-12 * cells) return 0.0;
  // f(r) = (r^n - 1)/(r - 1) is increasing in r; bisection in log r.
  double lo = target > cells ? 0.0 : -5.0, hi = target > cells ? 5.0 : 0.0;
  // sum(lr) = expm1(n lr) / expm1(lr) and d log(sum) / d lr, by the quotient
  // rule (n (en + 1) em - en (em + 1)) / em^2 / sum, from one pair of expm1
  // values em = expm1(lr), en = expm1(n lr); the slope is 0 (bisect) near lr = 0.
  struct SumAndSlope {
    double sum, log_slope;
  };
  auto evaluate = [&](double lr) -> SumAndSlope {
    if (std::abs(lr) < 1e-12) return {static_cast<double>(cells), 0.0};
    const double em = std::expm1(lr), en = std::expm1(cells * lr), sum = en / em;
    if (std::abs(lr) < 1e-6) return {sum, 0.0};
    return {sum, (cells * (en + 1.0) * em - en * (em + 1.0)) / (em * em) / sum};
  };
  while (evaluate(hi).sum < target) hi *= 2.0;
  // Safeguarded Newton on log(sum) - log(target) (nearly linear in log r) on
  // the bracket [lo, hi] (bisection when a step leaves it): a few expm1 calls instead of the
  // ~60 of plain bisection (this runs for every column at every solve).
  // Start: sum ~ n exp((n - 1) lr / 2) for small lr.
  double lr = log_guess > lo && log_guess < hi ? log_guess : 2.0 * std::log(target / cells) / (cells - 1);
  if (!(lr > lo && lr < hi)) lr = 0.5 * (lo + hi);
  for (int k = 0; k < 200; ++k) {
    const SumAndSlope e = evaluate(lr);
    const double sl = e.sum, d = e.log_slope;
    const double f = std::log(sl / target);
    (f < 0 ? lo : hi) = lr;
    double next = d > 0 ? lr - f / d : 0.5 * (lo + hi);
    bool newton = d > 0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi), newton = false;
    // Newton's error after a step is about (F'' / 2 F') step^2 with F = log sum
    // nearly linear in lr: below 1e-17 once the step is 1e-9. Bisection to 1e-14.
    const double step = std::abs(next - lr) / std::max(1.0, std::abs(lr));
    const bool done = step <= (newton ? 1e-9 : 1e-14) || !(hi > lo);
    lr = next;
    if (done) break;
  }
  return lr;
}

}  // namespace cosim::grid
