// Statistics the random-number and noise tests share: Pearson's chi-square against a uniform
// expectation and its critical value, and the correlation coefficient with the bound an
// independent pair stays under.
#pragma once

#include <cmath>
#include <vector>

namespace lantern::test {

// Pearson's chi-square statistic of counts against a uniform expectation.
inline double chi_square_uniform(const std::vector<int>& counts, double expected) {
    double x2 = 0.0;
    for (int c : counts) x2 += (c - expected) * (c - expected) / expected;
    return x2;
}

// Wilson–Hilferty upper quantile of chi-square with k degrees of freedom at normal quantile z.
inline double chi_square_critical(double k, double z) {
    double a = 2.0 / (9.0 * k);
    double c = 1.0 - a + z * std::sqrt(a);
    return k * c * c * c;
}

// Pearson's correlation coefficient of x and y.
inline double correlation(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = double(x.size());
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxy / std::sqrt(sxx * syy);
}

// Under independence r·√n is close to a standard normal: |r| < 4.42/√n fails an
// independent pair with probability 1e-5.
inline double decorrelation_bound(size_t n) { return 4.42 / std::sqrt(double(n)); }

} // namespace lantern::test
