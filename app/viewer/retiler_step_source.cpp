// The retiler as a step source (see retiler_step_source.h).
#include "retiler_step_source.h"

namespace sww::viewer {

Result<std::unique_ptr<RetilerStepSource>> RetilerStepSource::create(
    std::shared_ptr<const IndexedMesh> mesh, const RetileOptions& options) {
  std::unique_ptr<RetilerStepSource> source(new RetilerStepSource(std::move(mesh), options));
  SWW_RETURN_IF_ERROR(source->restart());
  return source;
}

Status RetilerStepSource::restart() {
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(*mesh_, options_);
  if (!retiler) return retiler.status();
  retiler_ = std::move(*retiler);
  return Status::ok();
}

Status RetilerStepSource::step(RetileStep* info) {
  return retiler_->step(info);
}

bool RetilerStepSource::finished() const {
  return retiler_->finished();
}

size_t RetilerStepSource::steps_taken() const {
  return retiler_->steps_taken();
}

RetileSnapshot RetilerStepSource::snapshot() const {
  return retiler_->snapshot();
}

}  // namespace sww::viewer
