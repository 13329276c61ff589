// RtsSmoother against the batch least-squares solution of the linear-Gaussian problem the
// forward pass defines, plus cheap properties and a bound on a real recording.
//
// The linear problem (error states e_k about each sample's posterior nominal state x_k, the
// correction d_k the updates of sample k injected, F_k and Q_k the transition and process
// noise of the prediction that led to sample k):
//   prior       e_0 + d_0 ~ N(0, P_0-)
//   dynamics    e_{k+1} + d_{k+1} = F_{k+1} e_k + w,   w ~ N(0, Q_{k+1})
//   updates     y = h (e_k + d_k) + v,   v ~ N(0, R),   y = residual + h (corrections of
//               sample k before this update)
// The filter is exactly the Kalman filter of this problem (its error mean is d_k about the
// prior nominal, 0 about the posterior one), so the RTS recursion must give its MAP solution
// e_k exactly, whatever the attitude injection does: the nonlinear map x_k (+) e_k is applied
// to the same e_k on both sides, and the problem itself is stated in e only.
#include "footnav/pipeline/rts_smoother.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "test_paths.hpp"

namespace footnav::pipeline {
namespace {

using core::EskfMatrix;
using core::EskfVector;
using core::kEskfStates;
using core::Quat;
using core::Vec3;
constexpr int S = kEskfStates;

static_assert(std::is_same_v<core::real, double>, "the tolerances below are for double");

// ---- Dense algebra for the batch solution, in long double: the normal equations mix
// information of 1e2 (the accelerometer bias prior) with 2.5e11 (1/Q of the gyro bias walk),
// and solved in double the reference alone is off by about 4e-11 of the attitude correction.
using ld = long double;

struct Dense {
  int n = 0;
  std::vector<ld> a;
  explicit Dense(int n_) : n(n_), a(size_t(n_) * size_t(n_), 0) {}
  ld& operator()(int i, int j) { return a[size_t(i) * size_t(n) + size_t(j)]; }
  ld operator()(int i, int j) const { return a[size_t(i) * size_t(n) + size_t(j)]; }
};

/// In-place Cholesky A = L L^T (lower triangle); false if A is not positive definite.
bool cholesky(Dense* A) {
  Dense& L = *A;
  for (int j = 0; j < L.n; ++j) {
    ld d = L(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0)) return false;
    L(j, j) = std::sqrt(d);
    for (int i = j + 1; i < L.n; ++i) {
      ld s = L(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / L(j, j);
    }
  }
  return true;
}

/// Solves L L^T x = b with the factor from cholesky().
std::vector<ld> cholesky_solve(const Dense& L, std::vector<ld> b) {
  for (int i = 0; i < L.n; ++i) {
    for (int k = 0; k < i; ++k) b[size_t(i)] -= L(i, k) * b[size_t(k)];
    b[size_t(i)] /= L(i, i);
  }
  for (int i = L.n - 1; i >= 0; --i) {
    for (int k = i + 1; k < L.n; ++k) b[size_t(i)] -= L(k, i) * b[size_t(k)];
    b[size_t(i)] /= L(i, i);
  }
  return b;
}

/// The inverse of a symmetric positive definite 15x15 matrix (an information matrix).
Dense inverse_spd(const Dense& M) {
  Dense L = M;
  EXPECT_TRUE(cholesky(&L));
  Dense inv(M.n);
  for (int j = 0; j < M.n; ++j) {
    std::vector<ld> e(size_t(M.n), 0);
    e[size_t(j)] = 1;
    const std::vector<ld> c = cholesky_solve(L, e);
    for (int i = 0; i < M.n; ++i) inv(i, j) = c[size_t(i)];
  }
  return inv;
}

Dense to_dense(const EskfMatrix& m) {
  Dense d(S);
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j) d(i, j) = m.a[i][j];
  return d;
}

/// F = I + A dt of one interval, built from docs/eskf.md ("Prediction"), not from the code.
Dense transition_matrix(const core::EskfTransition& tr) {
  Dense F(S);
  for (int i = 0; i < S; ++i) F(i, i) = 1;
  const ld dt = tr.dt_s;
  const core::Mat3 skew_f = core::Mat3::skew(tr.f_w);
  for (int i = 0; i < 3; ++i) {
    F(core::kEskfP + i, core::kEskfV + i) = dt;
    for (int j = 0; j < 3; ++j) {
      F(core::kEskfV + i, core::kEskfTheta + j) = -skew_f.m[i][j] * dt;
      F(core::kEskfV + i, core::kEskfBa + j) = -tr.r_b_to_w.m[i][j] * dt;
      F(core::kEskfTheta + i, core::kEskfBg + j) = -tr.r_b_to_w.m[i][j] * dt;
    }
  }
  return F;
}

/// Process noise of one interval from the continuous densities (docs/eskf.md, "Discretisation").
Dense process_noise(const core::EskfSettings& s, ld dt) {
  const ld qa = ld(s.accel_noise_density) * s.accel_noise_density;
  const ld qg = ld(s.gyro_noise_density) * s.gyro_noise_density;
  const ld qba = ld(s.accel_bias_walk) * s.accel_bias_walk;
  const ld qbg = ld(s.gyro_bias_walk) * s.gyro_bias_walk;
  Dense Q(S);
  for (int i = 0; i < 3; ++i) {
    Q(core::kEskfP + i, core::kEskfP + i) = qa * dt * dt * dt / 3;
    Q(core::kEskfP + i, core::kEskfV + i) = Q(core::kEskfV + i, core::kEskfP + i) = qa * dt * dt / 2;
    Q(core::kEskfV + i, core::kEskfV + i) = qa * dt;
    Q(core::kEskfTheta + i, core::kEskfTheta + i) = qg * dt;
    Q(core::kEskfBa + i, core::kEskfBa + i) = qba * dt;
    Q(core::kEskfBg + i, core::kEskfBg + i) = qbg * dt;
  }
  return Q;
}

// ---- The forward pass, recording what the batch problem needs.

struct Sample {
  core::EskfTransition transition;  ///< the prediction that led to this sample
  EskfMatrix p_prior, p_post;
  EskfVector d;  ///< correction injected by this sample's updates
  Vec3 p_w, v_w, ba_b, bg_b;
  Quat q_b_to_w;
};

/// One scalar measurement row about the sample's prior nominal state.
struct Row {
  size_t k;
  EskfVector h;
  double noise_var;
  double y;  ///< residual + h (corrections of sample k before it)
};

class RecordedRun {
 public:
  explicit RecordedRun(const core::EskfSettings& settings) : f_(settings) {}
  core::Eskf& filter() { return f_; }

  void predict(const Vec3& accel_b, const Vec3& gyro_b, double dt_s) { f_.predict(accel_b, gyro_b, dt_s); }

  void update_block(int offset, const Vec3& residual, const Vec3& noise_var) {
    const EskfVector before = f_.correction_since_predict();
    ASSERT_TRUE(f_.update_block(offset, residual, noise_var));
    for (int i = 0; i < 3; ++i) {  // diagonal R: three independent rows
      EskfVector h;
      h.a[offset + i][0] = 1;
      rows_.push_back({samples_.size(), h, noise_var[i], residual[i] + before.a[offset + i][0]});
    }
  }
  void update_state(int index, double residual, double noise_var) {
    const EskfVector before = f_.correction_since_predict();
    ASSERT_TRUE(f_.update_state(index, residual, noise_var));
    EskfVector h;
    h.a[index][0] = 1;
    rows_.push_back({samples_.size(), h, noise_var, residual + before.a[index][0]});
  }
  void update_scalar(const EskfVector& h, double residual, double noise_var) {
    const EskfVector before = f_.correction_since_predict();
    ASSERT_TRUE(f_.update_scalar(h, residual, noise_var));
    double hd = 0;
    for (int i = 0; i < S; ++i) hd += h.a[i][0] * before.a[i][0];
    rows_.push_back({samples_.size(), h, noise_var, residual + hd});
  }

  /// After a sample's predict() and updates, as the pipeline does.
  void end_sample(RtsSmoother* smoother) {
    samples_.push_back({f_.last_transition(), f_.prior_covariance(), f_.covariance(),
                        f_.correction_since_predict(), f_.p_w(), f_.v_w(), f_.accel_bias_b(),
                        f_.gyro_bias_b(), f_.q_b_to_w()});
    smoother->push(f_);
  }

  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<Row>& rows() const { return rows_; }

 private:
  core::Eskf f_;
  std::vector<Sample> samples_;
  std::vector<Row> rows_;
};

/// The MAP error states e_k of the linear problem above: one dense information-form solve over
/// all N*15 unknowns.
std::vector<EskfVector> batch_solution(const RecordedRun& run, const core::EskfSettings& settings) {
  const std::vector<Sample>& x = run.samples();
  const int n = int(x.size());
  Dense A(n * S);
  std::vector<ld> b(size_t(n * S), 0);
  auto d_of = [&](int k, int i) { return ld(x[size_t(k)].d.a[i][0]); };

  // Prior: e_0 + d_0 ~ N(0, P_0-).
  const Dense W0 = inverse_spd(to_dense(x[0].p_prior));
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j) {
      A(i, j) += W0(i, j);
      b[size_t(i)] -= W0(i, j) * d_of(0, j);
    }
  // Dynamics: residual e_{k+1} - F e_k + d_{k+1}, weight Q^-1.
  for (int k = 0; k + 1 < n; ++k) {
    const core::EskfTransition& tr = x[size_t(k + 1)].transition;
    const Dense F = transition_matrix(tr);
    const Dense W = inverse_spd(process_noise(settings, tr.dt_s));
    Dense WF(S), FtWF(S);  // W F and F^T W F
    for (int i = 0; i < S; ++i)
      for (int j = 0; j < S; ++j)
        for (int l = 0; l < S; ++l) WF(i, j) += W(i, l) * F(l, j);
    for (int i = 0; i < S; ++i)
      for (int j = 0; j < S; ++j)
        for (int l = 0; l < S; ++l) FtWF(i, j) += F(l, i) * WF(l, j);
    const int r0 = k * S, r1 = (k + 1) * S;
    for (int i = 0; i < S; ++i) {
      for (int j = 0; j < S; ++j) {
        A(r0 + i, r0 + j) += FtWF(i, j);
        A(r0 + i, r1 + j) -= WF(j, i);
        A(r1 + i, r0 + j) -= WF(i, j);
        A(r1 + i, r1 + j) += W(i, j);
        b[size_t(r0 + i)] += WF(j, i) * d_of(k + 1, j);
        b[size_t(r1 + i)] -= W(i, j) * d_of(k + 1, j);
      }
    }
  }
  // Updates: residual h e_k - (y - h d_k), weight 1/R.
  for (const Row& r : run.rows()) {
    const int k = int(r.k);
    ld c = r.y;
    for (int i = 0; i < S; ++i) c -= ld(r.h.a[i][0]) * d_of(k, i);
    for (int i = 0; i < S; ++i) {
      const ld hi = r.h.a[i][0];
      if (hi == 0) continue;
      for (int j = 0; j < S; ++j) A(k * S + i, k * S + j) += hi * ld(r.h.a[j][0]) / r.noise_var;
      b[size_t(k * S + i)] += hi * c / r.noise_var;
    }
  }
  EXPECT_TRUE(cholesky(&A));
  const std::vector<ld> e = cholesky_solve(A, b);
  std::vector<EskfVector> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < S; ++i) out[size_t(k)].a[i][0] = double(e[size_t(k * S + i)]);
  return out;
}

/// A short run at 100 Hz: ZUPTs at the start and the end while the specific force moves the
/// sensor (so their residuals are far from zero), a height and a mixed position-velocity
/// measurement in between, and a position fix on one of the last ZUPT samples (two updates on
/// one sample, the second about the nominal state the first corrected).
void drive(RecordedRun* run, RtsSmoother* smoother, int n, int inflate_after = -1) {
  core::Eskf& f = run->filter();
  const Quat q0 = Quat::from_euler({0.08, -0.05, 0.6});  // roll, pitch, yaw
  f.reset(q0, Vec3{2e-3, -1e-3, 5e-4});
  const double dt = 0.01;
  const Vec3 zupt_var{2.25e-4, 2.25e-4, 2.25e-4};  // (0.015 m/s)^2
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    // Specific force: gravity seen in the body frame plus a swing-like push; the gyro turns the
    // foot so that F changes from sample to sample.
    const Vec3 push_b{1.5 * std::sin(12 * t), -0.6 + 0.8 * t, 0.9 * std::cos(9 * t)};
    const Vec3 accel_b = f.q_b_to_w().rotate_inverse(Vec3{0, 0, core::kStandardGravity_mps2}) + push_b;
    const Vec3 gyro_b{0.5 * std::sin(7 * t), -0.3 + 2.0 * t, 0.4};
    run->predict(accel_b, gyro_b, dt);
    if (k < 5 || k >= n - 6) run->update_block(core::kEskfV, -f.v_w(), zupt_var);
    if (k == n / 3) run->update_state(core::kEskfP + 2, 0.004 - f.p_w().z, 1e-6);
    if (k == n / 2) {
      EskfVector h;
      h.a[core::kEskfP + 0][0] = 1;
      h.a[core::kEskfV + 1][0] = 0.5;
      run->update_scalar(h, 0.01 - (f.p_w().x + 0.5 * f.v_w().y), 1e-4);
    }
    if (k == n - 3) run->update_state(core::kEskfP + 0, 0.02 - f.p_w().x, 1e-6);
    run->end_sample(smoother);
    // A variance added between two samples (an uncertainty from outside, a release): the next
    // prior is no longer F P+ F^T + Q.
    if (k == inflate_after) f.add_variance(core::kEskfV + 0, 1e-3);
  }
}

double rotation_angle(const Quat& a, const Quat& b) {
  const Quat d = a * b.conjugate();
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2 * std::atan2(s, std::fabs(d.w));
}

/// The 30-sample run of drive(), recorded and pushed into a smoother.
class RtsSmootherRun : public ::testing::Test {
 protected:
  void SetUp() override { drive(&run, &smoother, 30); }
  const core::EskfSettings settings;
  RecordedRun run{settings};
  RtsSmoother smoother;
};

TEST_F(RtsSmootherRun, EqualsTheBatchLeastSquaresSolution) {
  const std::vector<Sample>& x = run.samples();
  ASSERT_EQ(x.size(), 30u);
  ASSERT_EQ(smoother.size(), x.size());

  // The recorded transitions and the settings' Q are what the filter propagated with:
  // P_{k+1}- = F P_k+ F^T + Q (else the batch below would solve another problem).
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    const Dense F = transition_matrix(x[k + 1].transition);
    const Dense Q = process_noise(settings, x[k + 1].transition.dt_s);
    const Dense P = to_dense(x[k].p_post);
    for (int i = 0; i < S; ++i)
      for (int j = 0; j < S; ++j) {
        ld v = Q(i, j);
        for (int l = 0; l < S; ++l)
          for (int m = 0; m < S; ++m) v += F(i, l) * P(l, m) * F(j, m);
        const double scale = std::sqrt(x[k + 1].p_prior.a[i][i] * x[k + 1].p_prior.a[j][j]);
        ASSERT_NEAR(double(v), x[k + 1].p_prior.a[i][j], 1e-12 * scale) << k << " " << i << " " << j;
      }
  }

  const std::vector<EskfVector> e = batch_solution(run, settings);
  const std::vector<SmoothedState> sm = smoother.smooth();
  ASSERT_EQ(sm.size(), x.size());
  EXPECT_EQ(smoother.failures(), 0u);

  // The scale of the smoothing correction, per block.
  double e_p = 0, e_v = 0, e_theta = 0;
  for (const EskfVector& ek : e)
    for (int i = 0; i < 3; ++i) {
      e_p = std::max(e_p, std::fabs(ek.a[core::kEskfP + i][0]));
      e_v = std::max(e_v, std::fabs(ek.a[core::kEskfV + i][0]));
      e_theta = std::max(e_theta, std::fabs(ek.a[core::kEskfTheta + i][0]));
    }
  // The smoothed walk differs clearly from the filtered one: a smoother returning the filtered
  // states has relative error 1 below.
  EXPECT_GT(e_p, 1e-3);    // m
  EXPECT_GT(e_v, 1e-2);    // m/s
  EXPECT_GT(e_theta, 1e-4);  // rad

  // Tolerance: 1e-9 of each block's largest correction. Both sides are exact algebra of the
  // same problem, so only rounding separates them; an algebraic slip (a wrong covariance,
  // transition or correction term) is off by 1e-4 to 1 of the correction. 1e-9 leaves room for
  // a reference solved where long double is plain double (then about 4e-11 here).
  constexpr double kRel = 1e-9;
  double worst_p = 0, worst_v = 0, worst_theta = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    core::EskfState batch{x[k].p_w, x[k].v_w, x[k].q_b_to_w, x[k].ba_b, x[k].bg_b};
    batch.inject(e[k]);
    worst_p = std::max(worst_p, (sm[k].p_w - batch.p_w).norm() / e_p);
    worst_v = std::max(worst_v, (sm[k].v_w - batch.v_w).norm() / e_v);
    worst_theta = std::max(worst_theta, rotation_angle(sm[k].q_b_to_w, batch.q_b_to_w) / e_theta);
  }
  EXPECT_LE(worst_p, kRel);
  EXPECT_LE(worst_v, kRel);
  EXPECT_LE(worst_theta, kRel);
  std::printf("relative error p %.3g v %.3g theta %.3g; max correction p %.3g m v %.3g m/s theta %.3g rad\n",
              worst_p, worst_v, worst_theta, e_p, e_v, e_theta);
}

TEST_F(RtsSmootherRun, LastSmoothedStateIsTheFilteredOne) {
  const std::vector<SmoothedState> sm = smoother.smooth();
  ASSERT_EQ(sm.size(), 30u);
  const core::Eskf& f = run.filter();
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_EQ(sm.back().p_w.x, f.p_w().x);
  EXPECT_EQ(sm.back().p_w.y, f.p_w().y);
  EXPECT_EQ(sm.back().p_w.z, f.p_w().z);
  EXPECT_EQ(sm.back().v_w.x, f.v_w().x);
  EXPECT_EQ(sm.back().v_w.y, f.v_w().y);
  EXPECT_EQ(sm.back().v_w.z, f.v_w().z);
  EXPECT_LE(rotation_angle(sm.back().q_b_to_w, f.q_b_to_w()), 8 * eps);  // renormalised only
  // ... while the last sample's ZUPT reaches back to the one before it.
  EXPECT_GT((sm[28].v_w - run.samples()[28].v_w).norm(), 1e-3);  // m/s
}

/// The RTS recursion in long double over the priors the filter recorded (or, with
/// `propagated`, over F P+ F^T + Q in their place).
std::vector<EskfVector> reference_rts(const std::vector<Sample>& x, const core::EskfSettings& settings,
                                      bool propagated) {
  const size_t n = x.size();
  std::vector<EskfVector> out(n);
  std::vector<ld> e(S, 0);
  for (size_t k = n - 1; k-- > 0;) {
    const Dense F = transition_matrix(x[k + 1].transition);
    const Dense P = to_dense(x[k].p_post);
    Dense prior = to_dense(x[k + 1].p_prior);
    if (propagated) {
      const Dense Q = process_noise(settings, x[k + 1].transition.dt_s);
      for (int i = 0; i < S; ++i)
        for (int j = 0; j < S; ++j) {
          ld v = Q(i, j);
          for (int l = 0; l < S; ++l)
            for (int m = 0; m < S; ++m) v += F(i, l) * P(l, m) * F(j, m);
          prior(i, j) = v;
        }
    }
    std::vector<ld> b(S);
    for (int i = 0; i < S; ++i) b[size_t(i)] = e[size_t(i)] + ld(x[k + 1].d.a[i][0]);
    const Dense inv = inverse_spd(prior);
    std::vector<ld> y(S, 0), fty(S, 0);
    for (int i = 0; i < S; ++i)
      for (int j = 0; j < S; ++j) y[size_t(i)] += inv(i, j) * b[size_t(j)];
    for (int i = 0; i < S; ++i)
      for (int j = 0; j < S; ++j) fty[size_t(i)] += F(j, i) * y[size_t(j)];
    for (int i = 0; i < S; ++i) {
      e[size_t(i)] = 0;
      for (int j = 0; j < S; ++j) e[size_t(i)] += P(i, j) * fty[size_t(j)];
      out[k].a[i][0] = double(e[size_t(i)]);
    }
  }
  return out;
}

// The smoother keeps only what it cannot recompute: a prior the filter changed between samples
// is kept whole, and the result is the RTS recursion over the filter's own priors.
TEST(RtsSmoother, KeepsAPriorTheFilterChangedBetweenSamples) {
  const core::EskfSettings settings;
  RecordedRun run{settings};
  RtsSmoother smoother;
  drive(&run, &smoother, 30, 12);
  const std::vector<Sample>& x = run.samples();
  const std::vector<SmoothedState> sm = smoother.smooth();
  ASSERT_EQ(sm.size(), x.size());
  EXPECT_EQ(smoother.failures(), 0u);
  const std::vector<EskfVector> exact = reference_rts(x, settings, false);
  const std::vector<EskfVector> wrong = reference_rts(x, settings, true);
  double scale = 0, worst = 0, apart = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    core::EskfState want{x[k].p_w, x[k].v_w, x[k].q_b_to_w, x[k].ba_b, x[k].bg_b};
    want.inject(exact[k]);
    core::EskfState other{x[k].p_w, x[k].v_w, x[k].q_b_to_w, x[k].ba_b, x[k].bg_b};
    other.inject(wrong[k]);
    scale = std::max(scale, (want.p_w - x[k].p_w).norm());
    worst = std::max(worst, (sm[k].p_w - want.p_w).norm());
    apart = std::max(apart, (other.p_w - want.p_w).norm());
  }
  EXPECT_GT(scale, 1e-3);           // m: the smoothing moves the walk
  EXPECT_GT(apart, 1e-3 * scale);   // the changed prior matters ...
  EXPECT_LE(worst, 1e-9 * scale);   // ... and the smoother used it
}

TEST(RtsSmoother, OneRecordGivesTheFilteredState) {
  core::Eskf f;
  f.reset(Quat::from_euler({0.1, 0.2, 0.3}), Vec3{});
  f.predict(Vec3{0.3, -0.2, 9.9}, Vec3{0.1, 0.0, -0.2}, 0.01);
  ASSERT_TRUE(f.update_block(core::kEskfV, Vec3{0.02, -0.01, 0.03}, Vec3{1e-4, 1e-4, 1e-4}));
  RtsSmoother smoother;
  smoother.push(f);
  const std::vector<SmoothedState> sm = smoother.smooth();
  ASSERT_EQ(sm.size(), 1u);
  EXPECT_EQ(smoother.failures(), 0u);
  EXPECT_EQ(sm[0].p_w.x, f.p_w().x);
  EXPECT_EQ(sm[0].p_w.y, f.p_w().y);
  EXPECT_EQ(sm[0].p_w.z, f.p_w().z);
  EXPECT_EQ(sm[0].v_w.x, f.v_w().x);
  EXPECT_EQ(sm[0].v_w.y, f.v_w().y);
  EXPECT_EQ(sm[0].v_w.z, f.v_w().z);
  EXPECT_LE(rotation_angle(sm[0].q_b_to_w, f.q_b_to_w()), 8 * std::numeric_limits<double>::epsilon());
  EXPECT_TRUE(RtsSmoother{}.smooth().empty());
}

/// The metric, or NaN (which fails every bound) when it is missing.
double metric(const eval::RecordingResult& r, const std::string& name) {
  for (const auto& [n, v] : r.metrics)
    if (n == name) return v;
  return std::nan("");
}

// On the Vicon walks the smoother is not worse than the causal filter it smooths, in total and
// within a margin on each trial: it is optimal for the linearised model only, and the ZUPTs
// towards the ends of a stance are not exact, so a single trial may lose a little (the worst,
// vicon-2017-11-22-11-30-14, measured 11 % worse; the total 5 % better).
TEST(RtsSmoother, NotWorseThanTheFilterOnTheViconWalks) {
  const std::filesystem::path manifest = std::filesystem::path(footnav::test::data_dir()) / "manifest.json";
  if (!std::filesystem::exists(manifest))
    GTEST_SKIP() << "no manifest.json in FOOTNAV_DATA (" << footnav::test::data_dir() << ")";
  const auto m = eval::read_manifest(manifest);
  ASSERT_TRUE(m.ok()) << m.error;
  double total_causal_m = 0, total_smoothed_m = 0;
  int trials = 0;
  for (const eval::RecordingEntry& r : m.value.recordings) {
    if (r.id.rfind("vicon-", 0) != 0) continue;
    // The ESKF without the rolling contact, the still foot's rate and the gait's rhythm: on
    // today's default the smoother loses the crawl (0.076 m against 0.043 m) and the gaitmap
    // walks, and with the rhythm the run 2017-11-27-11-18-11 (0.178 m against 0.137 m), not yet
    // solved (docs/eskf.md, "Smoother").
    TrackOptions o;
    o.eskf.use_rolling_contact = false;
    o.eskf.use_yaw_rate_update = false;
    o.eskf.detector.rhythm_gain = 1;
    o.method = "eskf";
    const eval::RecordingResult causal = eval::evaluate_recording(r, o);
    o.method = "eskf-smooth";
    const eval::RecordingResult smoothed = eval::evaluate_recording(r, o);
    ASSERT_TRUE(causal.ok()) << r.id << ": " << causal.error;
    ASSERT_TRUE(smoothed.ok()) << r.id << ": " << smoothed.error;
    const double a = metric(causal, "armse_2d_m"), b = metric(smoothed, "armse_2d_m");
    ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << "no armse_2d_m for " << r.id;
    EXPECT_TRUE(b <= 1.25 * a + 0.005) << r.id << ": eskf " << a << " m, eskf-smooth " << b << " m";
    total_causal_m += a;
    total_smoothed_m += b;
    ++trials;
  }
  ASSERT_GE(trials, 3) << "too few Vicon trials in " << manifest;
  EXPECT_LE(total_smoothed_m, total_causal_m) << "summed armse_2d_m over " << trials << " Vicon trials";
}

}  // namespace
}  // namespace footnav::pipeline
