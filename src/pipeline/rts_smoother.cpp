// Rauch-Tung-Striebel smoother over the ESKF (see rts_smoother.hpp for the recursion).
#include "footnav/pipeline/rts_smoother.hpp"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace footnav::pipeline {

namespace {

using core::EskfMatrix;
using core::EskfVector;
using core::kEskfStates;
using core::real;

/// Solves P y = b for symmetric positive definite P (Cholesky); false if P is not.
bool cholesky_solve(const EskfMatrix& P, const EskfVector& b, EskfVector* y) {
  constexpr int N = kEskfStates;
  double l[N][N];
  double inv[N];  // 1 / l[j][j]: one division a column instead of one an entry
  for (int j = 0; j < N; ++j) {
    double d = P.a[j][j];
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > 0)) return false;
    inv[j] = 1 / std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      double s = P.a[i][j];
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s * inv[j];
    }
  }
  double z[N];
  for (int i = 0; i < N; ++i) {
    double s = b.a[i][0];
    for (int k = 0; k < i; ++k) s -= l[i][k] * z[k];
    z[i] = s * inv[i];
  }
  for (int i = N - 1; i >= 0; --i) {
    double s = z[i];
    for (int k = i + 1; k < N; ++k) s -= l[k][i] * z[k];
    z[i] = s * inv[i];
  }
  for (int i = 0; i < N; ++i) y->a[i][0] = real(z[i]);
  return true;
}

/// F^T y for the block-sparse F of one interval (eskf.hpp).
EskfVector transition_transpose_times(const core::EskfTransition& tr, const EskfVector& y) {
  EskfVector z = y;
  const real dt = tr.dt_s;
  const core::Mat3 a = core::Mat3::skew(tr.f_w) * (-dt);  // (v, theta) block
  const core::Mat3 b = tr.r_b_to_w * (-dt);                 // (v, ba) and (theta, bg) blocks
  for (int i = 0; i < 3; ++i) {
    z.a[core::kEskfV + i][0] += dt * y.a[core::kEskfP + i][0];
    for (int k = 0; k < 3; ++k) {
      z.a[core::kEskfTheta + i][0] += a.m[k][i] * y.a[core::kEskfV + k][0];
      z.a[core::kEskfBa + i][0] += b.m[k][i] * y.a[core::kEskfV + k][0];
      z.a[core::kEskfBg + i][0] += b.m[k][i] * y.a[core::kEskfTheta + k][0];
    }
  }
  return z;
}

constexpr std::size_t kHugePage = std::size_t(2) << 20;

void pack(const EskfMatrix& m, real* upper) {
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = i; j < kEskfStates; ++j) *upper++ = m.a[i][j];
}

void unpack(const real* upper, EskfMatrix* m) {
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = i; j < kEskfStates; ++j) m->a[i][j] = m->a[j][i] = *upper++;
}

/// P_{k+1}- as predict() makes it from P_k+.
EskfMatrix propagated(const EskfMatrix& post, const core::EskfTransition& tr, const core::EskfSettings& s) {
  EskfMatrix p = post;
  core::eskf_propagate_covariance(tr, &p);
  core::eskf_add_process_noise(s, tr.dt_s, &p);
  return p;
}

/// The same matrix up to rounding: a prior the filter changed otherwise differs by far more.
bool same_covariance(const EskfMatrix& a, const EskfMatrix& b) {
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = 0; j < kEskfStates; ++j) {
      const double scale = std::sqrt(std::fabs(double(b.a[i][i]) * double(b.a[j][j])));
      if (!(std::fabs(double(a.a[i][j]) - double(b.a[i][j])) <= 1e-12 * scale)) return false;
    }
  return true;
}

}  // namespace

void RtsSmoother::FreeChunk::operator()(Record* p) const { std::free(p); }

void RtsSmoother::push(const core::Eskf& f) {
  if (size_ == chunks_.size() * kChunk) {
    const std::size_t bytes = (kChunk * sizeof(Record) + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (p == nullptr) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without it, 4 kB pages
#endif
    chunks_.emplace_back(static_cast<Record*>(p));
  }
  Record& r = at(size_);
  r.x = f.state();
  pack(f.covariance(), r.p_post);
  r.transition = f.last_transition();
  r.correction = f.correction_since_predict();
  r.prior = -1;
  if (size_ == 0) {
    settings_ = f.settings();
  } else if (!same_covariance(propagated(last_post_, r.transition, settings_), f.prior_covariance())) {
    r.prior = int64_t(priors_.size());
    priors_.push_back(f.prior_covariance());
  }
  last_post_ = f.covariance();
  ++size_;
}

std::vector<SmoothedState> RtsSmoother::smooth() {
  failures_ = 0;
  const std::size_t n = size_;
  std::vector<SmoothedState> out(n);
  EskfVector e;  // smoothed error of sample k+1 about its posterior nominal state
  EskfMatrix p_post;
  for (std::size_t i = n; i-- > 0;) {
    Record& r = at(i);
    unpack(r.p_post, &p_post);
    if (i + 1 < n) {
      const Record& next = at(i + 1);
      const EskfMatrix p_prior =
          next.prior < 0 ? propagated(p_post, next.transition, settings_) : priors_[std::size_t(next.prior)];
      const EskfVector about_prior = e + next.correction;
      EskfVector y;
      if (cholesky_solve(p_prior, about_prior, &y)) {
        e = p_post * transition_transpose_times(next.transition, y);
      } else {
        ++failures_;
        e = EskfVector{};
      }
    }
    out[i] = r.x;
    out[i].inject(e);
  }
  return out;
}

}  // namespace footnav::pipeline
