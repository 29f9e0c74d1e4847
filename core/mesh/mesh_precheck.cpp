// precheck_mesh_file(): the format's walker, one file each (precheck_obj.cpp, precheck_ply.cpp,
// precheck_off.cpp, precheck_stl.cpp), over the shared scanning helpers of file_scan.h.
#include "mesh/mesh_precheck.h"

#include <string_view>

namespace sww {

Result<DeclaredCounts> precheck_mesh_file(MeshFormat format, const std::vector<uint8_t>& bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  switch (format) {
    case MeshFormat::kObj:
      return scan::precheck_obj(text);
    case MeshFormat::kPly:
      return scan::precheck_ply(bytes);
    case MeshFormat::kOff:
      return scan::precheck_off(text);
    case MeshFormat::kStl:
      return scan::precheck_stl(bytes);
  }
  return Status(StatusCode::kInternal, "unknown mesh format");
}

}  // namespace sww
