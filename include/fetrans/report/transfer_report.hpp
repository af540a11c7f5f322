#pragma once
/// @file transfer_report.hpp
/// The HTML preview of one transfer: one self-contained page (inline script and styles, no
/// network) with a synchronised player of the neutral input, the generated output and, when
/// given, the true emotional take (front view, and side view for 3D), the per-frame RMS error
/// curve with a cursor linked to the player, and the input's phones under it.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fetrans/core/types.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/transfer/prepare.hpp"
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
  /// sqrt of the mean over frames of frame_error()² (frames that are NaN left out; NaN if all are).
  double overall_error() const;
};

/// The alignment the model was trained with (from its metadata's "parameters"; the defaults
/// for what is not recorded there).
AlignParams training_alignment(const TransferModel& model);

/// Runs the transfer and assembles the report: the input stabilised by the model's input side,
/// the model's head-fixed output (generated with `seed`), and the truth stabilised by the output
/// side and time-aligned to the input as prepare_pairs() aligns training pairs (training_alignment():
/// phoneme warp when both label tracks are given and the method allows it, else DTW of the
/// centred markers), then resampled on the input's frames. Throws what transfer() and the
/// stages throw, and InvalidArgument when the model was trained with `align: labels` and the
/// truth comes without both label tracks.
TransferReportData prepare_transfer_report(const TransferModel& model, const MotionClip& neutral_take,
                                           const std::optional<PhonemeTrack>& labels = std::nullopt,
                                           const std::optional<MotionClip>& truth_take = std::nullopt,
                                           const std::optional<PhonemeTrack>& truth_labels = std::nullopt,
                                           std::uint64_t seed = 1);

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
