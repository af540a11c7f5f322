#pragma once
/// @file fetrans.hpp
/// Umbrella header: everything in the library.

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/params.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/core/version.hpp"

#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/lab.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/textgrid.hpp"
#include "fetrans/io/trc.hpp"

#include "fetrans/preprocess/dtw.hpp"
#include "fetrans/preprocess/gaps.hpp"
#include "fetrans/preprocess/normalise.hpp"
#include "fetrans/preprocess/pca.hpp"
#include "fetrans/preprocess/phoneme_warp.hpp"
#include "fetrans/preprocess/pipeline.hpp"
#include "fetrans/preprocess/resample.hpp"
#include "fetrans/preprocess/stabilise.hpp"

#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/model/generator.hpp"
#include "fetrans/model/iotrbm.hpp"
#include "fetrans/model/iotrbm_model.hpp"
#include "fetrans/model/sequences.hpp"

#include "fetrans/baselines/linear.hpp"
#include "fetrans/baselines/mlp.hpp"
#include "fetrans/baselines/ridge.hpp"
#include "fetrans/baselines/sequence_model.hpp"
#include "fetrans/baselines/trivial.hpp"

#include "fetrans/eval/metrics.hpp"
#include "fetrans/eval/protocol.hpp"
#include "fetrans/eval/splits.hpp"
#include "fetrans/eval/tables.hpp"

#include "fetrans/synth/corpus_writer.hpp"
#include "fetrans/synth/generator.hpp"

#include "fetrans/transfer/aligned_pair.hpp"
#include "fetrans/transfer/model_factory.hpp"
#include "fetrans/transfer/prepare.hpp"
#include "fetrans/transfer/transfer_model.hpp"
