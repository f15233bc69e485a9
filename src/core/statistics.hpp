#pragma once
// Order statistics for the benchmark tables: medians and quantiles of measured values.
#include <vector>

namespace asymov {

// The median (the mean of the two middle values of an even count); 0 for no values.
double median(std::vector<double> values);
// The p-quantile (0 <= p <= 1) by linear interpolation between the closest ranks; 0 for no
// values.
double quantile(std::vector<double> values, double p);

}  // namespace asymov
