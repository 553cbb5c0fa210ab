// Summary statistics for batches of runs: mean with a Student-t confidence interval, median
// with a distribution-free (binomial order-statistic) interval.
#pragma once

#include <vector>

namespace grf::experiments {

struct Interval {
  double centre = 0.0;
  double low = 0.0;
  double high = 0.0;
};

// Two-sided Student-t quantile: P(T <= t) = p for `dof` degrees of freedom (dof >= 1).
double studentQuantile(double p, double dof);

// Mean and its `level` (e.g. 0.99) confidence interval; a single value gives a zero-width one.
Interval meanInterval(const std::vector<double>& values, double level);

// Median and the order-statistic interval that covers it with probability >= `level`
// (the widest available when there are too few values).
Interval medianInterval(std::vector<double> values, double level);

double mean(const std::vector<double>& values);
double standardDeviation(const std::vector<double>& values);  // sample (n - 1)

}  // namespace grf::experiments
