// Forward Edgebreaker decompression on the shared ActiveBoundary (see clers_decoder.h).
#include "edgebreaker/clers_decoder.h"

#include <string>

#include "edgebreaker/clers_lengths.h"

namespace sww {

ClersDecoder::ClersDecoder() {
  boundary_.enable_opposites();
}

void ClersDecoder::start_component() {
  const uint32_t v = num_vertices_;
  num_vertices_ += 3;
  boundary_.start_component(v, v + 1, v + 2);
}

Status ClersDecoder::step(Clers symbol, uint32_t s_offset, const MergeInfo& merge, bool dummy) {
  if (!boundary_.has_gate())
    return Status(StatusCode::kCorruptData, "symbol after the component ended");
  Result<uint32_t> face = 0u;
  switch (symbol) {
    case Clers::kC:
      if (dummy) boundary_.mark_dummy(num_vertices_);
      boundary_.apply_c(num_vertices_++);
      return boundary_.skip_dummy_gates();
    case Clers::kL:
      face = boundary_.apply_l();
      break;
    case Clers::kR:
      face = boundary_.apply_r();
      break;
    case Clers::kE:
      face = boundary_.apply_e();
      break;
    case Clers::kS:
      face = boundary_.apply_s(s_offset);
      break;
    case Clers::kM:
      if (merge.depth >= boundary_.stack_size()) {
        return Status(StatusCode::kCorruptData, "M names a loop that is not stacked");
      }
      if (boundary_.loop_length_from(boundary_.stacked_gate_node(merge.depth)) != merge.length) {
        return Status(StatusCode::kCorruptData, "M names a stacked loop of the wrong length");
      }
      face = boundary_.apply_m(merge.depth, merge.offset);
      break;
  }
  if (!face.is_ok()) return face.status();
  return boundary_.skip_dummy_gates();
}

Result<DecodedConnectivity> decode_clers(const ClersString& clers) {
  Result<std::vector<uint32_t>> offsets =
      clers.dummy_symbols.empty() ? compute_s_offsets(clers) : clers.s_offsets;
  if (!offsets.is_ok()) return offsets.status();
  size_t dummies = 0;
  ClersDecoder decoder;
  decoder.reserve(clers.symbols.size() + clers.component_starts.size(),
                  clers.symbols.size() / 2 + 3);
  size_t s = 0, m = 0;
  for (size_t k = 0; k < clers.symbols.size(); ++k) {
    if (decoder.needs_component()) decoder.start_component();
    const Clers symbol = clers.symbols[k];
    if (symbol == Clers::kS && s >= offsets->size())
      return Status(StatusCode::kCorruptData, "more S symbols than S offsets");
    if (symbol == Clers::kM && m >= clers.merges.size())
      return Status(StatusCode::kCorruptData, "more M symbols than merges");
    const uint32_t s_offset = symbol == Clers::kS ? (*offsets)[s++] : 0;
    const MergeInfo merge = symbol == Clers::kM ? clers.merges[m++] : MergeInfo{};
    const bool dummy = dummies < clers.dummy_symbols.size() && clers.dummy_symbols[dummies] == k;
    if (dummy) ++dummies;
    Status status = decoder.step(symbol, s_offset, merge, dummy);
    if (!status.is_ok()) return status.with_context("symbol " + std::to_string(k));
  }
  DecodedConnectivity out;
  out.triangles = decoder.triangles();
  out.opposites = decoder.opposites();
  out.num_vertices = decoder.num_vertices();
  return out;
}

}  // namespace sww
