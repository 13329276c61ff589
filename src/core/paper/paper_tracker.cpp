#include "footnav/core/paper/paper_tracker.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/sensors/tilt_compass.hpp"

namespace footnav::core {

PaperTracker::PaperTracker(const PaperTrackerSettings& settings)
    : settings_(settings),
      ahrs_(settings.effective_ahrs()),
      heading_(settings.heading),
      gait_stance_(settings.gait),
      adaptive_stance_(settings.adaptive),
      stance_(settings.adaptive_stance ? static_cast<PaperStance*>(&adaptive_stance_) : &gait_stance_),
      zupt_(settings.zupt),
      height_(settings.height),
      gate_(settings.gate) {
  reset();
}

void PaperTracker::reset() {
  ahrs_.reset();
  heading_.reset(0);
  gait_stance_.reset();
  adaptive_stance_.reset();
  zupt_.begin();
  diag_ = PaperTrackerDiagnostics{};
  faults_ = TrackerFaults{};
  gate_.reset();
  init_accel_sum_ = init_gyro_sum_ = init_mag_sum_ = Vec3{};
  init_count_ = init_mag_count_ = 0;
  init_still_s_ = init_elapsed_s_ = 0;
  mag_ref_norm_uT_ = mag_ref_dip_rad_ = 0;
  mag_ref_dip_cos_ = 1;
  mag_ref_dip_sin_ = 0;
  mag_dip_tolerance_cos_ = std::cos(settings_.mag_dip_tolerance_rad);
  mag_ref_valid_ = false;
  norm_still_s_ = 0;
  samples_ = 0;
  in_swing_ = false;
  steps_ = 0;
  p_w_ = step_start_w_ = Vec3{};
  step_start_t_s_ = 0;
  step_first_sample_ = 0;
  last_pose_ = Pose{};
}

Quat PaperTracker::navigation_attitude() const {
  // The fused heading replaces the AHRS yaw: q_nav = Rz(h - y) * q.
  if (!settings_.use_magnetometer) return ahrs_.attitude();
  const real d = wrap_angle(diag_.fused_heading_rad - diag_.gyro_heading_rad);
  return (Quat::from_rotation_vector(Vec3{0, 0, d}) * ahrs_.attitude()).normalized();
}

bool PaperTracker::initialise_from_stillness(const ImuSample& s, real dt_s) {
  // Stillness before the attitude is known, by the stance component's attitude-free test.
  const bool still = stance_->still_without_attitude(s.accel_b, s.gyro_b, dt_s);
  const bool mag_ok = settings_.use_magnetometer && s.has_mag && s.mag_b.is_finite();
  if (still) {
    init_accel_sum_ += s.accel_b;
    init_gyro_sum_ += s.gyro_b;
    if (mag_ok) {
      init_mag_sum_ += settings_.mag_calibration.apply(s.mag_b);
      ++init_mag_count_;
    }
    ++init_count_;
    init_still_s_ += dt_s;
  }
  const bool long_enough = init_still_s_ >= settings_.init_duration_s;
  const bool moving_now = !still && init_still_s_ >= settings_.init_min_duration_s;
  // A walk that never stands still at the start: initialise from this sample alone.
  init_elapsed_s_ += dt_s;
  const bool give_up = !still && init_elapsed_s_ > 5 * settings_.init_duration_s;
  if (!still && !moving_now && !give_up) {
    // Not still long enough: start the average again.
    init_accel_sum_ = init_gyro_sum_ = init_mag_sum_ = Vec3{};
    init_count_ = init_mag_count_ = 0;
    init_still_s_ = 0;
    return false;
  }
  if (!long_enough && !moving_now && !give_up) return false;

  const real n = init_count_ > 0 ? real(init_count_) : real(1);
  const bool averaged = init_count_ > 0 && !give_up;
  const Vec3 accel = averaged ? init_accel_sum_ / n : s.accel_b;
  Vec3 gyro_bias = averaged && settings_.init_gyro_bias_from_stillness ? init_gyro_sum_ / n : Vec3{};
  // The same bound as the AHRS's own bias estimate: a "still" average polluted by spikes
  // must not leave a bias that makes every later rest look like motion.
  const real max_bias = settings_.ahrs.max_bias_rad_s;
  for (int j = 0; j < 3; ++j) gyro_bias[j] = std::fmax(-max_bias, std::fmin(max_bias, gyro_bias[j]));
  Euler e = tilt_from_gravity(accel);
  e.yaw = 0;
  if (averaged && init_mag_count_ > 0) {
    const Vec3 mag = init_mag_sum_ / real(init_mag_count_);
    e.yaw = compass_heading(mag, e.roll, e.pitch);
    mag_ref_norm_uT_ = mag.norm();
    mag_ref_dip_rad_ = magnetic_dip(mag, e.roll, e.pitch);
    mag_ref_dip_cos_ = std::cos(mag_ref_dip_rad_);
    mag_ref_dip_sin_ = std::sin(mag_ref_dip_rad_);
    mag_ref_valid_ = mag_ref_norm_uT_ > 0;
  } else if (mag_ok) {
    e.yaw = compass_heading(settings_.mag_calibration.apply(s.mag_b), e.roll, e.pitch);
  }
  ahrs_.reset(Quat::from_euler(e));  // Eq. (6)
  ahrs_.set_gyro_bias(gyro_bias);
  heading_.reset(e.yaw);
  stance_->restart();
  diag_.common.initialised = true;
  diag_.gyro_heading_rad = diag_.fused_heading_rad = e.yaw;
  return true;
}

bool PaperTracker::compass_disturbed(const Vec3& mag_cal, const Quat& q_b_to_w) {
  if (!mag_ref_valid_) return false;
  bool disturbed = false;
  const real norm = mag_cal.norm();
  if (settings_.mag_norm_tolerance > 0)
    disturbed |= std::fabs(norm - mag_ref_norm_uT_) > settings_.mag_norm_tolerance * mag_ref_norm_uT_;
  if (settings_.mag_dip_tolerance_rad > 0 && !disturbed) {
    // |dip - dip_ref| > tolerance as cos(dip - dip_ref) < cos(tolerance), with the dip's cosine
    // and sine read off the world-frame field (cos = horizontal / norm, sin = -z / norm): the
    // dip of magnetic_dip() without its trigonometry.
    const Vec3 m_w = q_b_to_w.rotate(mag_cal);
    const real horizontal = std::sqrt(m_w.x * m_w.x + m_w.y * m_w.y);
    const real cos_diff = horizontal * mag_ref_dip_cos_ - m_w.z * mag_ref_dip_sin_;
    disturbed |= !(norm > 0) || cos_diff < mag_dip_tolerance_cos_ * norm;
  }
  if (disturbed) ++diag_.compass_disturbed;
  return disturbed;
}

void PaperTracker::finish_step(double t_s, uint64_t index, const SwingVerdict& verdict, TrackerOutput* out) {
  const Vec3 e_v = zupt_.velocity_w();
  const auto& hs = height_.settings();
  int s = 0;
  real b_z = settings_.zupt.b;
  if (hs.enabled) {
    s = height_.classify(e_v.z, zupt_.vz_max_mps(), zupt_.vz_min_mps());  // Eq. (13)
    b_z = height_.vertical_gain(s, settings_.zupt.b);
  }
  StepCorrection c = zupt_.correction(settings_.zupt.b, b_z);  // Eq. (12)
  if (hs.enabled && s == 0) c.detrend_m.z = zupt_.corrected_displacement(c).z;  // level: dz = 0
  // A swing in place (the detector saw no stepping rotation): the foot is where it began.
  const bool in_place = verdict.in_place;
  if (in_place) c.detrend_m += zupt_.corrected_displacement(c);
  const Vec3 moved = zupt_.corrected_displacement(c);
  const Vec3 p_end = step_start_w_ + moved;
  // A swing too brief or too short to be a step (a shuffle, a fidget) still moves the foot.
  const bool too_short = std::sqrt(moved.x * moved.x + moved.y * moved.y) < stance_->min_step_length_m();
  const bool counted = !verdict.too_brief && !too_short && !in_place;
  if (in_place) {
    ++diag_.common.in_place_swings;
  } else if (!counted) {
    ++diag_.common.short_swings;
  }

  out->swing_ended = true;
  out->swing.first_sample = step_first_sample_;
  out->swing.samples = zupt_.samples() - zupt_.lead_samples();  // the provisional poses
  out->swing.p_start_w = step_start_w_;
  out->swing.correction = c;
  p_w_ = p_end;
  if (!counted) return;
  StepEvent& ev = out->step;
  out->step_ended = true;
  ev.index = ++steps_;
  ev.t_start_s = step_start_t_s_;
  ev.t_end_s = t_s;
  ev.first_sample = step_first_sample_;
  ev.samples = out->swing.samples;
  ev.p_start_w = step_start_w_;
  ev.p_end_w = p_end;  // the stance holds the foot there
  ev.p_end_sample = index;
  ev.velocity_error_w = e_v;
  ev.vz_max_mps = zupt_.vz_max_mps();
  ev.vz_min_mps = zupt_.vz_min_mps();
  ev.height_class = s;
  ev.heading_rad = diag_.fused_heading_rad;
}

TrackerOutput PaperTracker::finish() const {
  TrackerOutput out;
  out.pose = last_pose_;
  out.pose_final = !in_swing_;
  return out;
}

void PaperTracker::initialise(const GatedSample& g, TrackerOutput* out) {
  Pose& pose = out->pose;
  if (!g.usable) {
    pose = last_pose_;
  } else if (initialise_from_stillness(g.sample, g.dt_s)) {
    pose.q_b_to_w = navigation_attitude();
  } else {
    pose.q_b_to_w = Quat::from_euler(tilt_from_gravity(g.sample.accel_b));
  }
  pose.t_s = g.sample.t_s;
  last_pose_ = pose;
}

void PaperTracker::recover_attitude(const GatedSample& g) {
  // At rest by the acceleration norm yet "moving" by the world-frame test means the attitude
  // is wrong (gravity not where it points), and the accelerometer is fused only in stance, so
  // it would stay wrong. Re-level from gravity, keep the heading, end the swing. An
  // attitude-free detector has no such tell (recovering would only cut a slow foot's swing).
  if (!(g.dt_s > 0) || !stance_->needs_attitude()) return;
  const ImuSample& s = g.sample;
  const bool at_rest = stance_->still_without_attitude(s.accel_b, s.gyro_b, g.dt_s);
  norm_still_s_ = at_rest ? norm_still_s_ + g.dt_s : 0;
  if (norm_still_s_ < settings_.relevel_after_s || stance_->stance()) return;
  const Euler tilt = tilt_from_gravity(s.accel_b);
  const Euler now = ahrs_.attitude().to_euler();
  ahrs_.set_attitude(Quat::from_euler(Euler{tilt.roll, tilt.pitch, now.yaw}));
  stance_->restart();
  norm_still_s_ = 0;
  ++faults_.attitude_resets;
}

Quat PaperTracker::fuse_attitude_and_heading(const GatedSample& g) {
  const ImuSample& s = g.sample;
  const real dt = g.dt_s;
  // Attitude: time-shared fusion, the accelerometer only while the foot was still.
  ahrs_.update(s.gyro_b, s.accel_b, dt, stance_->stance() && dt > 0);
  const Quat& q_ahrs = ahrs_.attitude();
  const real yaw = q_ahrs.yaw();  // y of Eq. (7)
  diag_.gyro_heading_rad = yaw;
  if (!settings_.use_magnetometer) {
    diag_.fused_heading_rad = yaw;
    return navigation_attitude();
  }
  const Vec3 m = settings_.mag_calibration.apply(s.mag_b);  // Eq. (1, 2)
  if (s.has_mag) diag_.compass_heading_rad = compass_heading(m, q_ahrs, yaw);  // Eq. (3, 4)
  if (s.has_mag && !compass_disturbed(m, q_ahrs)) {
    diag_.fused_heading_rad = heading_.update(yaw, diag_.compass_heading_rad, dt);  // Eq. (7, 8)
  } else {
    diag_.fused_heading_rad = heading_.update_gyro_only(yaw);
  }
  diag_.heading = heading_.diagnostics();
  if (heading_.timed_fusion_due()) {
    // Timed fusion: q <- p, the quaternion of the fused Euler angles (Eq. 6).
    const Euler e = q_ahrs.to_euler();
    ahrs_.set_attitude(Quat::from_euler(Euler{e.roll, e.pitch, diag_.fused_heading_rad}));
    heading_.timed_fusion_done();
    diag_.gyro_heading_rad = diag_.fused_heading_rad;
    ++diag_.timed_fusions;
  }
  return navigation_attitude();
}

bool PaperTracker::detect_stance(const GatedSample& g, const Vec3& accel_w) {
  // Eq. (9) to (11), or the adaptive detector: the component the settings chose.
  const bool stance = stance_->update(g.sample.accel_b, accel_w, g.sample.gyro_b - ahrs_.gyro_bias(), g.dt_s);
  diag_.gait = gait_stance_.detector().diagnostics();
  return stance;
}

void PaperTracker::advance_step(const GatedSample& g, uint64_t index, bool stance, const Vec3& accel_motion_w,
                                TrackerOutput* out) {
  Pose& pose = out->pose;
  if (!stance) {
    if (!in_swing_) {
      in_swing_ = true;
      zupt_.begin();
      stance_->begin_swing(&zupt_);
      step_start_w_ = p_w_;
      step_start_t_s_ = g.sample.t_s;
      step_first_sample_ = index;
    }
    zupt_.add(accel_motion_w, g.dt_s);  // velocity and position integration of the swing
    pose.p_w = step_start_w_ + zupt_.displacement_w();
    pose.v_w = zupt_.velocity_w();
    pose.stance = false;
    out->pose_final = false;
  } else {
    if (in_swing_) {
      in_swing_ = false;
      finish_step(g.sample.t_s, index, stance_->swing_verdict(), out);  // Eq. (12, 13)
    }
    pose.p_w = p_w_;
    pose.v_w = Vec3{};
    pose.stance = true;
    stance_->stance_sample(accel_motion_w, g.dt_s);
  }
  pose.step = steps_;
}

TrackerOutput PaperTracker::push(const ImuSample& in) {
  TrackerOutput out;
  const GatedSample g = gate_.check(in, &faults_);  // time and readings checked
  const uint64_t index = samples_++;
  out.dt_s = g.dt_s;
  if (!diag_.common.initialised) {
    initialise(g, &out);
    return out;
  }
  recover_attitude(g);
  const Quat q_nav = fuse_attitude_and_heading(g);
  const Vec3 accel_w = q_nav.rotate(g.sample.accel_b);
  const bool stance = detect_stance(g, accel_w);

  out.advanced = g.dt_s > 0;
  out.pose.t_s = g.sample.t_s;
  out.pose.q_b_to_w = q_nav;
  advance_step(g, index, stance, accel_w + kGravity_w, &out);
  last_pose_ = out.pose;
  return out;
}

}  // namespace footnav::core
