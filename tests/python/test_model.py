"""The low-level IOTRBM: weights as NumPy views, the history layout, free energy, likelihood and
mean-field generation against NumPy formulas, exact sampling, CD training with a progress
callback that cancels, streaming generation equal to batch generation, errors."""

import itertools
import pickle

import numpy as np
import pytest

import fetrans

SEED = 20240611  # fixed: every random test below draws from this


def random_model(ns=2, no=3, nh=4, n=2, m=3, scale=0.3, seed=SEED):
    model = fetrans.Iotrbm(ns, no, hidden_units=nh, input_order=n, output_order=m)
    rng = np.random.default_rng(seed)
    for name in "WCPDQ":
        setattr(model, name, scale * rng.normal(size=getattr(model, name).shape))
    model.c = rng.normal(size=no)
    model.d = rng.normal(size=nh)
    return model


def sequences(count=3, frames=60, ns=2, no=3, seed=SEED):
    """Aligned pairs of a smooth input and an output that follows it with a lag."""
    rng = np.random.default_rng(seed)
    inputs, outputs = [], []
    for _ in range(count):
        t = np.arange(frames)[:, None]
        s = np.sin(0.1 * t * (1 + np.arange(ns)) + rng.uniform(0, 6, ns))
        o = np.roll(s @ rng.normal(size=(ns, no)), 2, axis=0) + 0.05 * rng.normal(size=(frames, no))
        inputs.append(s)
        outputs.append(o)
    return inputs, outputs


def softplus(a):
    return np.logaddexp(0.0, a)


def numpy_biases(model, X):
    no, m = model.output_dims, model.output_order
    xo, xs = X[:, : m * no], X[:, m * no :]
    chat = model.c + xo @ model.C.T + xs @ model.P.T  # eq. (8)
    dhat = model.d + xo @ model.D.T + xs @ model.Q.T  # eq. (9)
    return chat, dhat


def test_shapes_and_zero_initial_weights():
    model = fetrans.Iotrbm(2, 3, hidden_units=4, input_order=2, output_order=3)
    assert (model.input_dims, model.output_dims, model.hidden_units) == (2, 3, 4)
    assert model.history_dims == 3 * 3 + 2 * 2
    shapes = {k: getattr(model, k).shape for k in ["W", "C", "P", "D", "Q", "c", "d"]}
    assert shapes == {"W": (3, 4), "C": (3, 9), "P": (3, 4), "D": (4, 9), "Q": (4, 4), "c": (3,), "d": (4,)}
    assert all(not getattr(model, k).any() for k in shapes)
    trbm = fetrans.Iotrbm(0, 3, hidden_units=2)
    assert trbm.P.shape == (3, 0) and trbm.Q.shape == (2, 0)


def test_weights_are_views_and_assignment_checks_the_shape():
    model = fetrans.Iotrbm(2, 3, hidden_units=4)
    W = model.W
    W[1, 2] = 5.0  # writes into the model
    model.Q[0, :] = 1.0
    model.c[2] = -1.0
    assert model.W[1, 2] == 5.0 and (model.Q[0] == 1.0).all() and model.c[2] == -1.0
    del model
    assert W[1, 2] == 5.0  # the view keeps the model alive
    model = fetrans.Iotrbm(2, 3, hidden_units=4)
    with pytest.raises(ValueError, match=r"Iotrbm.W: expected a 3 × 4 array, got 4 × 3"):
        model.W = np.zeros((4, 3))
    with pytest.raises(ValueError, match=r"Iotrbm.d: expected 4 values, got 3"):
        model.d = np.zeros(3)


def test_history_rows_follow_the_layout():
    s = np.arange(12.0).reshape(6, 2)  # s_t = (2t, 2t + 1)
    o = 100 + np.arange(18.0).reshape(6, 3)
    O, X = fetrans.history_rows(s, o, input_order=2, output_order=3)
    # Valid frames t = max(M, N - 1) = 3 .. 5; X = [o_{t-1} o_{t-2} o_{t-3} | s_t s_{t-1}].
    np.testing.assert_array_equal(O, o[3:])
    for row, t in enumerate(range(3, 6)):
        expected = np.concatenate([o[t - 1], o[t - 2], o[t - 3], s[t], s[t - 1]])
        np.testing.assert_array_equal(X[row], expected)
    O2, X2 = fetrans.history_rows([s, s], [o, o], 2, 3)
    assert O2.shape == (6, 3) and X2.shape == (6, 13)


def test_biases_and_free_energy_match_numpy():
    model = random_model()
    inputs, outputs = sequences()
    O, X = fetrans.history_rows(inputs, outputs, model.input_order, model.output_order)
    chat, dhat = numpy_biases(model, X)
    # Same sums in another order: agreement to a few ulps of the values (about 1e-15 relative).
    np.testing.assert_allclose(model.dynamic_biases(X), np.hstack([chat, dhat]), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.hidden_probabilities(O, dhat), 1 / (1 + np.exp(-(dhat + O @ model.W))),
                               rtol=1e-12)  # eq. (12)
    H = (np.random.default_rng(SEED).uniform(size=dhat.shape) < 0.5).astype(float)
    np.testing.assert_allclose(model.output_means(H, chat), chat + H @ model.W.T, rtol=1e-12)  # eq. (13)
    F = 0.5 * ((O - chat) ** 2).sum(axis=1) - softplus(dhat + O @ model.W).sum(axis=1)
    np.testing.assert_allclose(model.free_energy(O, X), F, rtol=1e-12, atol=1e-12)


def test_log_likelihood_matches_the_enumerated_mixture():
    model = random_model(nh=3)
    O, X = fetrans.history_rows(*sequences(count=1, frames=20), model.input_order, model.output_order)
    chat, dhat = numpy_biases(model, X)
    # log p(o) = −F(o) − log Z, Z = (2π)^(No/2) Σ_h exp(d̂ᵀh + ĉᵀWh + ½‖Wh‖²) over the 2^Nh states.
    states = np.array(list(itertools.product([0.0, 1.0], repeat=model.hidden_units)))
    WH = states @ model.W.T
    logits = dhat @ states.T + chat @ WH.T + 0.5 * (WH**2).sum(axis=1)
    log_z = 0.5 * model.output_dims * np.log(2 * np.pi) + np.logaddexp.reduce(logits, axis=1)
    expected = -model.free_energy(O, X) - log_z
    # log-sum-exp in both, in other orders: 1e-10 absolute on values of order 10.
    np.testing.assert_allclose(model.log_likelihood(O, X), expected, rtol=0, atol=1e-10)


def test_exact_samples_have_the_mixture_mean():
    model = random_model(nh=3)
    _, X = fetrans.history_rows(*sequences(count=1, frames=10), model.input_order, model.output_order)
    rows = np.repeat(X[:1], 4000, axis=0)  # one history, 4000 independent draws (row i: stream i)
    draws = model.sample_exact(rows, seed=SEED)
    np.testing.assert_array_equal(draws, model.sample_exact(rows, seed=SEED))
    chat, dhat = numpy_biases(model, X[:1])
    states = np.array(list(itertools.product([0.0, 1.0], repeat=3)))
    WH = states @ model.W.T
    logits = (dhat @ states.T + chat @ WH.T + 0.5 * (WH**2).sum(axis=1)).ravel()
    weights = np.exp(logits - logits.max())
    weights /= weights.sum()
    mean = chat.ravel() + weights @ WH
    # Each component's std is about 1.1 (unit noise plus the mixture's spread), so the standard
    # error of a 4000-draw mean is about 0.018: 0.1 is more than 5 standard errors.
    np.testing.assert_allclose(draws.mean(axis=0), mean, atol=0.1)


def test_json_and_pickle_round_trips():
    model = random_model()
    O, X = fetrans.history_rows(*sequences(count=1), model.input_order, model.output_order)
    for copy in [fetrans.Iotrbm.from_json(model.to_json()), pickle.loads(pickle.dumps(model)), model.copy()]:
        assert copy.to_json() == model.to_json()
        np.testing.assert_array_equal(copy.free_energy(O, X), model.free_energy(O, X))
    independent = model.copy()
    independent.W[0, 0] += 1
    assert independent.W[0, 0] != model.W[0, 0]


def test_bad_arguments_raise_value_errors_with_the_librarys_message():
    with pytest.raises(ValueError, match="hidden_units"):
        fetrans.Iotrbm(2, 3, hidden_units=0)
    with pytest.raises(ValueError, match="unknown"):
        fetrans.CdTrainer(no_such_parameter=1)
    model = random_model()
    with pytest.raises(ValueError):
        model.free_energy(np.zeros((4, 3)), np.zeros((4, model.history_dims + 1)))
    big = fetrans.Iotrbm(0, 2, hidden_units=fetrans.Iotrbm.max_exact_hidden + 1, input_order=1, output_order=1)
    with pytest.raises(ValueError):
        big.log_likelihood(np.zeros((1, 2)), np.zeros((1, 2)))
    with pytest.raises(ValueError, match="2-D array"):
        fetrans.history_rows(None, np.zeros(5), 1, 1)


TRAIN = {"hidden_units": 4, "input_order": 2, "output_order": 2, "epochs": 4, "batch_size": 50,
         "validation_fraction": 0.0, "seed": 3}


def test_training_reports_every_epoch_and_is_reproducible():
    inputs, outputs = sequences()
    seen = []
    result = fetrans.CdTrainer(**TRAIN).train(inputs, outputs, progress=lambda p: seen.append(dict(p)))
    assert result.stop == "completed" and result.epochs_run == 4 and result.best_epoch == 4
    assert [p["epoch"] for p in seen] == [1, 2, 3, 4] and all(p["epochs"] == 4 for p in seen)
    assert [p["reconstruction_error"] for p in seen] == result.reconstruction_error
    assert result.validation_rms == []
    model = result.model
    assert (model.input_dims, model.output_dims, model.hidden_units) == (2, 3, 4)
    assert model.first_non_finite() is None
    again = fetrans.CdTrainer(fetrans.IotrbmParams(hidden_units=4, input_order=2, output_order=2),
                              fetrans.CdParams(**{k: v for k, v in TRAIN.items() if k not in
                                                  ("hidden_units", "input_order", "output_order")}))
    assert again.train(inputs, outputs).model.to_json() == model.to_json()


def test_progress_returning_false_cancels():
    inputs, outputs = sequences()
    result = fetrans.CdTrainer(**TRAIN).train(inputs, outputs, progress=lambda p: p["epoch"] < 2)
    assert result.stop == "cancelled" and result.epochs_run == 2


def test_progress_raising_cancels_and_reraises():
    class Stop(Exception):
        pass

    def progress(p):
        if p["epoch"] == 2:
            raise Stop("enough")

    inputs, outputs = sequences()
    trainer = fetrans.CdTrainer(**TRAIN)
    with pytest.raises(Stop, match="enough"):
        trainer.train(inputs, outputs, progress=progress)
    assert trainer.train(inputs, outputs).epochs_run == 4  # the trainer is still usable


def test_trbm_trains_without_input():
    _, outputs = sequences(count=2)
    result = fetrans.CdTrainer(**TRAIN).train(None, outputs)
    assert result.model.input_dims == 0 and result.epochs_run == 4
    gen = fetrans.Generator(result.model, deterministic=True)
    out = gen.generate(np.zeros((30, 0)), outputs[0][: gen.seed_frames])
    stream = gen.stream(outputs[0][: gen.seed_frames])
    np.testing.assert_allclose(np.array([stream.step() for _ in range(30)]), out, rtol=1e-12, atol=1e-12)


def test_deterministic_generation_is_numpy_mean_field():
    model = random_model()
    inputs, outputs = sequences(count=1, frames=25)
    gen = fetrans.Generator(model, deterministic=True, gibbs_steps=3)
    t0 = gen.seed_frames
    assert t0 == max(model.output_order, model.input_order - 1)
    out = gen.generate(inputs[0], outputs[0][:t0])
    expected = outputs[0].copy()
    for t in range(t0, 25):
        _, X = fetrans.history_rows(inputs[0][: t + 1], expected[: t + 1], model.input_order, model.output_order)
        chat, dhat = numpy_biases(model, X[-1:])
        v = expected[t - 1 : t]
        for step in range(3):  # MODEL.md section 3, mean-field: h = p, the last step ĉ + W p
            p = 1 / (1 + np.exp(-(dhat + v @ model.W)))
            v = chat + p @ model.W.T
        expected[t] = v[0]
    # The same operations in another order, compounded over 20 frames: 1e-10.
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-10)


def test_streaming_step_equals_batch_generation():
    model = random_model()
    inputs, outputs = sequences(count=2, frames=30)
    gen = fetrans.Generator(model, runs=2, seed=9, gibbs_steps=5)
    t0 = gen.seed_frames
    batch = gen.generate(inputs, [o[:t0] for o in outputs])
    assert isinstance(batch, list) and len(batch) == 2
    np.testing.assert_array_equal(batch[1][:t0], outputs[1][:t0])
    stream = fetrans.GeneratorStream(model, outputs[1][:t0], sequence_id=1, runs=2, seed=9, gibbs_steps=5)
    frames = []
    for s in inputs[1]:
        assert stream.time == len(frames)
        frames.append(stream.step(s))
    # Batched products round differently from one row's: 1e-12.
    np.testing.assert_allclose(np.array(frames), batch[1], rtol=0, atol=1e-12)
    other_seed = fetrans.Generator(model, runs=2, seed=10, gibbs_steps=5).generate(inputs, [o[:t0] for o in outputs])
    assert not np.array_equal(other_seed[1], batch[1])


def test_generation_errors_name_the_problem():
    model = random_model()
    gen = fetrans.Generator(model)
    with pytest.raises(ValueError, match="Generator::generate"):
        gen.generate([np.zeros((10, 5))], [np.zeros((3, 3))])
    with pytest.raises(ValueError, match="GeneratorStream"):
        gen.stream(np.zeros((1, 3)))
    stream = gen.stream(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="the model expects 2"):
        stream.step(np.zeros(4))
    with pytest.raises(ValueError, match="gibbs_steps"):
        fetrans.Generator(model, gibbs_steps=0)


def test_checkpoints_resume_to_the_same_model():
    inputs, outputs = sequences()
    trainer = fetrans.CdTrainer(**TRAIN)
    checkpoints = []
    whole = trainer.train(inputs, outputs, checkpoint_every=2, checkpoint=checkpoints.append)
    assert [c.epoch for c in checkpoints] == [2, 4]
    first = checkpoints[0]
    assert first.reconstruction_error == whole.reconstruction_error[:2] and first.params.epochs == 4
    for copy in [fetrans.TrainingCheckpoint.from_json(first.to_json()), pickle.loads(pickle.dumps(first))]:
        assert copy.to_json() == first.to_json()
        resumed = trainer.train(inputs, outputs, resume_from=copy)
        assert resumed.model.to_json() == whole.model.to_json()
        assert resumed.reconstruction_error == whole.reconstruction_error


def test_a_cancel_flag_stops_training_after_the_minibatch():
    inputs, outputs = sequences()
    flag = fetrans.CancelFlag()
    flag.set()
    early = fetrans.CdTrainer(**TRAIN).train(inputs, outputs, cancel=flag)
    assert early.stop == "cancelled" and early.best_epoch == 0
    flag.clear()
    assert not flag.is_set()

    def progress(p):  # stands in for another thread setting the flag during epoch 3
        if p["epoch"] == 2:
            flag.set()

    result = fetrans.CdTrainer(**TRAIN).train(inputs, outputs, progress, cancel=flag)
    assert result.stop == "cancelled" and result.best_epoch == 2 and flag.is_set()


def test_a_raising_checkpoint_callback_stops_training():
    def sink(checkpoint):
        raise KeyError(checkpoint.epoch)

    inputs, outputs = sequences()
    with pytest.raises(KeyError, match="2"):
        fetrans.CdTrainer(**TRAIN).train(inputs, outputs, checkpoint_every=2, checkpoint=sink)


def test_another_thread_cancels_a_long_training():
    # train() releases the GIL: the main thread runs while it trains and sets the flag, which
    # stops training after the current minibatch, long before its 20000 epochs.
    import threading

    inputs, outputs = sequences()
    flag = fetrans.CancelFlag()
    out = {}
    trainer = fetrans.CdTrainer(**{**TRAIN, "epochs": 20000, "patience": 0})
    worker = threading.Thread(target=lambda: out.update(result=trainer.train(inputs, outputs, cancel=flag)))
    worker.start()
    worker.join(timeout=0.2)
    flag.set()
    worker.join(timeout=60)
    assert not worker.is_alive()
    assert out["result"].stop == "cancelled" and out["result"].epochs_run < 20000
