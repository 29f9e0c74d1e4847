// Recovers the S offsets of a clers string from the string alone.
//
// Every loop of the active boundary has a length the string determines: an E closes a loop of
// three nodes; C adds a node and L or R removes one; an S splits a loop of n nodes into two whose
// lengths add up to n + 1; an M joins the current loop with a stacked one of known length m into
// one of n + m + 1. Walking the loops from the last created to the first therefore gives each
// loop's starting length, and an S's tip lies (length of its right part - 1) nodes past the gate.
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"
#include "edgebreaker/clers_traversal.h"

namespace sww {

// Where the components of a clers string end, found by tracking the stack depth: an S pushes a
// loop, an M consumes one, an E pops one or ends the component. kCorruptData when an M names a
// loop that is not there or the string ends inside a component.
Result<std::vector<uint32_t>> find_component_starts(const std::vector<Clers>& symbols,
                                                    const std::vector<MergeInfo>& merges);

// The offset of every S, in order. kCorruptData when the string is inconsistent (a loop shorter
// than three nodes, a component whose first loop is not the first triangle's three nodes).
Result<std::vector<uint32_t>> compute_s_offsets(const ClersString& clers);

}  // namespace sww
