#pragma once
// A small generated corpus (neutral, happy and sad takes of 4 sentences) and an LR model on it,
// shared by the transfer area's tests and made once per test binary.
#include <string>

#include "fetrans/synth/corpus_writer.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "test_support.hpp"

namespace fetrans::testing {

inline const Corpus& small_emotion_corpus() {
  static const Corpus corpus = [] {
    const auto dir = fresh_temp_dir("transfer-corpus") / "corpus";
    synth::SynthParams params = synth::synth_preset("tiny");
    params.sentences = 4;
    params.extra_sentences = 0;
    params.emotions = "neutral,happy,sad";
    params.seed = 5;
    synth::write_synth_corpus(dir.string(), params);
    return load_corpus(dir.string());
  }();
  return corpus;
}

inline PipelineParams small_pipeline() {
  PipelineParams p;
  p.pca.n_components = 6;
  return p;
}

/// An LR model of the corpus's (neutral, `to`) pairs.
inline TransferModel small_lr_model(const std::string& to = "happy") {
  const PreparedPairs prepared = prepare_pairs(small_emotion_corpus(), "neutral", to, small_pipeline(), AlignParams());
  return TransferModel::train(prepared, "lr", ModelChoice(), "neutral", to);
}

}  // namespace fetrans::testing
