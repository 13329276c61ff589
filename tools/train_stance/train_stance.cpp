// Trains the learned stance statistic (core/detectors/stance_model.hpp) on the motion-capture
// stance labels of pyshoe's Vicon trials, reports leave-one-trial-out figures, and writes the
// model as a generated header. docs/stance_model.md describes the method and the figures.
//
//   train_stance [--data DIR] [--write include/footnav/core/detectors/stance_model_params.hpp]
//
// Deterministic: the same recordings give the same header, bit for bit (`make stance-model`).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "footnav/core/detectors/zero_velocity_detector.hpp"
#include "footnav/eval/evaluate.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/truth_files.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track.hpp"

namespace {

using footnav::core::kStanceFeatures;
using footnav::core::StanceModel;
using footnav::core::real;

struct Trial {
  footnav::eval::RecordingEntry entry;
  std::vector<footnav::core::ImuSample> samples;
  Eigen::MatrixXd x;  ///< samples x kStanceFeatures
  Eigen::VectorXd y;  ///< 1 = stance
  double pyshoe_best_m = 0;
};

/// The detector's features at every sample, with the tracker's intervals (reference_dt first).
Eigen::MatrixXd features_of(const std::vector<footnav::core::ImuSample>& samples) {
  footnav::core::ZeroVelocityDetectorSettings s;
  s.statistic = footnav::core::ZeroVelocityStatistic::kLearned;
  footnav::core::ZeroVelocityDetector detector(s);
  const real reference_dt_s = footnav::core::EskfTrackerSettings{}.reference_dt_s;
  Eigen::MatrixXd x(samples.size(), kStanceFeatures);
  for (size_t i = 0; i < samples.size(); ++i) {
    const real dt = i == 0 ? reference_dt_s : real(samples[i].t_s - samples[i - 1].t_s);
    detector.update(samples[i].accel_b, samples[i].gyro_b, dt);
    for (int j = 0; j < kStanceFeatures; ++j) x(Eigen::Index(i), j) = detector.features()[j];
  }
  return x;
}

/// L2-regularised logistic regression by Newton's method (IRLS) on standardised features, each
/// trial weighing the same; returned in the raw features' units.
StanceModel train(const std::vector<const Trial*>& trials, double lambda) {
  Eigen::Index n = 0;
  for (const Trial* t : trials) n += t->x.rows();
  Eigen::MatrixXd x(n, kStanceFeatures + 1);
  Eigen::VectorXd y(n), w(n);
  Eigen::Index row = 0;
  for (const Trial* t : trials) {
    const Eigen::Index m = t->x.rows();
    x.block(row, 0, m, kStanceFeatures) = t->x;
    y.segment(row, m) = t->y;
    w.segment(row, m).setConstant(1.0 / double(m * Eigen::Index(trials.size())));
    row += m;
  }
  const Eigen::RowVectorXd mean = x.leftCols(kStanceFeatures).colwise().mean();
  Eigen::RowVectorXd scale =
      ((x.leftCols(kStanceFeatures).rowwise() - mean).array().square().colwise().mean()).sqrt();
  for (Eigen::Index j = 0; j < scale.size(); ++j) scale(j) = scale(j) > 1e-9 ? scale(j) : 1.0;
  x.leftCols(kStanceFeatures) = (x.leftCols(kStanceFeatures).rowwise() - mean).array().rowwise() / scale.array();
  x.col(kStanceFeatures).setOnes();

  Eigen::VectorXd beta = Eigen::VectorXd::Zero(kStanceFeatures + 1);
  Eigen::MatrixXd reg = lambda * Eigen::MatrixXd::Identity(kStanceFeatures + 1, kStanceFeatures + 1);
  reg(kStanceFeatures, kStanceFeatures) = 0;  // the bias is not shrunk
  for (int iter = 0; iter < 50; ++iter) {
    const Eigen::ArrayXd z = (x * beta).array();
    const Eigen::ArrayXd prob = 1.0 / (1.0 + (-z).exp());
    const Eigen::VectorXd grad = x.transpose() * (w.array() * (y.array() - prob)).matrix() - reg * beta;
    const Eigen::VectorXd curv = w.array() * prob * (1.0 - prob);
    const Eigen::MatrixXd hess = x.transpose() * curv.asDiagonal() * x + reg;
    const Eigen::VectorXd step = hess.ldlt().solve(grad);
    beta += step;
    if (step.norm() < 1e-10) break;
  }
  StanceModel model;
  double bias = beta(kStanceFeatures);
  for (int j = 0; j < kStanceFeatures; ++j) {
    model.weights[j] = real(beta(j) / scale(j));
    bias -= beta(j) * mean(j) / scale(j);
  }
  model.bias = real(bias);
  return model;
}

/// The ESKF's detector with the learned statistic: T = exp(-z) against 1, no adaptation (the
/// features carry the gait's own range).
footnav::core::ZeroVelocityDetectorSettings learned_detector(const StanceModel& model) {
  footnav::core::ZeroVelocityDetectorSettings d;
  d.statistic = footnav::core::ZeroVelocityStatistic::kLearned;
  d.adaptive = false;
  d.threshold = 1;
  d.model = model;
  return d;
}

double label_accuracy(const StanceModel& model, const Trial& t) {
  size_t right = 0;
  for (Eigen::Index i = 0; i < t.x.rows(); ++i) {
    real f[kStanceFeatures];
    for (int j = 0; j < kStanceFeatures; ++j) f[j] = real(t.x(i, j));
    right += (footnav::core::stance_logit(model, f) > 0) == (t.y(i) > 0.5);
  }
  return double(right) / double(t.x.rows());
}

double metric(const footnav::eval::MetricList& m, const char* name) {
  const double* v = footnav::eval::find_metric(m, name);
  return v ? *v : NAN;
}

std::string header_text(const StanceModel& m) {
  std::string w;
  char buf[64];
  for (int j = 0; j < kStanceFeatures; ++j) {
    std::snprintf(buf, sizeof buf, "%sreal(%.9g)", j ? ", " : "", double(m.weights[j]));
    w += buf;
  }
  std::snprintf(buf, sizeof buf, "real(%.9g)", double(m.bias));
  return "// Generated by tools/train_stance (`make stance-model`): do not edit.\n"
         "#pragma once\n\n"
         "#include \"footnav/core/detectors/stance_model.hpp\"\n\n"
         "namespace footnav::core {\n\n"
         "inline constexpr StanceModel kStanceModelParams = {\n"
         "    {" + w + "},\n"
         "    " + buf + ",\n"
         "};\n\n"
         "}  // namespace footnav::core\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::getenv("FOOTNAV_DATA") ? std::getenv("FOOTNAV_DATA") : "../shared/datasets";
  std::string out_path;
  double lambda = 1e-4;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--write" && i + 1 < argc) out_path = argv[++i];
    else if (a == "--lambda" && i + 1 < argc) lambda = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: train_stance [--data DIR] [--write HEADER] [--lambda L]\n");
      return 2;
    }
  }
  auto manifest = footnav::eval::read_manifest(data + "/manifest.json");
  if (!manifest) {
    std::fprintf(stderr, "train_stance: %s\n", manifest.error.c_str());
    return 1;
  }
  std::vector<Trial> trials;
  for (const auto& e : manifest.value.recordings) {
    if (e.format != "pyshoe-mat") continue;
    footnav::io::ReadOptions ro;
    ro.format = e.format;
    auto rec = footnav::io::read_recording(e.path.string(), ro);
    if (!rec) {
      std::fprintf(stderr, "train_stance: %s\n", rec.error().to_string().c_str());
      return 1;
    }
    auto labels = footnav::eval::read_pyshoe_stance_labels(e.path);
    auto best = footnav::eval::read_pyshoe_best_tuned_armse(e.path);
    if (!labels || !best) {
      std::fprintf(stderr, "train_stance: %s\n", (labels ? best.error : labels.error).c_str());
      return 1;
    }
    if (labels.value.size() != rec.value().samples.size()) {
      std::fprintf(stderr, "train_stance: %s: %zu labels for %zu samples\n", e.path.c_str(),
                   labels.value.size(), rec.value().samples.size());
      return 1;
    }
    Trial t;
    t.entry = e;
    t.samples = std::move(rec.value().samples);
    t.x = features_of(t.samples);
    t.y.resize(Eigen::Index(labels.value.size()));
    for (size_t i = 0; i < labels.value.size(); ++i) t.y(Eigen::Index(i)) = labels.value[i];
    t.pyshoe_best_m = best.value;
    trials.push_back(std::move(t));
  }
  if (trials.size() < 2) {
    std::fprintf(stderr, "train_stance: %zu Vicon trials in %s, expected at least 2\n", trials.size(), data.c_str());
    return 1;
  }

  // labels: the share of samples where the model (trained without the trial) agrees with them;
  // armse_m: the ESKF with that model's stance; pyshoe_m: pyshoe's best per-trial tuned figure.
  std::printf("%-28s %7s %7s %9s %9s %7s %7s\n", "left-out trial", "stance", "labels", "armse_m", "pyshoe_m",
              "ratio", "stride");
  std::vector<double> armse;
  for (size_t k = 0; k < trials.size(); ++k) {
    std::vector<const Trial*> rest;
    for (size_t j = 0; j < trials.size(); ++j)
      if (j != k) rest.push_back(&trials[j]);
    const StanceModel model = train(rest, lambda);
    footnav::pipeline::TrackOptions o;
    o.method = "eskf";
    o.eskf.detector = learned_detector(model);
    const auto tracked = footnav::pipeline::track(trials[k].samples, o);
    auto m = footnav::eval::evaluate_truths(trials[k].entry, tracked.poses, tracked.steps);
    const double a = m ? metric(m.value, "armse_2d_m") : NAN;
    armse.push_back(a);
    std::printf("%-28s %7.3f %7.3f %9.4f %9.4f %7.2f %7.4f\n", trials[k].entry.id.c_str(),
                trials[k].y.mean(), label_accuracy(model, trials[k]), a, trials[k].pyshoe_best_m, a / trials[k].pyshoe_best_m,
                m ? metric(m.value, "stride_length_ratio") : NAN);
  }
  std::vector<double> sorted = armse;
  std::sort(sorted.begin(), sorted.end());
  std::printf("leave-one-trial-out median armse_m %.4f\n", sorted[sorted.size() / 2]);

  std::vector<const Trial*> all;
  for (const Trial& t : trials) all.push_back(&t);
  const StanceModel model = train(all, lambda);
  std::printf("model:");
  for (int j = 0; j < kStanceFeatures; ++j) std::printf(" %.4g", double(model.weights[j]));
  std::printf(" bias %.4g\n", double(model.bias));
  if (!out_path.empty()) {
    auto file = footnav::io::AtomicFileWriter::open(out_path);
    if (!file) {
      std::fprintf(stderr, "train_stance: %s\n", file.error().to_string().c_str());
      return 1;
    }
    file.value().write(header_text(model));
    if (auto done = file.value().commit(); !done) {
      std::fprintf(stderr, "train_stance: %s\n", done.error().to_string().c_str());
      return 1;
    }
    std::printf("wrote %s\n", out_path.c_str());
  }
  return 0;
}
