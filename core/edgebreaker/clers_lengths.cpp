// S offsets from loop lengths, by one forward and one backward pass (see clers_lengths.h).
#include "edgebreaker/clers_lengths.h"

#include <string>

namespace sww {
namespace {

Status corrupt(const std::string& what) {
  return Status(StatusCode::kCorruptData, what);
}

enum class LoopEnd : uint8_t { kOpen, kE, kS, kM, kMerged };

struct Loop {
  LoopEnd end = LoopEnd::kOpen;
  int64_t delta = 0;        // nodes added minus nodes removed while current
  uint32_t child_a = 0;     // S: right part; M: merged loop
  uint32_t child_b = 0;     // S: left part
  uint32_t merged_len = 0;  // M: length of the stacked loop; kMerged: own length
  int64_t start = 0;
};

// The loops of a clers string, in creation order: children after their parent.
struct LoopForest {
  std::vector<Loop> loops;
  std::vector<uint32_t> s_right_part;  // per S, its right part's loop
  std::vector<uint32_t> component_first_loop;
};

// Forward pass: which loop each symbol acts on, and how loops end.
Result<LoopForest> build_loops(const ClersString& clers) {
  LoopForest forest;
  std::vector<Loop>& loops = forest.loops;
  std::vector<uint32_t> stack;
  size_t merge = 0;
  uint32_t current = 0;
  bool open = false;
  for (size_t k = 0; k < clers.symbols.size(); ++k) {
    if (!open) {
      current = static_cast<uint32_t>(loops.size());
      forest.component_first_loop.push_back(current);
      loops.emplace_back();
      stack.clear();
      open = true;
    }
    switch (clers.symbols[k]) {
      case Clers::kC:
        ++loops[current].delta;
        break;
      case Clers::kL:
      case Clers::kR:
        --loops[current].delta;
        break;
      case Clers::kE:
        loops[current].end = LoopEnd::kE;
        if (stack.empty()) {
          open = false;
        } else {
          current = stack.back();
          stack.pop_back();
        }
        break;
      case Clers::kS: {
        const auto right = static_cast<uint32_t>(loops.size());
        loops[current].end = LoopEnd::kS;
        loops[current].child_a = right;
        loops[current].child_b = right + 1;
        loops.emplace_back();
        loops.emplace_back();
        forest.s_right_part.push_back(right);
        stack.push_back(right + 1);
        current = right;
        break;
      }
      case Clers::kM: {
        if (merge >= clers.merges.size() || clers.merges[merge].depth >= stack.size()) {
          return corrupt("M at symbol " + std::to_string(k) + " names a loop that is not stacked");
        }
        const MergeInfo& info = clers.merges[merge++];
        const size_t index = stack.size() - 1 - info.depth;
        Loop& other = loops[stack[index]];
        other.end = LoopEnd::kMerged;
        other.merged_len = info.length;
        stack.erase(stack.begin() + static_cast<std::ptrdiff_t>(index));
        const auto merged = static_cast<uint32_t>(loops.size());
        loops[current].end = LoopEnd::kM;
        loops[current].child_a = merged;
        loops[current].merged_len = info.length;
        loops.emplace_back();
        current = merged;
        break;
      }
    }
  }
  if (open) return corrupt("the clers string ends inside a component");
  return forest;
}

// Backward pass: each loop's starting length from how it ends. Children are created after
// their parent, so their starts are known first.
Status compute_loop_starts(std::vector<Loop>& loops) {
  for (size_t i = loops.size(); i-- > 0;) {
    Loop& loop = loops[i];
    int64_t end = 0;
    switch (loop.end) {
      case LoopEnd::kE:
        end = 3;
        break;
      case LoopEnd::kS:
        end = loops[loop.child_a].start + loops[loop.child_b].start - 1;
        break;
      case LoopEnd::kM:
        end = loops[loop.child_a].start - static_cast<int64_t>(loop.merged_len) - 1;
        break;
      case LoopEnd::kMerged:
        end = loop.merged_len;
        break;
      case LoopEnd::kOpen:
        return corrupt("a loop of the clers string never ends");
    }
    loop.start = end - loop.delta;
    if (loop.start < 3 || end < 3) {
      return corrupt("the clers string implies a loop of " + std::to_string(loop.start) +
                     " nodes (at least 3 expected)");
    }
  }
  return Status::ok();
}

}  // namespace

Result<std::vector<uint32_t>> find_component_starts(const std::vector<Clers>& symbols,
                                                    const std::vector<MergeInfo>& merges) {
  std::vector<uint32_t> starts;
  size_t depth = 0;
  size_t merge = 0;
  bool open = false;
  for (size_t k = 0; k < symbols.size(); ++k) {
    if (!open) {
      starts.push_back(static_cast<uint32_t>(k));
      open = true;
      depth = 0;
    }
    switch (symbols[k]) {
      case Clers::kS:
        ++depth;
        break;
      case Clers::kM:
        if (merge >= merges.size() || merges[merge].depth >= depth) {
          return corrupt("M at symbol " + std::to_string(k) + " names a loop that is not stacked");
        }
        ++merge;
        --depth;
        break;
      case Clers::kE:
        if (depth == 0) {
          open = false;
        } else {
          --depth;
        }
        break;
      default:
        break;
    }
  }
  if (open) return corrupt("the clers string ends inside a component");
  return starts;
}

Result<std::vector<uint32_t>> compute_s_offsets(const ClersString& clers) {
  Result<LoopForest> forest = build_loops(clers);
  if (!forest.is_ok()) return forest.status();
  std::vector<Loop>& loops = forest->loops;
  SWW_RETURN_IF_ERROR(compute_loop_starts(loops));
  for (uint32_t first : forest->component_first_loop) {
    if (loops[first].start != 3) {
      return corrupt("a component's first loop has " + std::to_string(loops[first].start) +
                     " nodes instead of the first triangle's 3");
    }
  }
  std::vector<uint32_t> offsets;
  offsets.reserve(forest->s_right_part.size());
  for (uint32_t right : forest->s_right_part)
    offsets.push_back(static_cast<uint32_t>(loops[right].start - 1));
  return offsets;
}

}  // namespace sww
