#include "fetrans/transfer/truth.hpp"

#include "fetrans/eval/metrics.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {

TruthComparison compare_with_truth(const TransferModel& model, const HeadFixedTransfer& transfer,
                                   const MotionClip& truth_take, const PhonemeTrack* labels,
                                   const PhonemeTrack* truth_labels) {
  const MotionClip emotional = model.output_side().prepare(truth_take).stabilised;
  TruthComparison out;
  const VectorXd time_map =
      align_time_map(transfer.input, emotional, labels, truth_labels, model.align_params(), out.alignment);
  out.truth = resample(emotional, time_map, transfer.input.fps);
  out.truth.source = truth_take.source;
  out.rms_mm = rms_marker_error(transfer.output.data, out.truth.data, transfer.output.dims);
  return out;
}

}  // namespace fetrans
