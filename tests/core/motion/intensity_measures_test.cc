// Intensity measures against closed forms for records where they exist.
#include "core/motion/intensity_measures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab {
namespace {

TEST(IntensityMeasures, ConstantRecord) {
  // a = c for T seconds: v = c t, Arias = pi c^2 T / (2 g), and the Arias intensity grows linearly,
  // so D5-95 is 0.9 T.
  const double c = 2.5;   // m/s^2
  const double dt = 0.01;  // s
  const std::vector<double> a(1001, c);
  const double duration = 1000 * dt;
  const RecordIntensity m = ComputeIntensity(a, dt);
  // Sums of 1000 exact terms: rounding only, 1e-12 relative.
  EXPECT_NEAR(m.pga, c, 1e-15);
  EXPECT_NEAR(m.pgv, c * duration, 1e-12 * c * duration);
  EXPECT_NEAR(m.pgd, c * duration * duration / 2, 1e-12 * c * duration * duration);  // u = c t^2 / 2
  EXPECT_NEAR(m.arias, std::numbers::pi * c * c * duration / (2 * kStandardGravity), 1e-12);
  // The bisection locates each time to below 1e-12 s.
  EXPECT_NEAR(m.d5_95, 0.9 * duration, 1e-9);
}

TEST(IntensityMeasures, TriangleRecordIsExactForPiecewiseLinear) {
  // Two samples: a rises from 0 to A over dt. int a^2 = A^2 dt / 3; the cumulative is A^2 t^3 / (3 dt^2),
  // so 5 % and 95 % fall at dt 0.05^(1/3) and dt 0.95^(1/3); v(dt) = A dt / 2.
  const double A = 3.0;
  const double dt = 0.2;
  const RecordIntensity m = ComputeIntensity(std::vector<double>{0.0, A}, dt);
  EXPECT_NEAR(m.arias, std::numbers::pi / (2 * kStandardGravity) * A * A * dt / 3, 1e-14);
  EXPECT_NEAR(m.pgv, A * dt / 2, 1e-15);
  EXPECT_NEAR(m.d5_95, dt * (std::cbrt(0.95) - std::cbrt(0.05)), 1e-12);  // s, bisection to 1e-12
}

TEST(IntensityMeasures, SineRecord) {
  // a = A sin(w t) over whole periods, sampled 200 times a period: Arias = pi A^2 T / (4 g);
  // v = A (1 - cos w t) / w from rest, peak 2 A / w.
  const double A = 4.0;
  const double f = 2.0;
  const double w = 2 * std::numbers::pi * f;
  const double dt = 1.0 / (200 * f);
  const int periods = 10;
  std::vector<double> a(200 * periods + 1);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = A * std::sin(w * static_cast<double>(i) * dt);
  const RecordIntensity m = ComputeIntensity(a, dt);
  const double T = periods / f;
  // The linear interpolant between samples differs from the sine by O((w dt)^2): (w dt)^2 = 1e-3,
  // so 1e-3 relative bounds both the Arias intensity and the peak velocity.
  EXPECT_NEAR(m.arias, std::numbers::pi * A * A * T / (4 * kStandardGravity), 1e-3 * m.arias);
  EXPECT_NEAR(m.pgv, 2 * A / w, 1e-3 * 2 * A / w);
  EXPECT_NEAR(m.pga, A, 1e-3 * A);  // samples land within w dt / 2 of the peak: cos error < 1e-3
  // The Arias intensity of sin^2 grows as t/2 - sin(2wt)/(4w): 5 % and 95 % fall within a quarter
  // period of 0.05 T and 0.95 T, so D5-95 is 0.9 T within half a period.
  EXPECT_NEAR(m.d5_95, 0.9 * T, 0.5 / f);
}

TEST(IntensityMeasures, PeakVelocityInsideAnInterval) {
  // a goes +1, -1 with dt = 1: v rises to 0.25 at t = 0.5 (where a = 0) and ends at 0.
  const RecordIntensity m = ComputeIntensity(std::vector<double>{1.0, -1.0}, 1.0);
  EXPECT_NEAR(m.pgv, 0.25, 1e-15);
}

TEST(IntensityMeasures, PeakDisplacementInsideAnInterval) {
  // a from 1 to -2 m/s^2 over 1 s: v = t - 1.5 t^2 returns to zero at t = 2/3 s, where
  // u = t^2 / 2 - t^3 / 2 = 2/27 m; at the end u = 0. The peak is the one inside.
  const RecordIntensity m = ComputeIntensity(std::vector<double>{1.0, -2.0}, 1.0);
  EXPECT_NEAR(m.pgd, 2.0 / 27.0, 1e-15);  // m, a few roundings of numbers near 0.1
}

TEST(IntensityMeasures, EmptyAndQuietRecords) {
  EXPECT_EQ(ComputeIntensity(std::vector<double>{}, 0.01).arias, 0.0);
  const RecordIntensity quiet = ComputeIntensity(std::vector<double>(10, 0.0), 0.01);
  EXPECT_EQ(quiet.pga, 0.0);
  EXPECT_EQ(quiet.d5_95, 0.0);
}

// The significant duration as it was computed before the selection existed: the running int a^2 dt
// kept in an array, each time found by lower_bound in it, then bisected inside its interval.
double ArrayD5To95(const std::vector<double>& a, double dt) {
  std::vector<double> cumulative(a.size(), 0.0);
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    cumulative[i + 1] = cumulative[i] + dt * (a[i] * a[i] + a[i] * a[i + 1] + a[i + 1] * a[i + 1]) / 3.0;
  }
  const double total = cumulative.back();
  if (!(total > 0.0)) return 0.0;
  auto time_of = [&](double target) {
    const auto above = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const std::size_t i = above == cumulative.begin() ? 0 : static_cast<std::size_t>(above - cumulative.begin()) - 1;
    if (i + 1 >= a.size()) return static_cast<double>(a.size() - 1) * dt;
    const double slope = (a[i + 1] - a[i]) / dt;
    const double needed = target - cumulative[i];
    double low = 0.0, high = dt;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (low + high);
      const double square = mid * (a[i] * a[i] + a[i] * slope * mid + slope * slope * mid * mid / 3.0);
      (square < needed ? low : high) = mid;
    }
    return static_cast<double>(i) * dt + 0.5 * (low + high);
  };
  return time_of(0.95 * total) - time_of(0.05 * total);
}

// Noisy records under an envelope, with runs of exact zeros (a quiet start and end), from a fixed
// linear congruential sequence.
std::vector<double> NoisyRecord(std::uint64_t seed, std::size_t count) {
  std::vector<double> a(count, 0.0);
  std::uint64_t state = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  for (std::size_t i = count / 10; i < count - count / 10; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double unit = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    const double envelope = std::sin(std::numbers::pi * static_cast<double>(i) / static_cast<double>(count));
    a[i] = 6.0 * envelope * unit;
  }
  return a;
}

// The batch asks for fewer measures (results.csv has no pgd column): each one it gets must be the
// number the full computation gives, to the last bit, and d5_95 the one the array-and-lower_bound
// computation gave before the second pass replaced it.
TEST(IntensityMeasures, ASelectionGivesTheFullComputationsNumbersExactly) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<double> a = NoisyRecord(seed, 500 + 397 * seed);
    const double dt = seed % 2 ? 0.01 : 0.005;
    const RecordIntensity full = ComputeIntensity(a, dt);
    EXPECT_EQ(full.d5_95, ArrayD5To95(a, dt)) << seed;
    EXPECT_GT(full.d5_95, 0.0);
    const RecordIntensity results = ComputeIntensity(a, dt, {.pgv = true, .pgd = false, .arias = true, .d5_95 = true});
    EXPECT_EQ(results.pga, full.pga) << seed;
    EXPECT_EQ(results.pgv, full.pgv) << seed;
    EXPECT_EQ(results.arias, full.arias) << seed;
    EXPECT_EQ(results.d5_95, full.d5_95) << seed;
    EXPECT_EQ(results.pgd, 0.0);  // not asked for
    const RecordIntensity only_pgd = ComputeIntensity(a, dt, {.pgv = false, .pgd = true, .arias = false, .d5_95 = false});
    EXPECT_EQ(only_pgd.pgd, full.pgd) << seed;
    EXPECT_EQ(only_pgd.pgv, 0.0);
    const RecordIntensity only_d = ComputeIntensity(a, dt, {.pgv = false, .pgd = false, .arias = false, .d5_95 = true});
    EXPECT_EQ(only_d.d5_95, full.d5_95) << seed;
  }
  // Both thresholds inside one interval (a single step of motion) and a record of one sample.
  EXPECT_EQ(ComputeIntensity(std::vector<double>{0.0, 3.0, 0.0}, 0.01).d5_95, ArrayD5To95({0.0, 3.0, 0.0}, 0.01));
  EXPECT_EQ(ComputeIntensity(std::vector<double>{2.0}, 0.01).d5_95, 0.0);
}

}  // namespace
}  // namespace slidelab
