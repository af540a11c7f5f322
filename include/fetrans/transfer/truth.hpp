#pragma once
/// @file truth.hpp
/// How far a transfer is from the true emotional take of the same sentence: the honest check of
/// a model on a neutral take it was not trained on.

#include <string>

#include "fetrans/io/labels.hpp"
#include "fetrans/transfer/transfer_model.hpp"

namespace fetrans {

struct TruthComparison {
  double rms_mm = 0.0;    ///< RMS marker error (eval/metrics.hpp) over every frame and marker, mm
  std::string alignment;  ///< how the truth was aligned: "labels", "dtw" or "dtw (<why not labels>)"
  MotionClip truth;       ///< the truth, stabilised and resampled on the input's frames
};

/// Compares a head-fixed transfer with the true emotional take: the truth is gap-filled and
/// stabilised by the model's output side, time-aligned to the stabilised input exactly as the
/// training pairs were (align_time_map with model.align_params(): the phoneme warp when both
/// label tracks are given, else DTW), resampled on the input's frames, and compared marker by
/// marker with the output. Throws InvalidArgument naming the truth take when its markers do not
/// match the model's, and what align_time_map throws.
TruthComparison compare_with_truth(const TransferModel& model, const HeadFixedTransfer& transfer,
                                   const MotionClip& truth_take, const PhonemeTrack* labels = nullptr,
                                   const PhonemeTrack* truth_labels = nullptr);

}  // namespace fetrans
