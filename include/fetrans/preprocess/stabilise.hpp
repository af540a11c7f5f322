#pragma once
/// @file stabilise.hpp
/// Head-motion removal: per frame, the stable markers (forehead, skull, nose bridge) are fitted
/// to their positions in a reference frame of the neutral take by a rigid, similarity or affine
/// transform, and every marker is mapped through its inverse. The head pose of each frame is kept
/// so that it can be put back on generated output (apply_head_motion).

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

enum class StabiliseMethod {
  Rigid,       ///< rotation + translation (Kabsch / Umeyama, det R = +1)
  Similarity,  ///< rotation, translation and one scale (Umeyama)
  Affine       ///< any linear map + translation (2D tracking: 6 parameters; 3D: 12)
};

/// What happens to a frame with too few valid stable markers to fit (3; 4 for a 3D affine fit).
enum class MissingPose {
  Interpolate,  ///< interpolate the pose from the nearest fitted frames (held at the ends)
  Fail          ///< refuse the take, naming the frame range
};

struct StabiliseParams {
  StabiliseMethod method;
  int reference_frame;
  MissingPose missing;
  FETRANS_PARAMS(StabiliseParams)
  template <class V>
  void visit(V&& v) {
    v(param("stabilise_method", method, StabiliseMethod::Rigid)
          .choices({{"rigid", StabiliseMethod::Rigid},
                    {"similarity", StabiliseMethod::Similarity},
                    {"affine", StabiliseMethod::Affine}})
          .help("transform fitted to the stable markers per frame"));
    v(param("reference_frame", reference_frame, -1)
          .min(-1)
          .help("frame of the neutral take used as reference; -1: the most closed mouth when lip "
                "markers are named, else the first frame with every stable marker"));
    v(param("missing_pose", missing, MissingPose::Interpolate)
          .choices({{"interpolate", MissingPose::Interpolate}, {"fail", MissingPose::Fail}})
          .help("frames with too few stable markers: interpolate the pose, or fail"));
  }
};

/// The roles markers play, from the marker set: which are rigid with the skull, and which lip
/// markers face each other (the mouth opening of a frame is the mean distance of the pairs).
struct MarkerRoles {
  std::vector<std::string> stable;
  std::vector<std::string> upper_lip;  ///< paired element by element with lower_lip
  std::vector<std::string> lower_lip;
};

/// A transform target ≈ linear · source + translation, with linear = scale · R for the rigid
/// (scale 1) and similarity fits.
struct PoseFit {
  MatrixXd linear;       ///< dims × dims
  VectorXd translation;  ///< dims
  double scale = 1.0;    ///< s of linear = s·R; |det linear|^(1/dims) for an affine fit
};

/// Least-squares fit of `target` to `source` (Umeyama 1991 for rigid and similarity, with the
/// reflection removed so that det R = +1; ordinary least squares for affine).
/// @param source  #points × dims (dims 2 or 3)
/// @param target  #points × dims, row k the image of source row k
/// Throws ShapeError for mismatched shapes, InvalidArgument for too few points or a degenerate
/// (collinear, or coplanar for a 3D affine fit) layout.
PoseFit fit_pose(const Eigen::Ref<const MatrixXd>& source, const Eigen::Ref<const MatrixXd>& target,
                 StabiliseMethod method);

/// A frame range [first, last], inclusive.
struct FrameRange {
  Index first = 0;
  Index last = 0;
};

/// The head pose per frame: a marker at head coordinates y (the stabilised, reference-frame
/// coordinates) was captured at x = A_t · y + b_t.
struct HeadPose {
  int dims = 3;
  StabiliseMethod method = StabiliseMethod::Rigid;
  MatrixXd linear;       ///< #frames × dims², A_t row-major: A_t(r, c) at column r·dims + c
  MatrixXd translation;  ///< #frames × dims, b_t
  VectorXd scale;        ///< #frames; 1 for rigid, s for similarity, |det A_t|^(1/dims) for affine

  Index frames() const { return linear.rows(); }
  /// A_t (dims × dims).
  MatrixXd linear_at(Index t) const;
  /// A_t / scale_t: a proper rotation for the rigid and similarity fits.
  MatrixXd rotation_at(Index t) const;
};

/// A stabilised take and what was learnt on the way.
struct StabiliseResult {
  MotionClip clip;                        ///< every marker in head coordinates
  HeadPose pose;                          ///< per frame
  std::vector<FrameRange> interpolated;   ///< frames whose pose was interpolated
  VectorXd residual;  ///< #frames: RMS distance (mm) of the stable markers to the reference after
                      ///< the fit; NaN where the pose was interpolated
};

/// Fits a reference on a neutral take, then stabilises takes against it.
class Stabiliser {
 public:
  Stabiliser() = default;
  explicit Stabiliser(MarkerRoles roles, StabiliseParams params = StabiliseParams());

  /// Chooses the reference frame of `neutral` (see StabiliseParams::reference_frame) and stores
  /// the stable markers' positions in it. Throws InvalidArgument naming the take and the marker
  /// when a named marker is absent or missing in the chosen frame.
  void fit(const MotionClip& neutral);

  /// The take with the head motion removed (see StabiliseResult). The take needs the stable
  /// markers (by name) and the reference's dims. Fast: closed form per frame, no allocation per
  /// frame, the output computed column by column.
  StabiliseResult apply(const MotionClip& take) const;

  bool fitted() const { return reference_.size() > 0; }
  const StabiliseParams& params() const { return params_; }
  const MarkerRoles& roles() const { return roles_; }
  /// The frame of the neutral take chosen as reference.
  Index reference_frame() const { return reference_frame_; }
  /// The stable markers in the reference frame: #stable × dims.
  const MatrixXd& reference() const { return reference_; }

  nlohmann::ordered_json to_json() const;
  static Stabiliser from_json(const nlohmann::json& j);

 private:
  StabiliseParams params_;
  MarkerRoles roles_;
  int dims_ = 3;
  Index reference_frame_ = -1;
  MatrixXd reference_;
};

/// Puts the head motion back: x = A_t · y + b_t for every marker of every frame.
/// @param stabilised  a take in head coordinates, #frames equal to pose.frames()
MotionClip apply_head_motion(const MotionClip& stabilised, const HeadPose& pose);

}  // namespace fetrans
