#include "fetrans/eval/protocol.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/eval/metrics.hpp"

namespace fetrans {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    if (first != std::string::npos) items.push_back(item.substr(first, last - first + 1));
  }
  return items;
}

std::string format_sigma(double sigma) {
  std::ostringstream out;
  out << sigma;
  return out.str();
}

MatrixXd add_noise(const MatrixXd& X, double sigma, RandomStream& rng) {
  MatrixXd noisy = X;
  for (Index c = 0; c < noisy.cols(); ++c)
    for (Index r = 0; r < noisy.rows(); ++r) noisy(r, c) += sigma * rng.normal();
  return noisy;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
}

// Sample standard deviation (n − 1); 0 for a single value.
double std_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double sum = 0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

}  // namespace

std::string NoiseCondition::label() const {
  switch (target) {
    case NoiseTarget::None: return "clean";
    case NoiseTarget::Input: return "input σ=" + format_sigma(sigma);
    case NoiseTarget::History: return "history σ=" + format_sigma(sigma);
    case NoiseTarget::Both: return "both σ=" + format_sigma(sigma);
  }
  return "";
}

std::vector<NoiseCondition> noise_conditions(const EvalParams& params) {
  std::vector<NoiseCondition> conditions{{NoiseTarget::None, 0.0}};
  std::vector<double> sigmas;
  for (const auto& item : split_list(params.noise_levels)) {
    double sigma;
    if (!detail::parse_real(item, sigma) || !(sigma > 0) || !std::isfinite(sigma))
      throw InvalidArgument("EvalParams: noise_levels: '" + item +
                            "' is not a positive number (expected e.g. 0.01,0.1,1)");
    sigmas.push_back(sigma);
  }
  std::vector<NoiseTarget> targets;
  for (const auto& item : split_list(params.noise_targets)) {
    if (item == "input") targets.push_back(NoiseTarget::Input);
    else if (item == "history") targets.push_back(NoiseTarget::History);
    else if (item == "both") targets.push_back(NoiseTarget::Both);
    else
      throw InvalidArgument("EvalParams: noise_targets: '" + item +
                            "' is not one of input, history, both");
  }
  for (NoiseTarget target : targets)
    for (double sigma : sigmas) conditions.push_back({target, sigma});
  return conditions;
}

EvalCell EvalResult::over_splits(std::size_t condition, std::size_t model) const {
  std::vector<double> means;
  for (const auto& cell : rms.at(condition).at(model)) means.push_back(cell.mean);
  return {mean_of(means), std_of(means), static_cast<int>(means.size())};
}

std::pair<MatrixXd, RowVectorXd> copy_input_map(const Pipeline& input_side,
                                                const Pipeline& output_side) {
  if (input_side.marker_names() != output_side.marker_names() ||
      input_side.dims() != output_side.dims())
    throw InvalidArgument("copy_input_map: the two sides have different marker sets");
  const Index ns = input_side.pca().n_components();
  // Rows: the origin, then each unit vector of the input features.
  MatrixXd probes = MatrixXd::Zero(ns + 1, ns);
  probes.bottomRows(ns).setIdentity();
  MotionClip markers;
  markers.dims = input_side.dims();
  markers.marker_names = input_side.marker_names();
  markers.data = input_side.decode(probes);
  const MatrixXd encoded = output_side.encode(markers);
  RowVectorXd offset = encoded.row(0);
  MatrixXd linear = encoded.bottomRows(ns).rowwise() - offset;
  return {std::move(linear), std::move(offset)};
}

EvalResult evaluate(const std::vector<AlignedPair>& pairs, const Pipeline& input_side,
                    const Pipeline& output_side, const std::vector<ModelEntry>& models,
                    const SplitParams& split_params, const EvalParams& params,
                    const EvalProgress& progress) {
  validate(params);
  if (models.empty()) throw InvalidArgument("evaluate: no models to evaluate");
  for (const auto& pair : pairs) {
    if (pair.neutral.frames() != pair.emotional.frames())
      throw ShapeError("evaluate: pair '" + pair.id + "' has " +
                       std::to_string(pair.neutral.frames()) + " neutral and " +
                       std::to_string(pair.emotional.frames()) +
                       " emotional frames (align them first)");
    if (pair.neutral.frames() <= params.given_frames)
      throw InvalidArgument("evaluate: pair '" + pair.id + "' has " +
                            std::to_string(pair.neutral.frames()) +
                            " frames, not more than given_frames (" +
                            std::to_string(params.given_frames) + ")");
  }
  auto say = [&](const std::string& message) {
    if (progress) progress(message);
  };

  EvalResult result;
  for (const auto& entry : models) result.models.push_back(entry.name);
  result.conditions = noise_conditions(params);
  result.splits = random_splits(static_cast<Index>(pairs.size()), split_params);
  result.rms.assign(result.conditions.size(),
                    std::vector<std::vector<EvalCell>>(models.size(),
                                                       std::vector<EvalCell>(result.splits.size())));
  result.fit_seconds.assign(models.size(), 0.0);
  const int dims = output_side.dims();
  const auto k = static_cast<Index>(params.given_frames);

  for (std::size_t s = 0; s < result.splits.size(); ++s) {
    const Split& split = result.splits[s];
    const std::string where = "split " + std::to_string(s + 1) + "/" + std::to_string(result.splits.size());
    say(where + ": fitting the feature stages on " + std::to_string(split.train.size()) + " pairs");
    Pipeline input_pipe = input_side, output_pipe = output_side;
    {
      std::vector<MotionClip> neutral, emotional;
      for (Index i : split.train) {
        neutral.push_back(pairs[static_cast<std::size_t>(i)].neutral);
        emotional.push_back(pairs[static_cast<std::size_t>(i)].emotional);
      }
      input_pipe.fit_features(neutral);
      output_pipe.fit_features(emotional);
    }
    auto encode_pair = [&](Index i, MatrixXd& S, MatrixXd& O) {
      S = input_pipe.encode(pairs[static_cast<std::size_t>(i)].neutral);
      O = output_pipe.encode(pairs[static_cast<std::size_t>(i)].emotional);
    };
    SequenceSet<double> train(input_pipe.pca().n_components(), output_pipe.pca().n_components());
    for (Index i : split.train) {
      MatrixXd S, O;
      encode_pair(i, S, O);
      train.add(std::move(S), std::move(O));
    }
    std::vector<MatrixXd> test_inputs(split.test.size()), test_outputs(split.test.size());
    for (std::size_t j = 0; j < split.test.size(); ++j) encode_pair(split.test[j], test_inputs[j], test_outputs[j]);

    const SplitContext context{input_pipe, output_pipe};
    for (std::size_t m = 0; m < models.size(); ++m) {
      say(where + ": fitting " + models[m].name);
      auto model = models[m].make(context);
      const auto started = std::chrono::steady_clock::now();
      model->fit(train);
      result.fit_seconds[m] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (first_valid_time(model->input_order(), model->output_order()) > k)
        throw InvalidArgument("evaluate: " + models[m].name + " needs " +
                              std::to_string(first_valid_time(model->input_order(), model->output_order())) +
                              " given frames but given_frames is " + std::to_string(k));
      const int runs = model->stochastic() ? params.repeats : 1;
      say(where + ": testing " + models[m].name + " on " + std::to_string(split.test.size()) +
          " pairs, " + std::to_string(result.conditions.size()) + " conditions");
      for (std::size_t c = 0; c < result.conditions.size(); ++c) {
        const NoiseCondition& condition = result.conditions[c];
        std::vector<double> run_rms;
        for (int run = 0; run < runs; ++run) {
          // Per test pair, then merged in order: the same result on any thread count.
          std::vector<MarkerErrorAccumulator> per_pair(split.test.size(), MarkerErrorAccumulator(dims));
          parallel_for(0, static_cast<Index>(split.test.size()), params.threads, [&](Index j) {
            const auto pair_index = static_cast<std::uint64_t>(split.test[static_cast<std::size_t>(j)]);
            // The noise depends on the split, condition, pair and run, never on the model.
            RandomStream noise(static_cast<std::uint64_t>(params.seed), {0xE7A1, s, c, pair_index, static_cast<std::uint64_t>(run)});
            MatrixXd S = test_inputs[static_cast<std::size_t>(j)];
            MatrixXd given = test_outputs[static_cast<std::size_t>(j)].topRows(k);
            const bool noisy_input = condition.target == NoiseTarget::Input || condition.target == NoiseTarget::Both;
            const bool noisy_history = condition.target == NoiseTarget::History || condition.target == NoiseTarget::Both;
            if (noisy_input) S = add_noise(S, condition.sigma, noise);
            if (noisy_history) given = add_noise(given, condition.sigma, noise);
            const std::uint64_t seed = mix64(static_cast<std::uint64_t>(params.seed) ^ mix64(pair_index * 1000003u + static_cast<std::uint64_t>(run)));
            const MatrixXd predicted = model->predict_sequence(S, given, seed);
            per_pair[static_cast<std::size_t>(j)].add(
                output_pipe.decode(predicted), pairs[static_cast<std::size_t>(pair_index)].emotional.data, k);
          });
          MarkerErrorAccumulator total(dims);
          for (const auto& acc : per_pair) total.merge(acc);
          run_rms.push_back(total.rms());
        }
        result.rms[c][m][s] = {mean_of(run_rms), std_of(run_rms), runs};
      }
    }
  }
  return result;
}

}  // namespace fetrans
