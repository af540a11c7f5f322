"""Pca against NumPy's SVD, and Stabiliser / fit_pose / apply_head_motion on motions with a known
head motion."""

import pickle

import numpy as np
import pytest

import fetrans

SEED = 424242  # fixed: every random draw below


def correlated_data(frames=200, dims=6, seed=SEED):
    rng = np.random.default_rng(seed)
    scales = np.array([5.0, 3.0, 2.0, 1.0, 0.5, 0.2])[:dims]  # distinct variances: a unique basis
    basis, _ = np.linalg.qr(rng.normal(size=(dims, dims)))
    return 10 + (rng.normal(size=(frames, dims)) * scales) @ basis.T


def test_pca_matches_numpy_svd():
    X = correlated_data()
    pca = fetrans.Pca(n_components=3).fit(X)
    assert pca.fitted and pca.dims == 6 and pca.n_components == 3
    centred = X - X.mean(axis=0)
    _, s, vt = np.linalg.svd(centred, full_matrices=False)
    # An eigendecomposition and an SVD of 200 × 6 data agree to about 1e-12 relative.
    np.testing.assert_allclose(pca.mean, X.mean(axis=0), rtol=1e-13)
    np.testing.assert_allclose(pca.explained_variance, s[:3] ** 2 / (len(X) - 1), rtol=1e-10)
    np.testing.assert_allclose(pca.total_variance, (s**2).sum() / (len(X) - 1), rtol=1e-12)
    np.testing.assert_allclose(pca.retained_variance_fraction, (s[:3] ** 2).sum() / (s**2).sum(), rtol=1e-12)
    # Each component is signed so that its largest-magnitude loading is positive.
    expected = vt[:3].T * np.sign(vt[:3].T[np.abs(vt[:3].T).argmax(axis=0), range(3)])
    np.testing.assert_allclose(pca.components, expected, atol=1e-10)
    np.testing.assert_allclose(pca.transform(X), centred @ pca.components, atol=1e-10)


def test_pca_round_trip_and_variance_fraction():
    X = correlated_data()
    full = fetrans.Pca(n_components=6).fit(X)
    # All components: the inverse undoes the transform up to rounding (1e-10 on values ~ 10).
    np.testing.assert_allclose(full.inverse_transform(full.transform(X)), X, atol=1e-10)
    variances = full.explained_variance
    fraction = variances[:4].sum() / variances.sum() - 1e-9  # just reached by 4 components
    assert fetrans.Pca(n_components=0, variance_fraction=fraction).fit(X).n_components == 4
    params = fetrans.PcaParams(n_components=2)
    assert fetrans.Pca(params).fit(X).n_components == 2 and fetrans.Pca(params).params == params


def test_pca_json_and_pickle_round_trips():
    pca = fetrans.Pca(n_components=3).fit(correlated_data())
    X = correlated_data(frames=10, seed=SEED + 1)
    for copy in [fetrans.Pca.from_json(pca.to_json()), pickle.loads(pickle.dumps(pca))]:
        assert copy.to_json() == pca.to_json()
        np.testing.assert_array_equal(copy.transform(X), pca.transform(X))
    unfitted = pickle.loads(pickle.dumps(fetrans.Pca(n_components=2)))
    assert not unfitted.fitted and unfitted.params.n_components == 2


def test_pca_errors_carry_the_librarys_message():
    with pytest.raises(ValueError, match=r"Pca::fit: n_components \(10\) exceeds the data's 6 dimensions"):
        fetrans.Pca(n_components=10).fit(correlated_data())
    with pytest.raises(ValueError, match="variance_fraction"):
        fetrans.Pca(variance_fraction=1.5)
    with pytest.raises(ValueError):
        fetrans.Pca(n_components=2).fit(correlated_data()).transform(np.zeros((3, 5)))


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


STABLE = ["forehead_l", "forehead_r", "nose_bridge", "skull_back", "skull_top"]
NAMES = STABLE + ["lip_upper", "lip_lower", "cheek_l"]


def moving_head(frames=40, seed=SEED):
    """A face whose markers are rigid in head coordinates (frame 0 is the head frame), moved by
    a known rotation about z and a translation; the lips and cheek also move on the face."""
    rng = np.random.default_rng(seed)
    head = rng.normal(scale=60.0, size=(len(NAMES), 3))
    angles = 0.3 * np.sin(np.linspace(0, 3, frames))
    angles[0] = 0.0
    shifts = np.cumsum(rng.normal(scale=2.0, size=(frames, 3)), axis=0)
    shifts[0] = 0.0
    face = np.repeat(head[None], frames, axis=0)
    face[:, 5:, 2] += 5 * np.sin(np.linspace(0, 6, frames))[:, None]  # speech, not head motion
    data = np.einsum("tij,tmj->tmi", np.array([rotation_z(a) for a in angles]), face) + shifts[:, None, :]
    return fetrans.Motion(data, fps=100.0, marker_names=NAMES), face, angles, shifts


def test_stabiliser_removes_a_known_head_motion():
    motion, face, angles, shifts = moving_head()
    stabiliser = fetrans.Stabiliser(STABLE, reference_frame=0).fit(motion)
    assert stabiliser.fitted and stabiliser.reference_frame == 0 and stabiliser.stable == STABLE
    np.testing.assert_allclose(stabiliser.reference, face[0, :5], atol=1e-9)
    result = stabiliser.apply(motion)
    # Closed-form fits of exact rigid data: 1e-8 mm on coordinates of ~100 mm.
    np.testing.assert_allclose(result.clip.data, face, atol=1e-8)
    assert result.pose.frames == 40 and result.pose.method == "rigid" and result.interpolated == []
    np.testing.assert_allclose(result.pose.linear, [rotation_z(a) for a in angles], atol=1e-10)
    np.testing.assert_allclose(result.pose.rotation, result.pose.linear, atol=1e-12)
    np.testing.assert_allclose(result.pose.translation, shifts, atol=1e-8)
    np.testing.assert_allclose(result.pose.scale, 1.0)
    np.testing.assert_allclose(result.pose.linear_at(7), rotation_z(angles[7]), atol=1e-10)
    assert np.nanmax(result.residual) < 1e-8
    # Putting the head motion back gives the captured take.
    np.testing.assert_allclose(fetrans.apply_head_motion(result.clip, result.pose).data, motion.data, atol=1e-8)


def test_stabiliser_round_trips_and_errors():
    motion, *_ = moving_head(frames=10)
    stabiliser = fetrans.Stabiliser(STABLE, stabilise_method="similarity", reference_frame=2).fit(motion)
    for copy in [fetrans.Stabiliser.from_json(stabiliser.to_json()), pickle.loads(pickle.dumps(stabiliser))]:
        assert copy.to_json() == stabiliser.to_json()
        np.testing.assert_array_equal(copy.apply(motion).clip.data, stabiliser.apply(motion).clip.data)
    assert stabiliser.params.stabilise_method == "similarity"
    with pytest.raises(ValueError, match="no_such_marker"):
        fetrans.Stabiliser(["no_such_marker"] + STABLE).fit(motion)
    with pytest.raises(ValueError, match="stabilise_method"):
        fetrans.Stabiliser(STABLE, stabilise_method="wobbly")
    with pytest.raises(ValueError, match="frame 10"):
        stabiliser.apply(motion).pose.linear_at(10)


def test_fit_pose_recovers_a_similarity_transform():
    rng = np.random.default_rng(SEED)
    source = rng.normal(size=(6, 3))
    R, t, s = rotation_z(0.7), np.array([1.0, -2.0, 3.0]), 1.5
    target = s * source @ R.T + t
    fit = fetrans.fit_pose(source, target, method="similarity")
    # Exact data: the closed form recovers it to rounding (1e-12).
    np.testing.assert_allclose(fit.linear, s * R, atol=1e-12)
    np.testing.assert_allclose(fit.translation, t, atol=1e-12)
    assert fit.scale == pytest.approx(s, rel=1e-12)
    rigid = fetrans.fit_pose(source, target)
    assert rigid.scale == 1.0
    with pytest.raises(ValueError):
        fetrans.fit_pose(source[:2], target[:2])
    with pytest.raises(ValueError):
        fetrans.fit_pose(source, target[:, :2])
