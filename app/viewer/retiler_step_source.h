// RetilerStepSource: the real retiler behind StepController (see step_controller.h). Restarting
// creates a fresh Retiler on the same mesh and options, since the retiler only goes forward.
#pragma once

#include <memory>

#include "step_controller.h"
#include "sww.h"

namespace sww::viewer {

class RetilerStepSource : public StepSource {
 public:
  // `mesh` is shared with the caller and must outlive nothing: the source keeps it alive.
  static Result<std::unique_ptr<RetilerStepSource>> create(std::shared_ptr<const IndexedMesh> mesh,
                                                           const RetileOptions& options);

  Status restart() override;
  Status step(RetileStep* info) override;
  bool finished() const override;
  size_t steps_taken() const override;
  RetileSnapshot snapshot() const override;

  const RetileOptions& options() const { return options_; }

 private:
  RetilerStepSource(std::shared_ptr<const IndexedMesh> mesh, const RetileOptions& options)
      : mesh_(std::move(mesh)), options_(options) {}

  std::shared_ptr<const IndexedMesh> mesh_;
  RetileOptions options_;
  std::unique_ptr<Retiler> retiler_;
};

}  // namespace sww::viewer
