// 15-state error-state Kalman filter (Sola 2017, Sec. 5 and 7; OpenShoe, Nilsson et al. 2012).
#include "footnav/core/eskf/eskf.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/math/device_float.hpp"

namespace footnav::core {

namespace {

// Rows [r0, r0+3) of M += B * rows [s0, s0+3) of M, for all 15 columns.
void add_block_rows(EskfMatrix* M, int r0, const Mat3& B, int s0) {
  for (int j = 0; j < kEskfStates; ++j) {
    const real x0 = M->a[s0][j], x1 = M->a[s0 + 1][j], x2 = M->a[s0 + 2][j];
    for (int i = 0; i < 3; ++i)
      M->a[r0 + i][j] += B.m[i][0] * x0 + B.m[i][1] * x1 + B.m[i][2] * x2;
  }
}

// Finite from the exponent's bits: without an FPU std::isfinite is two soft-float comparisons.
bool finite_bits(real x) {
  if constexpr (sizeof(real) == 4) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7F800000u) != 0x7F800000u;
  } else {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FF0000000000000u) != 0x7FF0000000000000u;
  }
}

// x != 0 from the bits (+0 and -0 are zero, a NaN is not), without a soft-float comparison.
bool nonzero_bits(real x) {
  if constexpr (sizeof(real) == 4) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFu) != 0;
  } else {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFFFFFFFFFu) != 0;
  }
}

// One scalar update on the upper triangle of P: with ph = P h^T and S = h P h^T + r,
// P+ = P - ph ph^T / S (the optimal gain's update, symmetric by construction, so only j >= i
// is computed; exactly the Joseph form's value for that gain at a third of its cost) and
// dx += ph y / S. It stays positive definite here because every update observes states the
// prediction keeps well above rounding (docs/eskf.md, "Covariance update").
void scalar_update_upper(const real* ph, real S, real y, EskfMatrix* P, EskfVector* dx) {
  const real inv_s = real(1) / S;
  for (int i = 0; i < kEskfStates; ++i) {
    // P - k ph is -k ph + P to the bit: the device's multiply-add (math/device_float.hpp).
    const real k = ph[i] * inv_s, minus_k = -k;
    dx->a[i][0] = fma_real(k, y, dx->a[i][0]);
    for (int j = i; j < kEskfStates; ++j) P->a[i][j] = fma_real(minus_k, ph[j], P->a[i][j]);
  }
}

// acc + (b0 y0 + b1 y1 + b2 y2) and acc + (p x + q y): on the device multiply-adds into acc
// (math/device_float.hpp, one rounding each), on the host these expressions as they were.
real add_dot3(real acc, const real* b, real y0, real y1, real y2) {
#if defined(FOOTNAV_DEVICE_FLOAT)
  return fma_real(b[2], y2, fma_real(b[1], y1, fma_real(b[0], y0, acc)));
#else
  return acc + (b[0] * y0 + b[1] * y1 + b[2] * y2);
#endif
}

real add_dot2(real acc, real p, real x, real q, real y) {
#if defined(FOOTNAV_DEVICE_FLOAT)
  return fma_real(q, y, fma_real(p, x, acc));
#else
  return acc + (p * x + q * y);
#endif
}

// var u u^T added to the 3x3 block of *P at `offset`.
void add_outer(int offset, const Vec3& u, real var, EskfMatrix* P) {
  const real c[3] = {u.x, u.y, u.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P->a[offset + i][offset + j] += var * c[i] * c[j];
}

void mirror_upper(EskfMatrix* P) {
  for (int i = 1; i < kEskfStates; ++i)
    for (int j = 0; j < i; ++j) P->a[i][j] = P->a[j][i];
}

}  // namespace

void eskf_apply_transition(const EskfTransition& tr, EskfMatrix* M) {
  // F = I + [dt I at (p, v)], [-[f_w]x dt at (v, theta)], [-R dt at (v, ba)], [-R dt at (theta, bg)].
  // Rows in the order p, v, theta so each reads rows not yet modified.
  const real dt = tr.dt_s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < kEskfStates; ++j) M->a[kEskfP + i][j] += dt * M->a[kEskfV + i][j];
  const Mat3 minus_skew_f = Mat3::skew(tr.f_w) * (-dt);
  const Mat3 minus_r = tr.r_b_to_w * (-dt);
  add_block_rows(M, kEskfV, minus_skew_f, kEskfTheta);
  add_block_rows(M, kEskfV, minus_r, kEskfBa);
  add_block_rows(M, kEskfTheta, minus_r, kEskfBg);
}

void eskf_propagate_covariance(const EskfTransition& tr, EskfMatrix* P) {
  // P' = F P F^T on the structure of F = I + [dt I at (p, v)], [A = -[f_w]x dt at (v, theta)],
  // [B = -R dt at (v, ba)] and [B at (theta, bg)]: only the blocks F changes, only the upper
  // triangle of P', zero terms (F's identity and zero blocks, A's zero diagonal) left out.
  // The same sums in the same order as F P then (F P) F^T on whole blocks, so the same result
  // to the bit: 486 multiplications instead of 648 (docs/eskf.md, "Prediction").
  const real dt = tr.dt_s;
  const Vec3& f = tr.f_w;
  // A = -[f]x dt: A01 = f_z dt, A02 = -f_y dt, A10 = -f_z dt, A12 = f_x dt, A20 = f_y dt, A21 = -f_x dt.
  const real a01 = f.z * dt, a02 = -f.y * dt, a12 = f.x * dt;
  const real a10 = -a01, a20 = -a02, a21 = -a12;
  const Mat3 B = tr.r_b_to_w * (-dt);
  real (*a)[kEskfStates] = P->a;
  // M = F P, in place, rows p, v, theta (each reads rows not yet modified), only the columns
  // the upper triangle of M F^T reads: row block p all, v from v on, theta from theta on.
  // x += dt y as fma_real(dt, y, x) (the same to the bit on the host; the device's multiply-add,
  // math/device_float.hpp), the sums through add_dot3 / add_dot2.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < kEskfStates; ++j) a[kEskfP + i][j] = fma_real(dt, a[kEskfV + i][j], a[kEskfP + i][j]);
  for (int j = kEskfV; j < kEskfStates; ++j) {
    const real x0 = a[kEskfTheta][j], x1 = a[kEskfTheta + 1][j], x2 = a[kEskfTheta + 2][j];
    a[kEskfV][j] = add_dot2(a[kEskfV][j], a01, x1, a02, x2);
    a[kEskfV + 1][j] = add_dot2(a[kEskfV + 1][j], a10, x0, a12, x2);
    a[kEskfV + 2][j] = add_dot2(a[kEskfV + 2][j], a20, x0, a21, x1);
  }
  for (int j = kEskfV; j < kEskfStates; ++j) {
    const real y0 = a[kEskfBa][j], y1 = a[kEskfBa + 1][j], y2 = a[kEskfBa + 2][j];
    for (int i = 0; i < 3; ++i) a[kEskfV + i][j] = add_dot3(a[kEskfV + i][j], B.m[i], y0, y1, y2);
  }
  for (int j = kEskfTheta; j < kEskfStates; ++j) {
    const real y0 = a[kEskfBg][j], y1 = a[kEskfBg + 1][j], y2 = a[kEskfBg + 2][j];
    for (int i = 0; i < 3; ++i) a[kEskfTheta + i][j] = add_dot3(a[kEskfTheta + i][j], B.m[i], y0, y1, y2);
  }
  // P' = M F^T as column operations on M, only where j >= i, columns p, v, theta in that order
  // (each reads columns not yet modified); the columns of the biases are M's.
  for (int i = 0; i < kEskfP + 3; ++i)
    for (int k = 0; k < 3; ++k) a[i][kEskfP + k] = fma_real(dt, a[i][kEskfV + k], a[i][kEskfP + k]);
  for (int i = 0; i < kEskfV + 3; ++i) {
    const real x0 = a[i][kEskfTheta], x1 = a[i][kEskfTheta + 1], x2 = a[i][kEskfTheta + 2];
    const real y0 = a[i][kEskfBa], y1 = a[i][kEskfBa + 1], y2 = a[i][kEskfBa + 2];
#if defined(FOOTNAV_DEVICE_FLOAT)
    a[i][kEskfV] = add_dot2(add_dot3(a[i][kEskfV], B.m[0], y0, y1, y2), a01, x1, a02, x2);
    a[i][kEskfV + 1] = add_dot2(add_dot3(a[i][kEskfV + 1], B.m[1], y0, y1, y2), a10, x0, a12, x2);
    a[i][kEskfV + 2] = add_dot2(add_dot3(a[i][kEskfV + 2], B.m[2], y0, y1, y2), a20, x0, a21, x1);
#else
    a[i][kEskfV] += B.m[0][0] * y0 + (a01 * x1 + B.m[0][1] * y1) + (a02 * x2 + B.m[0][2] * y2);
    a[i][kEskfV + 1] += (a10 * x0 + B.m[1][0] * y0) + B.m[1][1] * y1 + (a12 * x2 + B.m[1][2] * y2);
    a[i][kEskfV + 2] += (a20 * x0 + B.m[2][0] * y0) + (a21 * x1 + B.m[2][1] * y1) + B.m[2][2] * y2;
#endif
  }
  for (int i = 0; i < kEskfTheta + 3; ++i) {
    const real y0 = a[i][kEskfBg], y1 = a[i][kEskfBg + 1], y2 = a[i][kEskfBg + 2];
    for (int k = 0; k < 3; ++k) a[i][kEskfTheta + k] = add_dot3(a[i][kEskfTheta + k], B.m[k], y0, y1, y2);
  }
  for (int i = 1; i < kEskfStates; ++i)
    for (int j = 0; j < i; ++j) a[i][j] = a[j][i];
}

void eskf_add_process_noise(const EskfSettings& s, real dt, EskfMatrix* P) {
  // From continuous densities (rate independent). White specific force integrates into
  // velocity (dt) and position (dt^3/3, cross dt^2/2); isotropic noise stays isotropic in the
  // world frame.
  const real qa = s.accel_noise_density * s.accel_noise_density;
  const real qg = s.gyro_noise_density * s.gyro_noise_density;
  const real qba = s.accel_bias_walk * s.accel_bias_walk;
  const real qbg = s.gyro_bias_walk * s.gyro_bias_walk;
  for (int i = 0; i < 3; ++i) {
    P->a[kEskfP + i][kEskfP + i] += qa * dt * dt * dt / 3;
    P->a[kEskfP + i][kEskfV + i] += qa * dt * dt / 2;
    P->a[kEskfV + i][kEskfP + i] += qa * dt * dt / 2;
    P->a[kEskfV + i][kEskfV + i] += qa * dt;
    P->a[kEskfTheta + i][kEskfTheta + i] += qg * dt;
    P->a[kEskfBa + i][kEskfBa + i] += qba * dt;
    P->a[kEskfBg + i][kEskfBg + i] += qbg * dt;
  }
}

Eskf::Eskf(const EskfSettings& settings) : settings_(settings) { reset(Quat::identity(), Vec3{}); }

void Eskf::reset(const Quat& q_b_to_w, const Vec3& gyro_bias_b) {
  x_ = EskfState{Vec3{}, Vec3{}, q_b_to_w.normalized(), Vec3{}, gyro_bias_b};
  P_ = EskfMatrix{};
  const EskfSettings& s = settings_;
  for (int i = 0; i < 3; ++i) {
    P_.a[kEskfP + i][kEskfP + i] = s.init_position_std_m * s.init_position_std_m;
    P_.a[kEskfV + i][kEskfV + i] = s.init_velocity_std_mps * s.init_velocity_std_mps;
    P_.a[kEskfBa + i][kEskfBa + i] = s.init_accel_bias_std_mps2 * s.init_accel_bias_std_mps2;
    P_.a[kEskfBg + i][kEskfBg + i] = s.init_gyro_bias_std_rad_s * s.init_gyro_bias_std_rad_s;
  }
  P_.a[kEskfTheta][kEskfTheta] = P_.a[kEskfTheta + 1][kEskfTheta + 1] =
      s.init_tilt_std_rad * s.init_tilt_std_rad;
  P_.a[kEskfTheta + 2][kEskfTheta + 2] = s.init_yaw_std_rad * s.init_yaw_std_rad;
  P_prior_ = P_;
  transition_ = EskfTransition{Mat3::identity(), Vec3{}, 0};
  correction_ = EskfVector{};
  pending_n_ = 0;
  pending_dt_ = 0;
}

void Eskf::relevel(const Quat& q_b_to_w) {
  const Vec3 p_w = x_.p_w;
  real p_var[3];
  for (int i = 0; i < 3; ++i) p_var[i] = P_.a[kEskfP + i][kEskfP + i];
  reset(q_b_to_w, Vec3{});
  x_.p_w = p_w;
  for (int i = 0; i < 3; ++i) P_.a[kEskfP + i][kEskfP + i] = p_var[i];
  P_prior_ = P_;
}

void Eskf::predict(const Vec3& accel_b, const Vec3& gyro_b, real dt) {
  correction_ = EskfVector{};
  const Vec3 f_b = accel_b - x_.ba_b;
  const Vec3 w_b = gyro_b - x_.bg_b;
  // Attitude: q <- q (x) Exp(w dt) (Sola Eq. 260c). The specific force is rotated with the
  // mid-interval attitude (second order in dt), or, for a gyro whose samples lag the
  // accelerometer's by gyro_delay_s, with the attitude that much later (docs/eskf.md, "Prediction").
  const Quat half_turn = Quat::from_rotation_vector(w_b * (dt / 2));
  const Quat q_mid = x_.q_b_to_w * half_turn;  // unit to rounding: both factors are
  const Quat q_f = settings_.gyro_delay_s != 0
                       ? x_.q_b_to_w * Quat::from_rotation_vector(w_b * (dt / 2 + settings_.gyro_delay_s))
                       : q_mid;
  const Vec3 f_w = q_f.rotate(f_b);
  const Vec3 a_w = f_w + kGravity_w;
  x_.p_w += x_.v_w * dt + a_w * (dt * dt / 2);
  x_.v_w += a_w * dt;
  x_.q_b_to_w = (q_mid * half_turn).normalized();  // Exp(w dt) = Exp(w dt / 2)^2

  const Mat3 r = q_f.to_matrix();
  // The first prediction of an interval is held as it is (so that one alone propagates as
  // before, to the bit), the sums start with the second.
  if (pending_n_ == 0) {
    transition_ = EskfTransition{r, f_w, dt};
  } else {
    if (pending_n_ == 1) {
      pending_r_dt_ = transition_.r_b_to_w * transition_.dt_s;
      pending_f_dt_ = transition_.f_w * transition_.dt_s;
    }
    pending_r_dt_ = pending_r_dt_ + r * dt;
    pending_f_dt_ += f_w * dt;
  }
  pending_dt_ += dt;
  ++pending_n_;
  // Propagate at the prediction nearest the interval's end.
  if (pending_dt_ + dt / 2 >= settings_.covariance_interval_s) propagate_pending();
}

void Eskf::propagate_pending() {
  if (pending_n_ == 0) return;
  const real dt = pending_dt_;
  if (pending_n_ > 1) {
    // F = I + the summed first-order blocks over the whole interval (p, v: dt; v, theta:
    // -[sum f_w dt]x; v, ba and theta, bg: -sum R dt), the products of two blocks (dt^2 terms)
    // left out as in every single prediction.
    const real inv_dt = real(1) / dt;
    transition_ = EskfTransition{pending_r_dt_ * inv_dt, pending_f_dt_ * inv_dt, dt};
  }
  pending_n_ = 0;
  pending_dt_ = 0;
  eskf_propagate_covariance(transition_, &P_);
  eskf_add_process_noise(settings_, dt, &P_);  // of the whole interval
  P_prior_ = P_;
}

void Eskf::add_variance(int index, real var) { P_.a[index][index] += var; }

real Eskf::variance_along(int offset, const Vec3& u) const {
  const real c[3] = {u.x, u.y, u.z};
  real p = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p += c[i] * P_.a[offset + i][offset + j] * c[j];
  return p;
}

void Eskf::add_variance_along(int offset, const Vec3& u, real var) { add_outer(offset, u, var, &P_); }

void Eskf::add_process_variance_along(int offset, const Vec3& u, real var) {
  add_outer(offset, u, var, &P_);
  add_outer(offset, u, var, &P_prior_);
}

bool Eskf::update_block(int o, const Vec3& residual, const Vec3& noise_var) {
  // With R diagonal the three components are independent measurements, so three scalar
  // updates in sequence give the batch update's P and dx (up to rounding): no 3x3 inverse, no
  // 15x3 gain, and each on the upper triangle only. The state is checked before any of it is
  // touched: a positive variance per axis keeps every S positive.
  for (int k = 0; k < 3; ++k) {
    if (!(noise_var[k] > real(0)) || !std::isfinite(noise_var[k]) || !std::isfinite(residual[k])) return false;
    for (int i = 0; i < kEskfStates; ++i)
      if (!finite_bits(P_.a[i][o + k])) return false;
  }
  EskfVector dx;
  for (int k = 0; k < 3; ++k) {
    const int c = o + k;
    real ph[kEskfStates];  // column c of P, read from the upper triangle
    for (int i = 0; i < c; ++i) ph[i] = P_.a[i][c];
    for (int i = c; i < kEskfStates; ++i) ph[i] = P_.a[c][i];
    // The residual of this component after the components before it (the measurement is linear).
    scalar_update_upper(ph, ph[c] + noise_var[k], residual[k] - dx.a[c][0], &P_, &dx);
  }
  mirror_upper(&P_);
  inject(dx);
  return true;
}

real Eskf::project(const EskfVector& h, real noise_var, EskfVector* Ph) const {
  // P h^T and h P h^T over the nonzero terms of h only (a heading-rate row has 5 of 15), each
  // P_ij read where j >= i: the lower triangle may wait for its mirror (the held updates).
  int nz[kEskfStates];
  int n = 0;
  for (int j = 0; j < kEskfStates; ++j)
    if (nonzero_bits(h.a[j][0])) nz[n++] = j;
  for (int i = 0; i < kEskfStates; ++i) {
    real s = 0;
    for (int k = 0; k < n; ++k) {
      const int c = nz[k];
      s = fma_real(i <= c ? P_.a[i][c] : P_.a[c][i], h.a[c][0], s);
    }
    Ph->a[i][0] = s;
  }
  real S = noise_var;
  for (int k = 0; k < n; ++k) S = fma_real(h.a[nz[k]][0], Ph->a[nz[k]][0], S);
  return S;
}

void Eskf::column(int index, EskfVector* Ph) const {
  for (int i = 0; i < index; ++i) Ph->a[i][0] = P_.a[i][index];
  for (int i = index; i < kEskfStates; ++i) Ph->a[i][0] = P_.a[index][i];
}

bool Eskf::update_scalar(const EskfVector& h, real residual, real noise_var) {
  return update_scalar_held(h, residual, noise_var, nullptr);
}

bool Eskf::update_state(int index, real residual, real noise_var) {
  return update_state_held(index, residual, noise_var, nullptr);
}

bool Eskf::update_scalar_held(const EskfVector& h, real residual, real noise_var, EskfVector* held) {
  EskfVector Ph;
  const real S = project(h, noise_var, &Ph);
  return update_scalar_with(Ph, S, residual, held);
}

bool Eskf::update_state_held(int index, real residual, real noise_var, EskfVector* held) {
  EskfVector Ph;  // P h^T: the column at index
  column(index, &Ph);
  return update_scalar_with(Ph, Ph.a[index][0] + noise_var, residual, held);
}

void Eskf::inject_held(const EskfVector& held) {
  mirror_upper(&P_);
  inject(held);
}

bool Eskf::update_scalar_with(const EskfVector& Ph, real S, real residual, EskfVector* held) {
  if (!(S > real(0)) || !std::isfinite(S)) return false;
  if (held != nullptr) {
    scalar_update_upper(&Ph.a[0][0], S, residual, &P_, held);
    return true;
  }
  EskfVector dx;
  scalar_update_upper(&Ph.a[0][0], S, residual, &P_, &dx);
  mirror_upper(&P_);
  inject(dx);
  return true;
}

namespace {

Vec3 block(const EskfVector& dx, int offset) {
  return Vec3{dx.a[offset][0], dx.a[offset + 1][0], dx.a[offset + 2][0]};
}

void clamp(Vec3* v, real limit) {
  for (int i = 0; i < 3; ++i) {
    real& x = (*v)[i];
    x = x > limit ? limit : (x < -limit ? -limit : x);
  }
}

}  // namespace

void EskfState::inject(const EskfVector& dx) {
  p_w += block(dx, kEskfP);
  v_w += block(dx, kEskfV);
  q_b_to_w = Quat::from_rotation_vector(block(dx, kEskfTheta)) * q_b_to_w;  // unit to rounding (the next predict() normalizes)
  ba_b += block(dx, kEskfBa);
  bg_b += block(dx, kEskfBg);
}

void Eskf::inject(const EskfVector& dx) {
  x_.inject(dx);
  clamp(&x_.ba_b, settings_.max_accel_bias_mps2);
  clamp(&x_.bg_b, settings_.max_gyro_bias_rad_s);
  for (int i = 0; i < kEskfStates; ++i) correction_.a[i][0] += dx.a[i][0];
  // The reset Jacobian I - [dtheta/2]x is left out: dtheta is small after every update.
}

}  // namespace footnav::core
