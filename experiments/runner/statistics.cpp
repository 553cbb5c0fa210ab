#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grf::experiments {
namespace {

// Continued fraction of the regularised incomplete beta function (modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::fabs(d) < kTiny) d = kTiny;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::fabs(d) < kTiny) d = kTiny;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

double regularisedBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentCdf(double t, double dof) {
  const double tail = 0.5 * regularisedBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

// P(X <= k) for X ~ Binomial(n, 1/2).
double binomialHalfCdf(int k, int n) {
  if (k < 0) return 0.0;
  double sum = 0.0;
  for (int i = 0; i <= std::min(k, n); ++i)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(sum, 1.0);
}

}  // namespace

double studentQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof >= 1.0)) throw std::invalid_argument("studentQuantile: p in (0,1), dof >= 1");
  if (p < 0.5) return -studentQuantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (studentCdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double standardDeviation(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

Interval meanInterval(const std::vector<double>& v, double level) {
  Interval r;
  r.centre = r.low = r.high = mean(v);
  if (v.size() < 2) return r;
  const double n = static_cast<double>(v.size());
  const double half = studentQuantile(0.5 + 0.5 * level, n - 1.0) * standardDeviation(v) / std::sqrt(n);
  r.low = r.centre - half;
  r.high = r.centre + half;
  return r;
}

Interval medianInterval(std::vector<double> v, double level) {
  Interval r;
  if (v.empty()) return r;
  std::sort(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  r.centre = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  // The largest j with P(B <= j - 1) <= (1 - level) / 2: [x_(j), x_(n+1-j)] covers the median.
  const double alpha_half = 0.5 * (1.0 - level);
  int j = 1;
  while (j + 1 <= n / 2 && binomialHalfCdf(j, n) <= alpha_half) ++j;
  r.low = v[j - 1];
  r.high = v[n - j];
  return r;
}

}  // namespace grf::experiments
