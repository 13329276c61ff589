// The 15-state error-state Kalman filter of foot-mounted inertial navigation (Foxlin 2005;
// Nilsson et al., OpenShoe, 2012; Sola, "Quaternion kinematics for the error-state Kalman
// filter", 2017, Sec. 5 and 7). docs/eskf.md derives every matrix below.
//
// Nominal state: p_w, v_w, q_b_to_w, accelerometer bias ba_b, gyro bias bg_b.
// Error state dx = [dp_w, dv_w, dtheta_w, dba_b, dbg_b] (15), with the attitude error a small
// rotation in the world frame: R_true = Exp(dtheta_w) R_nominal (Sola Sec. 7, global error).
//
// Discretisation: the noise figures are continuous-time densities, so the covariance added per
// interval is density^2 * dt (and the integrated terms dt^3/3, dt^2/2 for position): the filter
// gives the same uncertainty per second at any sample rate. Measurement noise of the updates
// applied on every stance sample is scaled the same way (variance * dt_ref / dt), so a second of
// stance carries the same information at 100 Hz as at 400 Hz.
//
// Covariance: propagated exploiting the block structure of F (about 650 multiply-adds instead
// of 2 x 15^3, the second product on the upper triangle only), updated as P - K (P H^T)^T on
// the upper triangle and mirrored: exactly symmetric after every step.
#pragma once

#include <cstdint>

#include "footnav/core/math/quat.hpp"
#include "footnav/core/math/small_matrix.hpp"

namespace footnav::core {

inline constexpr int kEskfStates = 15;
using EskfMatrix = Matrix<kEskfStates, kEskfStates>;
using EskfVector = Matrix<kEskfStates, 1>;

/// Offsets of the error-state blocks.
enum EskfBlock : int { kEskfP = 0, kEskfV = 3, kEskfTheta = 6, kEskfBa = 9, kEskfBg = 12 };

/// The nominal state; its error state dx holds each member's offset at the EskfBlock of its
/// name (the attitude's as a small world-frame rotation).
struct EskfState {
  Vec3 p_w;       ///< m, ENU
  Vec3 v_w;       ///< m/s, ENU
  Quat q_b_to_w;
  Vec3 ba_b;      ///< m/s^2: accelerometer bias
  Vec3 bg_b;      ///< rad/s: gyro bias

  /// x (+) dx: R_true = Exp(dtheta_w) R (Sola Eq. 282 with the world-frame error), the rest added.
  void inject(const EskfVector& dx);
};

struct EskfSettings {
  real accel_noise_density = real(0.2);      ///< m/s^2/sqrt(Hz): white specific-force noise, inflated for impacts
  real gyro_noise_density = real(1.5e-3);    ///< rad/s/sqrt(Hz): white angular-rate noise
  real accel_bias_walk = real(1.0e-3);       ///< m/s^3/sqrt(Hz): accelerometer bias random walk
  real gyro_bias_walk = real(2.0e-5);        ///< rad/s^2/sqrt(Hz): gyro bias random walk
  real init_position_std_m = real(1.0e-4);   ///< m: the origin is the first stance, by definition
  real init_velocity_std_mps = real(0.01);   ///< m/s
  real init_tilt_std_rad = real(0.02);       ///< rad: roll and pitch from gravity
  real init_yaw_std_rad = real(1.0e-4);      ///< rad: heading 0 defines the world's x axis
  real init_accel_bias_std_mps2 = real(0.1); ///< m/s^2
  real init_gyro_bias_std_rad_s = real(3.0e-3);  ///< rad/s, after the start-up average
  /// Bounds of the bias estimates: beyond any MEMS sensor's (MPU-6050 zero-g offset up to
  /// 0.08 g, zero-rate offset up to 20 deg/s), so an estimate driven there is garbage in.
  real max_accel_bias_mps2 = real(2.0);      ///< m/s^2 per axis
  real max_gyro_bias_rad_s = real(0.4);      ///< rad/s per axis
  /// s: the covariance is propagated once this long (at the prediction nearest the interval's
  /// end) from the predictions' summed increments (sum of R dt and of f_w dt, dt) with the
  /// process noise of the whole interval; the nominal state still every prediction, and the
  /// updates in between use the covariance as last propagated. 0: every prediction (the
  /// smoother needs 0: it reads one transition and prior per prediction). For the device's
  /// cost (docs/eskf.md, "Cost on the device").
  real covariance_interval_s = 0;
  /// s the gyro's samples lag the accelerometer's (their signal chains differ): the specific
  /// force is rotated with the attitude this long after the interval's middle. 0: the middle,
  /// the attitude of the specific force's instant when both are sampled together.
  real gyro_delay_s = real(0.0025);
};

/// What one prediction used, for the smoother: F = I + blocks built from these.
struct EskfTransition {
  Mat3 r_b_to_w;   ///< attitude at the start of the interval
  Vec3 f_w;        ///< m/s^2: specific force in the world frame (bias removed)
  real dt_s = 0;   ///< s
};

class Eskf {
 public:
  explicit Eskf(const EskfSettings& settings = {});

  /// Nominal state and covariance from the initial attitude and gyro bias.
  void reset(const Quat& q_b_to_w, const Vec3& gyro_bias_b);

  /// Starts again where the foot is: position (and its variance) kept, at rest, biases zero,
  /// the attitude given; for a filter that lost itself (garbage in).
  void relevel(const Quat& q_b_to_w);

  /// Strapdown integration of one interval and covariance propagation (Sola Eq. 260, 269).
  void predict(const Vec3& accel_b, const Vec3& gyro_b, real dt_s);

  /// Direct observation of the 3 states at `offset` (kEskfV for zero velocity, kEskfBg for
  /// zero angular rate: the gyro then reads its bias): residual = z - h(x), noise variance per
  /// axis (positive). Returns false (state untouched) for a variance that is not or a residual
  /// or covariance column that is not finite.
  bool update_block(int offset, const Vec3& residual, const Vec3& noise_var);

  /// A scalar measurement with Jacobian h (1 x 15).
  bool update_scalar(const EskfVector& h, real residual, real noise_var);

  /// Adds var to the variance of one state (an uncertainty the filter did not know of).
  void add_variance(int index, real var);
  /// Adds var * u u^T to the 3x3 block at `offset`: uncertainty along one direction (|u| = 1).
  void add_variance_along(int offset, const Vec3& u, real var);
  /// add_variance_along as process noise of the last prediction beyond the model's (a clipped
  /// reading's unknown rotation): the prior has it too, as if predict() had added it. Before
  /// any update of the sample.
  void add_process_variance_along(int offset, const Vec3& u, real var);
  /// u^T P u of the 3x3 block at `offset`: the variance along one direction (|u| = 1).
  real variance_along(int offset, const Vec3& u) const;

  /// A direct observation of one state (h = the unit row at `index`, e.g. kEskfP + 2 for
  /// height): update_scalar without the product P h^T.
  bool update_state(int index, real residual, real noise_var);

  /// update_scalar and update_state with the correction added to *held instead of injected:
  /// the nominal state stays as it is until inject_held(held), so that several updates take one
  /// injection. A later update's residual is taken at the state the injection will give (for
  /// position and velocity x + held, what the injection adds); its P is the updated one.
  /// Returns false (nothing added) where update_scalar and update_state do; held nullptr is
  /// update_scalar / update_state (the correction injected at once).
  bool update_scalar_held(const EskfVector& h, real residual, real noise_var, EskfVector* held);
  bool update_state_held(int index, real residual, real noise_var, EskfVector* held);
  /// Injects the corrections the held updates summed (and completes P after them).
  void inject_held(const EskfVector& held);

  const EskfState& state() const { return x_; }
  const Vec3& p_w() const { return x_.p_w; }
  const Vec3& v_w() const { return x_.v_w; }
  const Quat& q_b_to_w() const { return x_.q_b_to_w; }
  const Vec3& accel_bias_b() const { return x_.ba_b; }
  const Vec3& gyro_bias_b() const { return x_.bg_b; }
  /// The covariance at the last propagation and the updates since.
  const EskfMatrix& covariance() const { return P_; }
  /// The covariance after the last propagation, before any update (for the smoother).
  const EskfMatrix& prior_covariance() const { return P_prior_; }
  /// The transition of the last propagation (with covariance_interval_s > 0 between two
  /// propagations it may hold the first prediction of the next).
  const EskfTransition& last_transition() const { return transition_; }
  /// The error injected into the nominal state since the last predict() (sum of updates).
  const EskfVector& correction_since_predict() const { return correction_; }
  const EskfSettings& settings() const { return settings_; }

 private:
  void inject(const EskfVector& dx);
  /// Propagates the covariance over the predictions since the last propagation.
  void propagate_pending();
  /// The scalar update given P h^T and the innovation variance S = h P h^T + R; with held the
  /// correction is added there and P's lower triangle left for inject_held().
  bool update_scalar_with(const EskfVector& Ph, real S, real residual, EskfVector* held);
  /// P h^T and h P h^T + noise_var over the nonzero terms of h, from P's upper triangle.
  real project(const EskfVector& h, real noise_var, EskfVector* Ph) const;
  /// Column `index` of P, from its upper triangle.
  void column(int index, EskfVector* Ph) const;

  EskfSettings settings_;
  EskfState x_;
  alignas(64) EskfMatrix P_;
  // The predictions not yet propagated into P_ (in the padding before P_prior_'s line): the
  // first one's transition in transition_, from the second on the sums of R dt and f_w dt.
  Mat3 pending_r_dt_;
  Vec3 pending_f_dt_;
  real pending_dt_ = 0;
  int pending_n_ = 0;
  alignas(64) EskfMatrix P_prior_;
  EskfTransition transition_;
  EskfVector correction_;
};

/// P <- F P F^T for the block-sparse F of one interval (also used by the smoother).
void eskf_propagate_covariance(const EskfTransition& tr, EskfMatrix* P);
/// P <- P + Q for an interval of dt_s (what predict() adds after the propagation).
void eskf_add_process_noise(const EskfSettings& settings, real dt_s, EskfMatrix* P);
/// F P (left product only), the block-sparse way.
void eskf_apply_transition(const EskfTransition& tr, EskfMatrix* M);

}  // namespace footnav::core
