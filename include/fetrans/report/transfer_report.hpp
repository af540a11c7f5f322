#pragma once
/// @file transfer_report.hpp
/// The HTML preview of one transfer: one self-contained page (inline script and styles, no
/// network) with a synchronised player of the neutral input, the generated output and, when
/// given, the true emotional take (front view, and side view for 3D), the per-frame RMS error
/// curve with a cursor linked to the player, and the input's phones under it.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fetrans/core/types.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/transfer/transfer_model.hpp"

namespace fetrans {

/// What a transfer report shows. All clips share the input's markers (same names, ignoring a
/// `Subject:` prefix, same order), dims, fps and frames, in one head-fixed coordinate frame.
struct TransferReportData {
  MotionClip input;                    ///< the neutral take, stabilised
  MotionClip output;                   ///< the generated emotional take, head-fixed
  std::optional<MotionClip> truth;     ///< the true emotional take, stabilised, aligned to `input`
  std::optional<PhonemeTrack> labels;  ///< the input's phones (times in seconds)
  std::string from = "neutral", to = "emotional";  ///< the emotions, for the captions
  std::string title;                   ///< the page's heading
  nlohmann::ordered_json details = nlohmann::ordered_json::object();  ///< shown as a key/value table
  /// Throws ShapeError naming the clip and what differs from the input.
  void validate() const;
  /// The curve the page plots (#frames, mm): frame_rms_error() of the output against the truth,
  /// or, without a truth, against the input (how far the transfer moved each frame).
  VectorXd frame_error() const;
  /// The paper's RMS marker error (eval/metrics.hpp, pooled over every frame and marker) of the
  /// output against the truth, or without a truth against the input: the number
  /// `fetrans transfer --truth` prints for the same take.
  double overall_error() const;
};

/// Runs the transfer and assembles the report: the input stabilised by the model's input side
/// and the model's head-fixed output (TransferModel::transfer_head_fixed with `options`; its
/// keep_head_motion is ignored), and the truth stabilised by the output side and time-aligned to
/// the input exactly as training pairs are (compare_with_truth(): the phoneme warp when both
/// label tracks are given and the model's alignment allows it, else DTW), resampled on the
/// input's frames. Throws what the transfer and the alignment throw, and ParseError naming the
/// labels when they run past the take.
TransferReportData prepare_transfer_report(const TransferModel& model, const MotionClip& neutral_take,
                                           const std::optional<PhonemeTrack>& labels = std::nullopt,
                                           const std::optional<MotionClip>& truth_take = std::nullopt,
                                           const std::optional<PhonemeTrack>& truth_labels = std::nullopt,
                                           const TransferOptions& options = TransferOptions());

/// Per frame, the RMS over markers of the Euclidean distance between `a` and `b` (mm): the
/// paper's metric (eval/metrics.hpp) one frame at a time. Markers that are gaps (NaN) in either
/// are left out; a frame with no marker left is NaN.
/// @param a, b  #frames × (#markers · dims), same shape
/// @return      #frames
VectorXd frame_rms_error(const Eigen::Ref<const MatrixXd>& a, const Eigen::Ref<const MatrixXd>& b, int dims);

/// The page as a string (for a notebook to display inline).
std::string transfer_report_html(const TransferReportData& data);
/// Writes the page atomically (IoError naming `path` on failure).
void write_transfer_report(const std::string& path, const TransferReportData& data);

}  // namespace fetrans
