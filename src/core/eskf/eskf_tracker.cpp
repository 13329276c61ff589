// Zero-velocity-aided ESKF tracker (Foxlin 2005; Nilsson et al. 2012; docs/eskf.md).
#include "footnav/core/eskf/eskf_tracker.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

namespace {

/// Roll and pitch that turn the mean specific force to +z (zero yaw): the first stance.
Quat attitude_from_gravity(const Vec3& accel_mean_b) {
  const Vec3 up_b = accel_mean_b.normalized();
  const Euler e{std::atan2(up_b.y, up_b.z), std::atan2(-up_b.x, std::sqrt(up_b.y * up_b.y + up_b.z * up_b.z)), 0};
  return Quat::from_euler(e);
}

}  // namespace

EskfTracker::EskfTracker(const EskfTrackerSettings& settings)
    : settings_(settings), filter_(settings.filter), detector_(settings.detector), pivot_(settings.pivot),
      mag_aid_(settings.mag), dominant_(settings.dominant), walk_mag_(settings.walk_mag), gate_(settings.gate) {
  reset();
}

void EskfTracker::reset() {
  filter_.reset(Quat::identity(), Vec3{});
  detector_.reset();
  pivot_.reset();
  mag_aid_.reset();
  dominant_.reset();
  walk_mag_.reset();
  diag_ = EskfTrackerDiagnostics{};
  diag_.mag_calibrated = settings_.has_mag_calibration || !settings_.mag_calibrate_from_walk;
  walk_cal_ = LevelledMagCalibration{};
  reference_h_lev_ = Vec3{};
  reference_h_lev_n_ = 0;
  faults_ = TrackerFaults{};
  gate_.reset();
  init_accel_sum_ = init_gyro_sum_ = Vec3{};
  init_count_ = 0;
  init_still_s_ = 0;
  samples_ = 0;
  in_swing_ = false;
  swung_ = false;
  steps_ = 0;
  level_ref_valid_ = false;
  level_ref_z_m_ = 0;
  level_active_ = false;
  step_start_w_ = swing_start_w_ = Vec3{};
  step_start_t_s_ = 0;
  step_first_sample_ = 0;
  vz_max_ = vz_min_ = 0;
  inconsistent_s_ = 0;
  stance_update_dt_s_ = 0;
  stance_s_ = 0;
  step_pending_ = false;
  pending_step_ = StepEvent{};
  last_pose_ = Pose{};
}

void EskfTracker::initialise() {
  const Vec3 a = init_accel_sum_ / real(init_count_);
  const Vec3 w = settings_.init_gyro_bias_from_stillness ? init_gyro_sum_ / real(init_count_) : Vec3{};
  filter_.reset(attitude_from_gravity(a), w);
  diag_.common.initialised = true;
  level_ref_valid_ = true;
  level_ref_z_m_ = 0;
  level_active_ = true;  // the start-up stance is the height reference
  stance_update_dt_s_ = stance_s_ = 0;  // the start-up stance's updates begin here
}

void EskfTracker::stance_updates(const ImuSample& s, const Vec3& w_w, real sample_dt_s, bool stance_begins,
                                 bool first_stance_sample) {
  const EskfTrackerSettings& st = settings_;
  const ZeroVelocityDiagnostics& zd = detector_.diagnostics();
  const bool quiet = zd.statistic < st.zupt_threshold_ratio * zd.threshold;
  if (st.use_magnetometer) mag_sample(s, sample_dt_s, quiet);
  // The updates on a stance's first sample, then once stance_update_interval_s (at the sample
  // nearest its end), each for the stance time since the last.
  const bool continues = !stance_begins;
  stance_update_dt_s_ = continues ? stance_update_dt_s_ + sample_dt_s : sample_dt_s;
  stance_s_ = continues ? stance_s_ + sample_dt_s : sample_dt_s;
  if (continues && !first_stance_sample && stance_s_ > kStanceEverySample_s &&
      stance_update_dt_s_ + sample_dt_s / 2 < st.stance_update_interval_s)
    return;
  const real dt_s = stance_update_dt_s_;
  stance_update_dt_s_ = 0;
  // Per-sample variances scaled by reference_dt / dt: the same information per second of stance.
  const real scale = st.reference_dt_s / (dt_s > real(1e-6) ? dt_s : real(1e-6));
  const real vv = st.zupt_velocity_std_mps * st.zupt_velocity_std_mps * scale;
  if (!quiet) {
    ++diag_.stance_without_zupt;
  } else {
    const real v_before_sq = filter_.v_w().squared_norm();
    // The contact stands still; the sensor h above it moves at w x (h up) while the foot rolls.
    const Vec3 v_sensor_w = st.use_rolling_contact ? w_w.cross(Vec3{0, 0, pivot_.height_m()}) : Vec3{};
    if (filter_.update_block(kEskfV, v_sensor_w - filter_.v_w(), {vv, vv, vv})) {
      ++diag_.zupts;
    } else {
      ++faults_.rejected_updates;
    }
    const bool moving = v_before_sq > st.relevel_velocity_mps * st.relevel_velocity_mps;
    inconsistent_s_ = moving ? inconsistent_s_ + dt_s : 0;
    if (inconsistent_s_ >= st.relevel_after_s) {
      // Tilt from gravity, the heading kept.
      const Euler tilt = attitude_from_gravity(s.accel_b).to_euler();
      const Euler now = filter_.q_b_to_w().to_euler();
      filter_.relevel(Quat::from_euler(Euler{tilt.roll, tilt.pitch, now.yaw}));
      inconsistent_s_ = 0;
      ++faults_.attitude_resets;
    }
  }
  // A foot that is truly still: its rate is the gyro's bias (the heel-to-toe roll and a turn's
  // pivot are not). Worked out only when a rate update is on.
  bool still = false;
  Vec3 rate_b;
  if (st.use_zaru || st.use_yaw_rate_update) {
    rate_b = s.gyro_b - filter_.gyro_bias_b();
    const real max = st.still_rate_max_rad_s;
    still = !(max > 0) || rate_b.squared_norm() < max * max;
  }
  if (st.use_zaru && still) {
    const real vw = st.zaru_rate_std_rad_s * st.zaru_rate_std_rad_s * scale;
    if (!filter_.update_block(kEskfBg, rate_b, {vw, vw, vw})) ++faults_.rejected_updates;
  }
  // The heading rate's and the level's corrections are injected together (one injection, one
  // mirror of P): the level is linear in the height, so its residual at the height the
  // injection gives is the one it would have after the heading rate's alone.
  EskfVector held;
  bool holding = false;
  if (st.use_yaw_rate_update && still && zd.statistic < st.yaw_rate_gate * zd.threshold) {
    // z = 0 = (R (gyro - bg))_z. With R_true = Exp(dtheta) R: d/d dtheta = [u_y, -u_x, 0]
    // (u = R w), d/d dbg = -(row z of R).
    const Mat3 r = filter_.q_b_to_w().to_matrix();
    const Vec3 u = filter_.q_b_to_w().rotate(s.gyro_b - filter_.gyro_bias_b());
    EskfVector h;
    h.a[kEskfTheta + 0][0] = u.y;
    h.a[kEskfTheta + 1][0] = -u.x;
    for (int j = 0; j < 3; ++j) h.a[kEskfBg + j][0] = -r.m[2][j];
    const real vy = st.yaw_rate_std_rad_s * st.yaw_rate_std_rad_s * scale;
    if (filter_.update_scalar_held(h, -u.z, vy, &held)) {
      ++diag_.yaw_rate_updates;
      holding = true;
    } else {
      ++faults_.rejected_updates;
    }
  }
  if (st.use_level_aid) {
    const real z_w = filter_.p_w().z + held.a[kEskfP + 2][0];  // as the injection will add it
    if (first_stance_sample) {
      // Paper Eq. (13) in spirit: a step that changed height less than a stair is level.
      level_active_ = level_ref_valid_ && std::fabs(z_w - level_ref_z_m_) < st.level_step_max_m;
    }
    if (level_active_) {
      const real vz = st.level_height_std_m * st.level_height_std_m * scale;
      if (filter_.update_state_held(kEskfP + 2, level_ref_z_m_ - z_w, vz, &held)) {
        if (first_stance_sample) ++diag_.level_aids;
        holding = true;
      } else {
        ++faults_.rejected_updates;
      }
    }
  }
  if (holding) filter_.inject_held(held);
}

void EskfTracker::mag_sample(const ImuSample& s, real dt_s, bool quiet_stance) {
  if (!s.has_mag || !quiet_stance) return;
  const Quat& q = filter_.q_b_to_w();
  if (settings_.has_mag_calibration) {
    mag_aid_.add(q.rotate(settings_.mag_calibration.apply(s.mag_b)), dt_s);
    return;
  }
  // Levelled by roll and pitch (paper Eq. 4): H_lev = Rz(-yaw) (R m), the frame the walk's
  // calibration lives in; cos and sin of the yaw straight from R (yaw = atan2(R10, R00)).
  const Mat3 r = q.to_matrix();
  const Vec3 m_w = r * s.mag_b;
  const real n = std::sqrt(r.m[0][0] * r.m[0][0] + r.m[1][0] * r.m[1][0]);
  if (!(n > 0)) return;
  const real cy = r.m[0][0] / n, sy = r.m[1][0] / n;
  const Vec3 h_lev{cy * m_w.x + sy * m_w.y, -sy * m_w.x + cy * m_w.y, m_w.z};
  if (settings_.mag_calibrate_from_walk) walk_mag_.add(h_lev, cy, sy);
  if (!diag_.mag_calibrated) return;
  const Vec3 c = settings_.mag_calibrate_from_walk ? walk_cal_.apply(h_lev) : h_lev;
  mag_aid_.add(Vec3{cy * c.x - sy * c.y, sy * c.x + cy * c.y, c.z}, dt_s);
}

void EskfTracker::mag_stance_end(double t_s) {
  // The stance's mean levelled reading, as the walk's calibration has it (only its level part
  // is used: the reference heading). Read before end_stance() starts the next stance.
  const Vec3 stance_h_lev = walk_mag_.stance_mean();
  const bool stance_has_field = walk_mag_.stance_readings() > 0;
  if (!settings_.has_mag_calibration && settings_.mag_calibrate_from_walk) {
    const WalkMagSolution& sol = walk_mag_.end_stance();
    diag_.walk_mag = sol.quality;
    if (sol.solved && sol.quality.ok) {
      if (diag_.mag_calibrated && reference_h_lev_n_ > 0) {
        // The reference heading is the field's under the calibration in use: it moves with it.
        const Vec3 ref = reference_h_lev_ / real(reference_h_lev_n_);
        const Vec3 before = walk_cal_.apply(ref), after = sol.calibration.apply(ref);
        mag_aid_.shift_reference(std::atan2(after.y, after.x) - std::atan2(before.y, before.x));
      }
      if (!diag_.mag_calibrated) diag_.walk_mag_ready_s = t_s;
      walk_cal_ = sol.calibration;
      diag_.mag_calibrated = true;
    }
  }
  const MagHeadingMeasurement m = mag_aid_.end_stance();
  diag_.mag = mag_aid_.diagnostics();
  mag_aid_.begin_stance();
  if (m.verdict == MagStance::kLearning && stance_has_field) {
    reference_h_lev_ += stance_h_lev;
    ++reference_h_lev_n_;
  }
  if (m.verdict == MagStance::kUnsteady || m.verdict == MagStance::kDisturbed) ++faults_.disturbed_mag;
  if (m.verdict != MagStance::kHeading) return;
  // h = the horizontal angle of Exp(dtheta) u, u the field in the world frame:
  // d h / d dtheta = [-u_z u_x, -u_z u_y, u_x^2 + u_y^2] / (u_x^2 + u_y^2).
  const Vec3& u = m.field_w;
  const real n2 = u.x * u.x + u.y * u.y;
  if (!(n2 > 0)) return;
  EskfVector h;
  h.a[kEskfTheta + 0][0] = -u.z * u.x / n2;
  h.a[kEskfTheta + 1][0] = -u.z * u.y / n2;
  h.a[kEskfTheta + 2][0] = 1;
  const real residual = wrap_angle(m.reference_rad - m.heading_rad);
  const real var = settings_.mag.heading_std_rad * settings_.mag.heading_std_rad;
  // The innovation's variance h P h^T + R, for the gate.
  const EskfMatrix& P = filter_.covariance();
  real hph = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) hph += h.a[kEskfTheta + i][0] * P.a[kEskfTheta + i][kEskfTheta + j] * h.a[kEskfTheta + j][0];
  const real gate = settings_.mag.gate_sigma;
  if (residual * residual > gate * gate * (hph + var)) {
    ++faults_.disturbed_mag;
    return;
  }
  if (filter_.update_scalar(h, residual, var)) {
    ++diag_.mag_heading_updates;
  } else {
    ++faults_.rejected_updates;
  }
}

TrackerOutput EskfTracker::push(const ImuSample& in) { return push_stance(in, nullptr); }

TrackerOutput EskfTracker::push(const ImuSample& in, bool stance) { return push_stance(in, &stance); }

TrackerOutput EskfTracker::push_stance(const ImuSample& in, const bool* given_stance) {
  TrackerOutput out;
  const uint64_t index = samples_++;
  const GatedSample g = gate_.check(in, &faults_);
  const ImuSample& s = g.sample;
  out.pose = last_pose_;
  out.pose.t_s = s.t_s;
  out.pose.step = steps_;
  // A sample that is not integrated holds the pose (the detector needs an interval).
  if (g.first ? !g.usable : !(g.dt_s > 0)) {
    last_pose_ = out.pose;
    return out;
  }
  const real dt = g.first ? settings_.reference_dt_s : g.dt_s;  // the first sample only feeds the detector

  const bool detected = detector_.update(s.accel_b, s.gyro_b, dt);
  const bool stance = given_stance != nullptr ? *given_stance : detected;
  const ZeroVelocityDiagnostics& zd = detector_.diagnostics();
  diag_.detector = zd;

  if (!diag_.common.initialised) {
    // Start-up: average the first stillness; initialise once long enough, or when the walk starts.
    if (stance) {
      init_accel_sum_ += s.accel_b;
      init_gyro_sum_ += s.gyro_b;
      ++init_count_;
      init_still_s_ += dt;
      if (init_still_s_ >= settings_.init_duration_s) initialise();
    } else if (init_still_s_ >= settings_.init_min_duration_s) {
      initialise();
    } else {
      init_accel_sum_ = init_gyro_sum_ = Vec3{};
      init_count_ = 0;
      init_still_s_ = 0;
    }
    if (!diag_.common.initialised) {
      out.pose.stance = stance;
      last_pose_ = out.pose;
      return out;
    }
  }

  // The step that ended at the last stance is final now that the foot moves again.
  if (!stance && !in_swing_ && step_pending_) {
    out.step_ended = true;
    out.step = pending_step_;
    out.step.p_end_w = last_pose_.p_w;
    out.step.p_end_sample = index - 1;  // last_pose_'s sample
    step_pending_ = false;
  }
  const Vec3 p_before_w = last_pose_.p_w;
  filter_.predict(s.accel_b, s.gyro_b, dt);
  if (const uint8_t clipped = clipped_axes(s.gyro_b, settings_.gate.gyro_full_scale_rad_s, settings_.gyro_clip)) {
    // The rotation a clipped axis missed: unknown, as attitude noise about that axis.
    const real sd = settings_.clipped_rate_std_rad_s * dt;
    for (int k = 0; k < 3; ++k) {
      if (!(clipped & (1u << k))) continue;
      Vec3 axis_b;
      axis_b[k] = 1;
      filter_.add_process_variance_along(kEskfTheta, filter_.q_b_to_w().rotate(axis_b), sd * sd);
      ++diag_.clipped_rates;
    }
  }
  out.dt_s = dt;
  out.advanced = true;

  if (!stance) {
    if (!in_swing_) {
      in_swing_ = true;
      step_start_w_ = p_before_w;
      swing_start_w_ = filter_.p_w();
      step_start_t_s_ = s.t_s;
      step_first_sample_ = index;
      vz_max_ = vz_min_ = 0;
      level_ref_z_m_ = filter_.p_w().z;  // the stance just left is the next step's reference
      if (!swung_ && settings_.release_start_gyro_bias) {
        // The still-rate updates of the standing start pinned the bias; the walk learns its own.
        // Only about the vertical, the axis those updates see and the zero-velocity ones do not.
        const real v0 = settings_.filter.init_gyro_bias_std_rad_s * settings_.filter.init_gyro_bias_std_rad_s;
        const Vec3 up_b = filter_.q_b_to_w().rotate_inverse(Vec3{0, 0, 1});
        const real p = filter_.variance_along(kEskfBg, up_b);
        if (p < v0) filter_.add_variance_along(kEskfBg, up_b, v0 - p);
      }
      swung_ = true;
      if (settings_.use_magnetometer) mag_stance_end(s.t_s);
      if (settings_.use_rolling_contact) {
        pivot_.solve();
        diag_.pivot_height_m = pivot_.height_m();
      }
    }
    inconsistent_s_ = 0;
    const real vz = filter_.v_w().z;
    vz_max_ = vz > vz_max_ ? vz : vz_max_;
    vz_min_ = vz < vz_min_ ? vz : vz_min_;
  } else {
    Vec3 w_w;  // the world angular rate, for the rolling contact only
    if (settings_.use_rolling_contact) {
      w_w = filter_.q_b_to_w().rotate(s.gyro_b - filter_.gyro_bias_b());
      // Rotated only where the contact's sums read it (a rolling foot's samples).
      Vec3 accel_w;
      if (pivot_.takes_accel(w_w))
        accel_w = filter_.q_b_to_w().rotate(s.accel_b - filter_.accel_bias_b()) - Vec3{0, 0, kStandardGravity_mps2};
      pivot_.add(w_w, accel_w, dt, in_swing_);
    }
    bool first_stance_sample = false;
    const bool stance_begins = in_swing_;
    if (in_swing_) {
      in_swing_ = false;
      const Vec3 moved = filter_.p_w() - swing_start_w_;
      const real moved_2d = std::sqrt(moved.x * moved.x + moved.y * moved.y);
      const bool too_short = moved_2d < settings_.min_step_length_m;
      const real hold_max = settings_.in_place_max_displacement_m;
      if (zd.in_place_swing && !(hold_max > 0 && moved_2d >= hold_max)) {
        // The foot did not step: it is where the swing began.
        ++diag_.common.in_place_swings;
        const real vp = settings_.in_place_position_std_m * settings_.in_place_position_std_m;
        if (!filter_.update_block(kEskfP, swing_start_w_ - filter_.p_w(), {vp, vp, vp}))
          ++faults_.rejected_updates;
      } else if (zd.short_swing || too_short) {
        ++diag_.common.short_swings;
      } else {
        first_stance_sample = true;
        StepEvent& e = pending_step_;
        e = StepEvent{};
        e.index = ++steps_;
        e.t_start_s = step_start_t_s_;
        e.t_end_s = s.t_s;
        e.first_sample = step_first_sample_;
        e.samples = uint32_t(index - step_first_sample_);
        e.p_start_w = step_start_w_;
        e.velocity_error_w = filter_.v_w();
        e.vz_max_mps = vz_max_;
        e.vz_min_mps = vz_min_;
        const real dz = filter_.p_w().z - level_ref_z_m_;
        e.height_class = std::fabs(dz) < settings_.level_step_max_m ? 0 : (dz > 0 ? 1 : -1);
      }
    }
    if (first_stance_sample && settings_.use_dominant_directions) {
      // The step's direction error is the heading error it was integrated with: H = d/d dtheta_z.
      real residual = 0;
      if (dominant_.step(filter_.p_w() - step_start_w_, &residual)) {
        const real sd = settings_.dominant.heading_std_rad;
        if (filter_.update_state(kEskfTheta + 2, residual, sd * sd)) {
          ++diag_.dominant_direction_updates;
        } else {
          ++faults_.rejected_updates;
        }
      }
    }
    stance_updates(s, w_w, dt, stance_begins, first_stance_sample);
    if (first_stance_sample) {
      pending_step_.heading_rad = filter_.q_b_to_w().to_euler().yaw;
      step_pending_ = true;
    }
  }

  out.pose.p_w = filter_.p_w();
  out.pose.v_w = filter_.v_w();
  out.pose.q_b_to_w = filter_.q_b_to_w();
  out.pose.stance = stance;
  out.pose.step = steps_;
  last_pose_ = out.pose;
  return out;
}

bool EskfTracker::external_update(const EskfVector& h, real residual, real noise_var) {
  if (!diag_.common.initialised) return false;
  if (!filter_.update_scalar(h, residual, noise_var)) {
    ++faults_.rejected_updates;
    return false;
  }
  last_pose_.p_w = filter_.p_w();
  last_pose_.v_w = filter_.v_w();
  last_pose_.q_b_to_w = filter_.q_b_to_w();
  return true;
}

TrackerOutput EskfTracker::finish() {
  TrackerOutput out;
  out.pose = last_pose_;
  if (step_pending_) {
    out.step_ended = true;
    out.step = pending_step_;
    out.step.p_end_w = last_pose_.p_w;
    out.step.p_end_sample = samples_ - 1;  // last_pose_'s sample
    step_pending_ = false;
  }
  return out;
}

}  // namespace footnav::core
