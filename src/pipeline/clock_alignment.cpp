// Clock alignment of two feet's recordings from the walk they share (see the header).
#include "footnav/pipeline/clock_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace footnav::pipeline {
namespace {

/// One foot's samples averaged in the bins of the grid t = (first + i) / grid_hz (a box
/// filter before the grid: no aliasing of a faster sampling); short gaps interpolated.
struct Binned {
  int64_t first = 0;
  std::vector<double> norm, g[3], a[3];
  std::vector<char> valid;
};

Binned bin_samples(const std::vector<core::ImuSample>& s, const ClockAlignmentSettings& cfg) {
  Binned b;
  if (s.empty()) return b;
  const double hz = cfg.grid_hz;
  b.first = std::llround(s.front().t_s * hz);
  const int64_t last = std::llround(s.back().t_s * hz);
  const size_t m = static_cast<size_t>(std::max<int64_t>(0, last - b.first + 1));
  std::vector<std::vector<double>*> all = {&b.norm, &b.g[0], &b.g[1], &b.g[2], &b.a[0], &b.a[1], &b.a[2]};
  for (std::vector<double>* v : all) v->assign(m, 0);
  std::vector<double> n(m, 0);
  for (const core::ImuSample& x : s) {
    if (!std::isfinite(x.t_s)) continue;
    const int64_t k = std::llround(x.t_s * hz) - b.first;
    if (k < 0 || k >= static_cast<int64_t>(m)) continue;
    const double w[3] = {x.gyro_b.x, x.gyro_b.y, x.gyro_b.z}, f[3] = {x.accel_b.x, x.accel_b.y, x.accel_b.z};
    if (!std::isfinite(w[0] + w[1] + w[2] + f[0] + f[1] + f[2])) continue;
    const size_t i = static_cast<size_t>(k);
    b.norm[i] += std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (int c = 0; c < 3; ++c) b.g[c][i] += w[c], b.a[c][i] += f[c];
    n[i] += 1;
  }
  b.valid.assign(m, 0);
  for (size_t i = 0; i < m; ++i)
    if (n[i] > 0) {
      for (std::vector<double>* v : all) (*v)[i] /= n[i];
      b.valid[i] = 1;
    }
  const int64_t max_gap = static_cast<int64_t>(std::floor(cfg.max_gap_s * hz));
  for (size_t i = 0; i < m;) {
    if (b.valid[i]) { ++i; continue; }
    size_t j = i;
    while (j < m && !b.valid[j]) ++j;
    if (i > 0 && j < m && static_cast<int64_t>(j - (i - 1)) <= max_gap) {
      for (size_t k = i; k < j; ++k) {
        const double u = static_cast<double>(k - (i - 1)) / static_cast<double>(j - (i - 1));
        for (std::vector<double>* v : all) (*v)[k] = (1 - u) * (*v)[i - 1] + u * (*v)[j];
        b.valid[k] = 1;
      }
    }
    i = j;
  }
  return b;
}

/// Centred moving average over n bins (odd) of the valid entries; valid where at least half
/// of the box is.
std::vector<double> moving_average(const std::vector<double>& x, const std::vector<char>& valid, int n,
                                   std::vector<char>* valid_out) {
  const size_t m = x.size();
  std::vector<double> sum(m + 1, 0), cnt(m + 1, 0);
  for (size_t i = 0; i < m; ++i) {
    sum[i + 1] = sum[i] + (valid[i] ? x[i] : 0);
    cnt[i + 1] = cnt[i] + (valid[i] ? 1 : 0);
  }
  const size_t h = static_cast<size_t>(n / 2);
  std::vector<double> y(m, 0);
  if (valid_out) valid_out->assign(m, 0);
  for (size_t i = 0; i < m; ++i) {
    const size_t a = i >= h ? i - h : 0, b = std::min(m, i + h + 1);
    const double c = cnt[b] - cnt[a];
    if (c > 0) y[i] = (sum[b] - sum[a]) / c;
    if (valid_out) (*valid_out)[i] = valid[i] && c >= 0.5 * n;
  }
  return y;
}

int odd_bins(double seconds, double hz) {
  return std::max(0, static_cast<int>(std::lround(seconds * hz / 2))) * 2 + 1;
}

/// One foot's signals on the grid.
struct GridSignals {
  int64_t first = 0;             ///< grid index of element 0
  std::vector<double> gait;      ///< rad/s, gyro norm lightly smoothed: the swings
  std::vector<double> activity;  ///< rad/s, gyro norm over a stride: the walking envelope
  std::vector<double> turn;      ///< rad/s, rate about the vertical over a stride: the turns
  std::vector<char> gait_ok, envelope_ok;
  int64_t end() const { return first + static_cast<int64_t>(gait_ok.size()); }
};

GridSignals make_gait(const Binned& b, const ClockAlignmentSettings& cfg) {
  GridSignals g;
  g.first = b.first;
  g.gait = moving_average(b.norm, b.valid, odd_bins(cfg.gait_smooth_s, cfg.grid_hz), &g.gait_ok);
  return g;
}

void add_envelope(GridSignals& g, const Binned& b, const ClockAlignmentSettings& cfg, double stride_s) {
  const double hz = cfg.grid_hz;
  const size_t m = b.valid.size();
  std::vector<char> va, vu, vt;
  const double act_s = cfg.activity_smooth_s > 0 ? cfg.activity_smooth_s : stride_s;
  const double turn_s = cfg.turn_smooth_s > 0 ? cfg.turn_smooth_s : stride_s;
  g.activity = moving_average(b.norm, b.valid, odd_bins(act_s, hz), &va);
  const int nv = odd_bins(cfg.vertical_smooth_s, hz);
  std::vector<double> up[3];
  for (int c = 0; c < 3; ++c) up[c] = moving_average(b.a[c], b.valid, nv, c == 0 ? &vu : nullptr);
  std::vector<double> rate(m, 0);
  std::vector<char> vr(m, 0);
  for (size_t i = 0; i < m; ++i) {
    const double len = std::sqrt(up[0][i] * up[0][i] + up[1][i] * up[1][i] + up[2][i] * up[2][i]);
    if (!vu[i] || !(len > 1e-6)) continue;
    rate[i] = (b.g[0][i] * up[0][i] + b.g[1][i] * up[1][i] + b.g[2][i] * up[2][i]) / len;
    vr[i] = 1;
  }
  g.turn = moving_average(rate, vr, odd_bins(turn_s, hz), &vt);
  g.envelope_ok.assign(m, 0);
  for (size_t i = 0; i < m; ++i) g.envelope_ok[i] = va[i] && vt[i];
}

/// s, the stride period: the highest autocorrelation of the gait signal within 0.6 .. 2.5 s;
/// 0 when there is no periodic motion.
double stride_period(const GridSignals& g, double hz, double& peak) {
  const size_t m = g.gait.size();
  double mean = 0, n = 0;
  for (size_t i = 0; i < m; ++i)
    if (g.gait_ok[i]) mean += g.gait[i], n += 1;
  peak = 0;
  if (n < 2) return 0;
  mean /= n;
  const size_t k0 = static_cast<size_t>(0.6 * hz), k1 = static_cast<size_t>(2.5 * hz);
  double best = -2;
  size_t best_k = 0;
  std::vector<double> r(k1 + 2, -2);
  for (size_t k = k0 - 1; k <= k1 + 1 && k < m; ++k) {
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i + k < m; ++i) {
      if (!g.gait_ok[i] || !g.gait_ok[i + k]) continue;
      const double x = g.gait[i] - mean, y = g.gait[i + k] - mean;
      sxy += x * y, sxx += x * x, syy += y * y;
    }
    if (sxx > 0 && syy > 0) r[k] = sxy / std::sqrt(sxx * syy);
    if (k >= k0 && k <= k1 && r[k] > best) best = r[k], best_k = k;
  }
  if (best_k == 0) return 0;
  peak = best;
  return static_cast<double>(best_k) / hz;
}

/// Normalised cross-correlation, summed over channels, of the right's bins [ja, jb) against
/// the left's bins shifted by each lag k in [k_lo, k_hi]; -2 where the lag sees less than half
/// of the window. sd_left/sd_right: the signals' standard deviations at each lag.
struct Correlation {
  int64_t k_lo = 0;
  std::vector<double> rho, sd_left, sd_right;
  double bins = 0;  ///< valid right bins in the window
};

Correlation correlate(const std::vector<const std::vector<double>*>& lch, const std::vector<char>& lok, int64_t lfirst,
                      const std::vector<const std::vector<double>*>& rch, const std::vector<char>& rok, int64_t rfirst,
                      int64_t ja, int64_t jb, int64_t k_lo, int64_t k_hi) {
  Correlation out;
  out.k_lo = k_lo;
  const size_t nc = lch.size();
  const int64_t lend = lfirst + static_cast<int64_t>(lok.size()), rend = rfirst + static_cast<int64_t>(rok.size());
  ja = std::max(ja, rfirst), jb = std::min(jb, rend);
  for (int64_t j = ja; j < jb; ++j) out.bins += rok[static_cast<size_t>(j - rfirst)];
  const size_t nk = static_cast<size_t>(std::max<int64_t>(0, k_hi - k_lo + 1));
  out.rho.assign(nk, -2), out.sd_left.assign(nk, 0), out.sd_right.assign(nk, 0);
  for (size_t ik = 0; ik < nk; ++ik) {
    const int64_t k = k_lo + static_cast<int64_t>(ik);
    const int64_t a = std::max(ja, lfirst - k), b = std::min(jb, lend - k);
    double n = 0, cov = 0, vx = 0, vy = 0;
    for (size_t c = 0; c < nc; ++c) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, cn = 0;
      const std::vector<double>& L = *lch[c];
      const std::vector<double>& R = *rch[c];
      for (int64_t j = a; j < b; ++j) {
        const size_t r = static_cast<size_t>(j - rfirst), l = static_cast<size_t>(j + k - lfirst);
        if (!rok[r] || !lok[l]) continue;
        const double x = L[l], y = R[r];
        sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, cn += 1;
      }
      if (cn < 1) continue;
      n = cn;
      cov += sxy / cn - (sx / cn) * (sy / cn);
      vx += sxx / cn - (sx / cn) * (sx / cn);
      vy += syy / cn - (sy / cn) * (sy / cn);
    }
    if (n < 0.5 * out.bins || n < 2) continue;
    out.sd_left[ik] = std::sqrt(std::max(0.0, vx));
    out.sd_right[ik] = std::sqrt(std::max(0.0, vy));
    if (vx > 0 && vy > 0) out.rho[ik] = cov / std::sqrt(vx * vy);
  }
  return out;
}

/// The extremum (sign +1: maximum, -1: minimum) of rho, refined by a parabola through it and
/// its neighbours. False when it lies at the edge of the range or the peak is flat.
bool extremum(const Correlation& c, int sign, double& k_sub, size_t& at, double& curvature_per_bin2) {
  const size_t nk = c.rho.size();
  bool found = false;
  for (size_t i = 0; i < nk; ++i) {
    if (c.rho[i] < -1.5) continue;
    if (!found || sign * c.rho[i] > sign * c.rho[at]) at = i, found = true;
  }
  if (!found || at == 0 || at + 1 >= nk || c.rho[at - 1] < -1.5 || c.rho[at + 1] < -1.5) return false;
  const double a = sign * c.rho[at - 1], b = sign * c.rho[at], d = sign * c.rho[at + 1];
  const double d2 = a - 2 * b + d;
  if (!(d2 < 0)) return false;
  k_sub = static_cast<double>(c.k_lo) + static_cast<double>(at) + std::clamp(0.5 * (a - d) / d2, -0.5, 0.5);
  curvature_per_bin2 = -d2;
  return true;
}

/// Time-delay variance of a correlation extremum: (1 - rho^2) / (rho^2 beta^2 N_eff), with
/// beta^2 = |rho''| / |rho| the mean-square bandwidth and N_eff independent stretches.
double delay_std(double rho, double curvature_per_s2, double n_eff) {
  const double r = std::clamp(std::abs(rho), 1e-6, 1 - 1e-9);
  return std::sqrt((1 - r * r) / (r * curvature_per_s2 * std::max(1.0, n_eff)));
}

struct WindowEstimate {
  double t_center_s = 0;  ///< right clock
  double offset_s = 0;
  double std_s = 0;
};

bool has_motion(const GridSignals& g, double min_std) {
  double s = 0, ss = 0, n = 0;
  for (size_t i = 0; i < g.gait.size(); ++i)
    if (g.gait_ok[i]) s += g.gait[i], ss += g.gait[i] * g.gait[i], n += 1;
  if (n < 2) return false;
  return std::sqrt(std::max(0.0, ss / n - (s / n) * (s / n))) >= min_std;
}


/// offset(t) = a + b (t - t_ref) by weighted least squares (weights 1 / sigma^2); while four
/// or more windows remain, the worst is dropped if it lies beyond 5 sigma of the fit.
ClockAlignment fit_windows(std::vector<WindowEstimate> est, double overlap) {
  ClockAlignment r;
  for (;;) {
    double sw = 0, st = 0;
    for (const WindowEstimate& e : est) sw += 1 / (e.std_s * e.std_s), st += e.t_center_s / (e.std_s * e.std_s);
    const double t_ref = st / sw;
    double so = 0, stt = 0, sto = 0;
    for (const WindowEstimate& e : est) {
      const double wgt = 1 / (e.std_s * e.std_s), dt = e.t_center_s - t_ref;
      so += wgt * e.offset_s, stt += wgt * dt * dt, sto += wgt * dt * e.offset_s;
    }
    const bool slope = est.size() >= 2 && stt > 0;
    const double a = so / sw, b = slope ? sto / stt : 0;
    double chi2 = 0, worst_z = 0;
    size_t worst = 0;
    for (size_t i = 0; i < est.size(); ++i) {
      const double z = std::abs(est[i].offset_s - (a + b * (est[i].t_center_s - t_ref))) / est[i].std_s;
      chi2 += z * z;
      if (z > worst_z) worst_z = z, worst = i;
    }
    if (est.size() >= 4 && worst_z > 5) {
      est.erase(est.begin() + static_cast<std::ptrdiff_t>(worst));
      continue;
    }
    const int dof = static_cast<int>(est.size()) - (slope ? 2 : 1);
    // The windows' own figures, scaled up when they scatter more than those say, and for
    // windows that share their samples.
    const double scale = (est.size() > 1 ? overlap : 1.0) * (dof > 0 ? std::max(1.0, chi2 / dof) : 1.0);
    r.offset_s = a;
    r.drift = b;
    r.reference_t_s = t_ref;
    r.offset_std_s = std::sqrt(scale / sw);
    r.drift_std = slope ? std::sqrt(scale / stt) : 0;
    r.windows = static_cast<int>(est.size());
    return r;
  }
}

}  // namespace

ClockAlignment estimate_clock_alignment(const std::vector<core::ImuSample>& left,
                                        const std::vector<core::ImuSample>& right,
                                        const ClockAlignmentSettings& cfg) {
  ClockAlignment r;
  if (!(cfg.grid_hz > 0) || !(cfg.search_s > 0) || !(cfg.window_s > 0) || !(cfg.window_step_s > 0)) {
    r.error = "invalid settings: grid_hz, search_s, window_s and window_step_s must be > 0";
    return r;
  }
  if (left.size() < 2 || right.size() < 2) {
    r.error = left.size() < 2 ? "the left recording has fewer than 2 samples"
                              : "the right recording has fewer than 2 samples";
    return r;
  }
  const double hz = cfg.grid_hz, h = 1 / hz;
  const Binned bl = bin_samples(left, cfg), br = bin_samples(right, cfg);
  GridSignals gl = make_gait(bl, cfg), gr = make_gait(br, cfg);
  if (!has_motion(gl, cfg.min_gait_std)) { r.error = "no motion in the left recording"; return r; }
  if (!has_motion(gr, cfg.min_gait_std)) { r.error = "no motion in the right recording"; return r; }
  double peak_l = 0, peak_r = 0;
  const double stride_l = stride_period(gl, hz, peak_l), stride_r = stride_period(gr, hz, peak_r);
  if (peak_l < cfg.min_stride_correlation && peak_r < cfg.min_stride_correlation) {
    r.error = "no periodic gait in either recording";
    return r;
  }
  const double stride_s = peak_l >= cfg.min_stride_correlation && peak_r >= cfg.min_stride_correlation
                              ? 0.5 * (stride_l + stride_r)
                              : (peak_l >= peak_r ? stride_l : stride_r);
  add_envelope(gl, bl, cfg, stride_s);
  add_envelope(gr, br, cfg, stride_s);

  // Coarse: the walking envelope and the turns over the whole of the right recording.
  const int64_t kmax = static_cast<int64_t>(std::floor(cfg.search_s * hz));
  const Correlation coarse = correlate({&gl.activity, &gl.turn}, gl.envelope_ok, gl.first, {&gr.activity, &gr.turn},
                                       gr.envelope_ok, gr.first, gr.first, gr.end(), -kmax, kmax);
  double k_coarse = 0, curv = 0;
  size_t at = 0;
  if (!extremum(coarse, +1, k_coarse, at, curv)) {
    char text[128];
    std::snprintf(text, sizeof text, "no common activity: the envelopes' correlation has no peak within +-%g s",
                  cfg.search_s);
    r.error = text;
    return r;
  }
  if (coarse.sd_left[at] < cfg.min_signal_std || coarse.sd_right[at] < cfg.min_signal_std) {
    r.error = "no common activity (starts, stops or turns) in the two recordings";
    return r;
  }
  if (coarse.rho[at] < cfg.min_correlation) {
    char text[128];
    std::snprintf(text, sizeof text, "the feet's walking envelopes do not match (correlation %.2f < %.2f)",
                  coarse.rho[at], cfg.min_correlation);
    r.error = text;
    return r;
  }

  // Fine: in each window, the lag within half a stride of the coarse one (or of the fit of a
  // first pass) at which the swings of one foot fall between those of the other.
  const int64_t w = std::max<int64_t>(2, std::llround(cfg.window_s * hz));
  const int64_t step = std::max<int64_t>(1, std::llround(cfg.window_step_s * hz));
  std::vector<std::pair<int64_t, int64_t>> spans;
  if (gr.end() - gr.first <= w + w / 2) {
    spans.emplace_back(gr.first, gr.end());
  } else {
    for (int64_t a = gr.first;; a += step) {
      if (a + w >= gr.end()) {
        spans.emplace_back(gr.end() - w, gr.end());
        break;
      }
      spans.emplace_back(a, a + w);
    }
  }
  const int64_t full = std::max<int64_t>(4, std::llround(stride_s * hz));
  const double overlap = std::max(1.0, cfg.window_s / cfg.window_step_s);
  auto fine_pass = [&](const ClockAlignment* prior) {
    std::vector<WindowEstimate> est;
    for (const auto& [ja, jb] : spans) {
      const double t_mid = 0.5 * static_cast<double>(ja + jb) * h;
      const double centre_s = prior ? prior->to_left(t_mid) - t_mid : k_coarse * h;
      const int64_t kc = std::llround(centre_s * hz);
      const Correlation c = correlate({&gl.gait}, gl.gait_ok, gl.first, {&gr.gait}, gr.gait_ok, gr.first, ja, jb,
                                      kc - full - 1, kc + full + 1);
      // The swings of the left aligned on the right's previous ones (k1) and next ones (k2).
      const auto half_range = [&](bool after) {
        Correlation part;
        const size_t mid = static_cast<size_t>(full + 1);
        part.k_lo = after ? kc : c.k_lo;
        part.bins = c.bins;
        const size_t from = after ? mid : 0, to = after ? c.rho.size() : mid + 1;
        part.rho.assign(c.rho.begin() + from, c.rho.begin() + to);
        part.sd_left.assign(c.sd_left.begin() + from, c.sd_left.begin() + to);
        part.sd_right.assign(c.sd_right.begin() + from, c.sd_right.begin() + to);
        return part;
      };
      const Correlation before = half_range(false), after = half_range(true);
      double k1 = 0, k2 = 0, cv1 = 0, cv2 = 0;
      size_t i1 = 0, i2 = 0;
      const bool ok1 = extremum(before, +1, k1, i1, cv1), ok2 = extremum(after, +1, k2, i2, cv2);
      if (!ok1 || !ok2) continue;
      if (std::min(before.sd_left[i1], after.sd_left[i2]) < cfg.min_gait_std ||
          std::min(before.sd_right[i1], after.sd_right[i2]) < cfg.min_gait_std)
        continue;
      if (std::min(before.rho[i1], after.rho[i2]) < cfg.min_swing_correlation) continue;
      // One stride apart, or the window is not a periodic walk.
      if (std::abs((k2 - k1) * h - stride_s) > 0.25 * stride_s) continue;
      WindowEstimate e;
      e.offset_s = 0.5 * (k1 + k2) * h;
      const double n_eff = c.bins * h / stride_s;
      const double s1 = delay_std(before.rho[i1], cv1 * hz * hz, n_eff), s2 = delay_std(after.rho[i2], cv2 * hz * hz, n_eff);
      e.std_s = 0.5 * std::sqrt(s1 * s1 + s2 * s2);
      double tsum = 0, tn = 0;
      for (int64_t j = std::max(ja, gr.first); j < std::min(jb, gr.end()); ++j)
        if (gr.gait_ok[static_cast<size_t>(j - gr.first)]) tsum += static_cast<double>(j) * h, tn += 1;
      e.t_center_s = tsum / tn;
      est.push_back(e);
    }
    return est;
  };
  std::vector<WindowEstimate> est = fine_pass(nullptr);
  if (est.empty()) {
    r.error = "no window where both feet walk with alternating swings";
    return r;
  }
  r = fit_windows(est, overlap);
  if (est.size() >= 2) {
    const ClockAlignment first = r;
    est = fine_pass(&first);
    if (!est.empty()) r = fit_windows(est, overlap);
  }
  return r;
}

}  // namespace footnav::pipeline
