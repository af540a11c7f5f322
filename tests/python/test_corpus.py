"""Generating a corpus from Python and reading it back: takes, pairs, motion and labels."""

import json

import numpy as np
import pytest

import fetrans


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=4, extra_sentences=0)


def test_synth_writes_the_takes_it_was_asked_for(corpus):
    assert len(corpus) == 8  # 4 sentences × (neutral, happy)
    assert sorted({t.emotion for t in corpus.takes}) == ["happy", "neutral"]
    assert corpus.metadata["params"]["sentences"] == 4
    with open(corpus.path_of("corpus.json")) as f:
        manifest = json.load(f)
    assert len(manifest["takes"]) == 8


def test_load_reads_the_same_corpus(corpus):
    loaded = fetrans.Corpus.load(corpus.root)
    assert [t.id for t in loaded.takes] == [t.id for t in corpus.takes]
    assert loaded.marker_names == corpus.marker_names
    assert (loaded.fps, loaded.dims, loaded.units) == (100.0, 3, "mm")


def test_pairs_join_speaker_and_sentence(corpus):
    pairs = corpus.pairs("neutral", "happy")
    assert len(pairs) == 4
    for a, b in pairs:
        assert (a.emotion, b.emotion) == ("neutral", "happy")
        assert (a.speaker, a.sentence_id) == (b.speaker, b.sentence_id)
    assert corpus.pairs("neutral", "sad") == []


def test_takes_read_as_motion_and_labels(corpus):
    take = corpus.takes[0]
    motion = corpus.read_motion(take)
    assert motion.data.shape == (motion.frames, len(corpus.marker_names), 3)
    assert motion.marker_names == corpus.marker_names
    assert np.isfinite(motion.data).sum() > 0.9 * motion.data.size  # gaps are rare (gap_rate 0.02/s)
    phones = fetrans.read_labels(corpus.path_of(take.label_file))
    assert phones and all(start <= end for start, end, _ in phones)
    assert phones[-1][1] <= motion.frames / motion.fps + 1e-9


def test_synth_parameters_are_checked(tmp_path):
    with pytest.raises(ValueError, match="sentences"):
        fetrans.synth(tmp_path / "c", sentences=0)
    with pytest.raises(ValueError, match="preset|huge"):
        fetrans.synth(tmp_path / "c", preset="huge")
    assert fetrans.SynthParams(sentences=3).sentences == 3


def test_synth_refuses_a_folder_of_other_files(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(OSError):
        fetrans.synth(tmp_path, sentences=1)
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_unknown_take_is_a_value_error(corpus):
    with pytest.raises(ValueError, match="nope"):
        corpus.take("nope")
