#pragma once
// A Python progress callback as the trainer's ProgressCallback, and the cancel flag.

#include <pybind11/pybind11.h>

#include <atomic>
#include <exception>

#include "fetrans/model/cd_trainer.hpp"

namespace fetrans::python {

namespace py = pybind11;

/// Calls `progress(dict)` after each epoch (with the GIL held): the dict has epoch, epochs,
/// reconstruction_error, validation_rms, elapsed_seconds, eta_seconds. Returning False cancels;
/// an exception cancels too and is stored in `error`, for the caller to rethrow once training
/// has returned. An empty callback for None. The callback holds `progress` and `error` by
/// reference (no reference count to touch without the GIL): use it only while both live.
ProgressCallback python_progress(const py::object& progress, std::exception_ptr& error);

/// fetrans.CancelFlag: cancels a training from another thread; the trainer reads it after every
/// minibatch.
struct CancelFlag {
  std::atomic<bool> flag{false};
};

}  // namespace fetrans::python
