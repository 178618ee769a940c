#include "lagat/selector/seed_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "lagat/util/enum_names.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

bool improved(const SeedLabels& l, int64_t row) { return l.gain[row] > 0; }

// Which rows are held out: whole instances when there are several, else whole decisions.
std::vector<char> held_out(const SeedLabels& l, double share) {
  std::vector<char> test(l.rows(), 0);
  const int64_t instances = static_cast<int64_t>(l.instances.size());
  const bool by_instance = instances >= 2;
  const int64_t units = by_instance ? instances : l.decisions();
  const int64_t every = std::max<int64_t>(2, std::llround(1 / std::max(share, 1e-6)));
  for (int64_t r = 0; r < l.rows(); ++r) {
    const int64_t unit = by_instance ? l.instance[r] : l.decision[r];
    test[r] = units >= 2 && unit % every == every - 1;
  }
  return test;
}

double log_loss(double p, bool y) {
  p = std::clamp(p, 1e-9, 1 - 1e-9);
  return y ? -std::log(p) : -std::log(1 - p);
}

double auc(std::vector<std::pair<double, bool>> scored) {
  std::sort(scored.begin(), scored.end());
  double pos = 0, neg = 0, rank_sum = 0;
  for (size_t i = 0; i < scored.size();) {  // average ranks over ties
    size_t j = i;
    while (j < scored.size() && scored[j].first == scored[i].first) ++j;
    const double rank = (i + 1 + j) / 2.0;
    for (size_t k = i; k < j; ++k)
      if (scored[k].second) {
        rank_sum += rank;
        ++pos;
      } else {
        ++neg;
      }
    i = j;
  }
  if (pos == 0 || neg == 0) return 0.5;
  return (rank_sum - pos * (pos + 1) / 2) / (pos * neg);
}

// Newton's method for L2-regularised logistic regression (reg: the penalty's Hessian),
// starting from the base rate's log odds on the last column (the constant).
Eigen::VectorXd fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const Eigen::MatrixXd& reg, int iterations, int64_t positives) {
  const int64_t n = x.rows();
  const int64_t last = x.cols() - 1;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(x.cols());
  w(last) = std::log(static_cast<double>(positives) / (n - positives));
  for (int it = 0; it < iterations; ++it) {
    const Eigen::VectorXd p = ((-(x * w)).array().exp() + 1).inverse().matrix();
    const Eigen::VectorXd grad = x.transpose() * (p - y) + reg * w;
    const Eigen::VectorXd s = (p.array() * (1 - p.array())).max(1e-9).matrix();
    const Eigen::MatrixXd hess = x.transpose() * s.asDiagonal() * x + reg;
    const Eigen::VectorXd delta = hess.ldlt().solve(grad);
    w -= delta;
    if (delta.cwiseAbs().maxCoeff() < 1e-8) break;
  }
  return w;
}

constexpr EnumName<SeedFitTarget> kTargetNames[] = {{SeedFitTarget::kGain, "gain"},
                                                    {SeedFitTarget::kSuccess, "success"}};

}  // namespace

const char* to_string(SeedFitTarget t) { return enum_name(t, kTargetNames); }
SeedFitTarget parse_seed_fit_target(const std::string& name) {
  return parse_enum_name(name, kTargetNames, "seed prior target");
}

nlohmann::json SeedFitReport::to_json() const {
  return {{"features", features},
          {"train_rows", train_rows},
          {"test_rows", test_rows},
          {"test_decisions", test_decisions},
          {"base_rate", base_rate},
          {"test_log_loss", test_log_loss},
          {"test_log_loss_base_rate", test_log_loss_base},
          {"test_auc", test_auc},
          {"test_gain_per_decision",
           {{"prior_first", gain_prior_first},
            {"most_delayed", gain_most_delayed},
            {"random_candidate", gain_random},
            {"oracle", gain_oracle}}}};
}

bool labels_have_model_features(const SeedLabels& l) {
  if (l.rows() == 0) return false;
  for (const SeedFeatures& f : l.features)
    if (std::isnan(f[kModelNllFeature]) || std::isnan(f[kModelWantsMoveFeature])) return false;
  return true;
}

SeedPrior fit_seed_prior(const SeedLabels& l, const SeedFitOptions& o, SeedFitReport* report) {
  if (l.decisions() < 2) throw Error("seed prior: fewer than two decisions to learn from");
  const int kF =
      o.model_features && labels_have_model_features(l) ? kSeedFeatureCount : kSeedPlanFeatureCount;
  const std::vector<char> test = held_out(l, o.holdout);
  std::vector<int64_t> train_rows;
  for (int64_t r = 0; r < l.rows(); ++r)
    if (!test[r]) train_rows.push_back(r);
  const int64_t n = static_cast<int64_t>(train_rows.size());
  int64_t positives = 0;
  for (int64_t r : train_rows) positives += improved(l, r);
  if (positives == 0 || positives == n)
    throw Error("seed prior: the training rows all have the same outcome (" +
                std::to_string(positives) + " of " + std::to_string(n) + " improved)");

  SeedPrior prior;
  prior.map_fingerprint = l.map_fingerprint;
  prior.map_name = l.map_name;
  prior.strength = o.strength;
  prior.features = kF;
  for (int k = 0; k < kF; ++k) {
    double mean = 0, sq = 0;
    for (int64_t r : train_rows) mean += l.features[r][k];
    mean /= n;
    for (int64_t r : train_rows) sq += (l.features[r][k] - mean) * (l.features[r][k] - mean);
    const double sd = std::sqrt(sq / n);
    prior.mean[k] = static_cast<float>(mean);
    prior.scale[k] = static_cast<float>(sd > 1e-6 ? sd : 1.0);
  }
  // Design matrix: standardised features and a constant.
  Eigen::MatrixXd x(n, kF + 1);
  Eigen::VectorXd y(n);
  for (int64_t i = 0; i < n; ++i) {
    const int64_t r = train_rows[i];
    for (int k = 0; k < kF; ++k) x(i, k) = (l.features[r][k] - prior.mean[k]) / prior.scale[k];
    x(i, kF) = 1;
    y(i) = improved(l, r);
  }
  Eigen::MatrixXd reg = Eigen::MatrixXd::Identity(kF + 1, kF + 1) * (o.l2 * n);
  reg(kF, kF) = 0;  // the bias is not shrunk
  Eigen::VectorXd w;
  if (o.target == SeedFitTarget::kSuccess) {
    w = fit_logistic(x, y, reg, o.iterations, positives);
  } else {
    Eigen::VectorXd gain(n);
    for (int64_t i = 0; i < n; ++i) gain(i) = l.gain[train_rows[i]];
    const Eigen::VectorXd ranking = (x.transpose() * x + reg).ldlt().solve(x.transpose() * gain);
    Eigen::MatrixXd score(n, 2);
    score.col(0) = x * ranking;
    score.col(1).setOnes();
    const double sd = std::sqrt((score.col(0).array() - score.col(0).mean()).square().mean());
    if (sd > 0) score.col(0) /= sd;
    const Eigen::VectorXd platt =
        fit_logistic(score, y, Eigen::MatrixXd::Zero(2, 2), o.iterations, positives);
    w = ranking * (sd > 0 ? platt(0) / sd : 0.0);
    w(kF) += platt(1);
  }
  for (int k = 0; k < kF; ++k) {
    if (!std::isfinite(w(k))) throw Error("seed prior: the fit diverged");
    prior.weights[k] = static_cast<float>(w(k));
  }
  if (!std::isfinite(w(kF))) throw Error("seed prior: the fit diverged");
  prior.bias = w(kF);

  if (report != nullptr) {
    SeedFitReport& rep = *report;
    rep = SeedFitReport{};
    rep.features = kF;
    rep.train_rows = n;
    rep.base_rate = static_cast<double>(positives) / n;
    std::vector<std::pair<double, bool>> scored;
    double loss = 0, loss_base = 0;
    for (int64_t r = 0; r < l.rows(); ++r) {
      if (!test[r]) continue;
      const double p = prior.probability(l.features[r]);
      loss += log_loss(p, improved(l, r));
      loss_base += log_loss(rep.base_rate, improved(l, r));
      scored.push_back({p, improved(l, r)});
    }
    rep.test_rows = static_cast<int64_t>(scored.size());
    if (rep.test_rows > 0) {
      rep.test_log_loss = loss / rep.test_rows;
      rep.test_log_loss_base = loss_base / rep.test_rows;
      rep.test_auc = auc(scored);
    }
    // Per held-out decision: the gain of each rule's seed.
    for (int64_t r = 0; r < l.rows();) {
      int64_t e = r;
      while (e < l.rows() && l.decision[e] == l.decision[r]) ++e;
      if (test[r]) {
        int64_t first = r;
        double best_p = -1, sum = 0, best_gain = 0;
        for (int64_t k = r; k < e; ++k) {
          const double p = prior.probability(l.features[k]);
          if (p > best_p) {
            best_p = p;
            first = k;
          }
          sum += l.gain[k];
          best_gain = std::max<double>(best_gain, l.gain[k]);
        }
        rep.gain_prior_first += l.gain[first];
        rep.gain_most_delayed += l.gain[r];  // rows are in delay order
        rep.gain_random += sum / (e - r);
        rep.gain_oracle += best_gain;
        ++rep.test_decisions;
      }
      r = e;
    }
    if (rep.test_decisions > 0)
      for (double* g :
           {&rep.gain_prior_first, &rep.gain_most_delayed, &rep.gain_random, &rep.gain_oracle})
        *g /= rep.test_decisions;
  }
  return prior;
}

}  // namespace lagat
